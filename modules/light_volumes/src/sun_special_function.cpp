// Sun et al.'s F(u, v) by adaptive Gauss–Kronrod, plain and as a scaled difference.
#include "brume/light_volumes/sun_special_function.hpp"

#include <cmath>
#include <limits>
#include <span>

#include "brume/base/assert.hpp"
#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/constants.hpp"

namespace brume::light_volumes {
namespace {

math::QuadratureOptions options() {
  math::QuadratureOptions opt;
  opt.abs_tol = 0.0;
  opt.rel_tol = 1e-13;
  opt.max_intervals = 4000;
  return opt;
}

}  // namespace

double sun_f(double u, double v) {
  BRUME_ASSERT(u >= 0.0 && v >= 0.0 && v <= math::kHalfPi + 1e-12, "sun_f: u >= 0, v in [0, pi/2]");
  return sun_f_scaled_difference(u, 0.0, v);
}

double sun_f_scaled_difference(double u, double v0, double dv) {
  BRUME_ASSERT(u >= 0.0 && v0 >= 0.0 && dv >= 0.0, "sun_f_scaled_difference: u, v0, dv >= 0");
  if (dv <= 0.0) return 0.0;
  if (u == 0.0) return dv;
  const double cos_v0 = std::cos(v0);
  // tan(v0 + s) − tan v0 = sin s / (cos(v0 + s) cos v0): no difference of two large tangents.
  auto f = [&](double s, std::span<double, 1> out) {
    const double c = std::cos(v0 + s);
    out[0] = c <= 0.0 ? 0.0 : std::exp(-u * std::sin(s) / (c * cos_v0));  // ξ = π/2: the point at infinity
  };
  const double br[2] = {0.0, dv};
  const auto r = math::integrate_adaptive_n<1>(f, std::span<const double>(br, 2), options());
  return r.converged ? r.value[0] : std::numeric_limits<double>::quiet_NaN();  // never a silent unconverged number
}

}  // namespace brume::light_volumes

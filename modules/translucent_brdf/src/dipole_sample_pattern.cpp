// Equal-mass annuli of the truncated dipole CDF, one sample at each annulus's median radius.
#include "brume/translucent_brdf/dipole_sample_pattern.hpp"

#include <cmath>

#include "brume/translucent_brdf/translucent_brdf_error.hpp"

namespace brume::translucent_brdf {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

Result<std::vector<DipoleSample>> dipole_sample_pattern(const DipoleMaterial& m, int n, double max_radius) {
  BRUME_TRY(validate(m));
  if (n < 1) return make_error(TranslucentBrdfErrc::bad_sample, "dipole_sample_pattern: n = {} is not >= 1", n);
  if (!std::isfinite(max_radius) || !(max_radius > 0.0))
    return make_error(TranslucentBrdfErrc::bad_radius, "dipole_sample_pattern: max_radius = {} is not finite and > 0",
                      max_radius);
  const DipoleCoefficients c = dipole_coefficients(m);
  const double total = dipole_rd_total(c);
  std::vector<DipoleSample> out;
  out.reserve(static_cast<std::size_t>(n));
  if (!(total > 0.0)) {
    // No scattering (sigma_s' = 0): Rd vanishes; one sample with the whole disc keeps the gather's
    // integral exact (0) without dividing by the empty CDF.
    out.push_back({0.0, 0.0, 0.0, kPi * max_radius * max_radius});
    return out;
  }
  // The share of the CDF inside max_radius: strata split [0, share) evenly.
  const double share = dipole_rd_within(c, max_radius) / total;
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  double inner = 0.0;
  for (int j = 0; j < n; ++j) {
    const double u_mid = share * (j + 0.5) / n;
    const double outer = j + 1 == n ? max_radius : dipole_sample_radius(c, share * (j + 1.0) / n);
    const double r = dipole_sample_radius(c, u_mid);
    const double phi = golden * j;
    out.push_back({r * std::cos(phi), r * std::sin(phi), r, kPi * (outer * outer - inner * inner)});
    inner = outer;
  }
  return out;
}

double pattern_kernel_integral(const DipoleCoefficients& c, const std::vector<DipoleSample>& pattern) {
  double sum = 0.0;
  for (const DipoleSample& s : pattern) sum += dipole_rd(c, s.radius) * s.weight;
  return sum;
}

}  // namespace brume::translucent_brdf

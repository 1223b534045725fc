// H-table build (cumulative adaptive quadrature along each row) and the float bilinear lookup.
#include "brume/airlight/h_table.hpp"

#include <algorithm>
#include <cmath>

#include "brume/base/assert.hpp"
#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/hg_phase.hpp"
#include "brume/math/legendre.hpp"

namespace brume::airlight {

using math::kHalfPi;
using math::kPi;

namespace {

constexpr std::size_t kCh = kLegendreChannels;

// Integrand of (1+u) H_c in ξ: 2 (1+u) e^{−u tan ξ} p_c(cos 2ξ), all 8 channels (exact HG in channel 0).
struct HIntegrand {
  double u;
  bool legendre;
  double g;
  void operator()(double xi, std::span<double, kCh> out) const {
    const double e = xi >= kHalfPi ? 0.0 : 2.0 * (1.0 + u) * std::exp(-u * std::tan(xi));
    const double mu = std::cos(2.0 * xi);
    if (legendre) {
      math::legendre_p_all(mu, out);
      for (auto& v : out) v *= e * math::kInvFourPi;
    } else {
      std::fill(out.begin(), out.end(), 0.0);
      out[0] = e * math::hg_phase(g, mu);
      out[1] = e * math::kInvFourPi;  // isotropic: the cancellation test's yardstick
    }
  }
};

math::QuadratureOptions table_quadrature() {
  math::QuadratureOptions o;
  o.abs_tol = 1e-14;  // G is O(0.1): far below float resolution
  o.rel_tol = 1e-12;
  o.max_intervals = 200;
  return o;
}

// Closed-form row a = 1 (u → ∞): (1+u) H → ∫_0^{tan(πb/2)} 2 e^{−y} p(1) dy.
double limit_row(double b, double p_forward) {
  if (b >= 1.0) return 2.0 * p_forward;
  return 2.0 * p_forward * -std::expm1(-std::tan(kHalfPi * b));
}

}  // namespace

void h_function_exact(double u, double tan_xi, bool legendre, double g, std::span<double> out) {
  BRUME_ASSERT(out.size() >= (legendre ? kCh : 2), "output too small");
  const HIntegrand f{u, legendre, g};
  const double xi = std::isinf(tan_xi) ? kHalfPi : std::atan(tan_xi);
  const std::array<double, 2> br = {0.0, xi};
  const auto r = math::integrate_adaptive_n<kCh>(f, std::span<const double>(br), table_quadrature());
  for (std::size_t c = 0; c < (legendre ? kCh : 2); ++c) out[c] = r.value[c];
}

HTable build_h_table(int size_a, int size_b, bool exact, double g, const ParallelFor& pf) {
  BRUME_ASSERT(size_a >= 2 && size_b >= 2, "H table needs at least 2x2 texels");
  HTable t;
  t.size_a = size_a;
  t.size_b = size_b;
  t.channels = exact ? 2 : static_cast<int>(kCh);
  t.exact_g = exact ? g : 0.0;
  t.texels.assign(static_cast<std::size_t>(size_a) * static_cast<std::size_t>(size_b) *
                      static_cast<std::size_t>(t.channels),
                  0.0f);
  const std::size_t nch = static_cast<std::size_t>(t.channels);
  auto row = [&](std::uint32_t i) {
    const double a = static_cast<double>(i) / (size_a - 1);
    auto put = [&](int j, std::size_t c, double v) {
      t.texels[(static_cast<std::size_t>(j) * static_cast<std::size_t>(size_a) + i) * nch + c] = static_cast<float>(v);
    };
    if (i == static_cast<std::uint32_t>(size_a - 1)) {
      for (int j = 0; j < size_b; ++j)
        for (std::size_t c = 0; c < nch; ++c) {
          // P_k(1) = 1; the exact table's channel 1 is isotropic.
          const double pf0 = exact && c == 0 ? math::hg_phase(g, 1.0) : math::kInvFourPi;
          put(j, c, limit_row(h_axis_b(static_cast<double>(j) / (size_b - 1)), pf0));
        }
      return;
    }
    const double u = h_axis_u(a);
    const HIntegrand f{u, !exact, g};
    std::array<double, kCh> acc{};
    double xi_prev = 0.0;
    for (int j = 0; j < size_b; ++j) {
      const double b = h_axis_b(static_cast<double>(j) / (size_b - 1));
      const double xi = j == size_b - 1 ? kHalfPi : std::atan(std::tan(kHalfPi * b) / (1.0 + u));
      if (xi > xi_prev) {
        const std::array<double, 2> br = {xi_prev, xi};
        const auto r = math::integrate_adaptive_n<kCh>(f, std::span<const double>(br), table_quadrature());
        for (std::size_t c = 0; c < kCh; ++c) acc[c] += r.value[c];
      }
      xi_prev = xi;
      for (std::size_t c = 0; c < nch; ++c) put(j, c, acc[c]);
    }
  };
  auto rows = [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) row(i);
  };
  const auto n = static_cast<std::uint32_t>(size_a);
  if (pf) {
    pf(n, 4, rows);
  } else {
    rows(0, n);
  }
  return t;
}

void sample_h_table(const HTable& t, float a, float s, std::span<float> out) {
  // GL_LINEAR on texcoord s = (a (A−1) + ½)/A samples at s·A − ½ = a (A−1): node space directly.
  const float pa = std::clamp(a, 0.0f, 1.0f) * static_cast<float>(t.size_a - 1);
  const float pb = std::clamp(s, 0.0f, 1.0f) * static_cast<float>(t.size_b - 1);
  const int i0 = std::min(static_cast<int>(pa), t.size_a - 2);
  const int j0 = std::min(static_cast<int>(pb), t.size_b - 2);
  const float fa = pa - static_cast<float>(i0);
  const float fb = pb - static_cast<float>(j0);
  for (int c = 0; c < t.channels; ++c) {
    const float v00 = t.at(i0, j0, c), v10 = t.at(i0 + 1, j0, c);
    const float v01 = t.at(i0, j0 + 1, c), v11 = t.at(i0 + 1, j0 + 1, c);
    const float lo = v00 + (v10 - v00) * fa;
    const float hi = v01 + (v11 - v01) * fa;
    out[static_cast<std::size_t>(c)] = lo + (hi - lo) * fb;
  }
}

}  // namespace brume::airlight

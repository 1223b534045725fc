// Quadrature rules against closed-form integrals (smooth, peaked, endpoint-singular, vector-valued).
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/gauss_legendre.hpp"

using namespace brume::math;

TEST_CASE("Adaptive Gauss-Kronrod reproduces closed-form integrals to its tolerance", "[null]") {
  // Default tolerance rel 1e-11; each check allows 1e-10 relative, ten times the requested tolerance.
  CHECK(integrate_adaptive([](double x) { return std::sin(x); }, 0.0, kPi).value[0] == Approx(2.0).epsilon(1e-10));
  CHECK(integrate_adaptive([](double x) { return std::exp(-50.0 * x); }, 0.0, 1.0).value[0] ==
        Approx((1.0 - std::exp(-50.0)) / 50.0).epsilon(1e-10));
  // Lorentzian peak of width 1e-3: ∫_{-1}^{1} ε/(x²+ε²) dx = 2 atan(1/ε).
  const double eps = 1e-3;
  const auto peak = integrate_adaptive([eps](double x) { return eps / (x * x + eps * eps); }, -1.0, 1.0);
  CHECK(peak.converged);
  CHECK(peak.value[0] == Approx(2.0 * std::atan(1.0 / eps)).epsilon(1e-10));
  // Integrable endpoint singularity: ∫_0^1 x^{-1/2} = 2; convergence is slower, allow 1e-8.
  CHECK(integrate_adaptive([](double x) { return 1.0 / std::sqrt(x); }, 0.0, 1.0).value[0] == Approx(2.0).epsilon(1e-8));
}

TEST_CASE("A vector integrand gets every component right on one subdivision", "[null]") {
  // ∫_0^1 x^k dx = 1/(k+1): every component to the default relative tolerance.
  const std::array<double, 2> br = {0.0, 1.0};
  auto r = integrate_adaptive_n<5>(
      [](double x, std::span<double, 5> out) {
        for (std::size_t k = 0; k < 5; ++k) out[k] = std::pow(x, static_cast<double>(k));
      },
      std::span<const double>(br));
  for (std::size_t k = 0; k < 5; ++k) CHECK(r.value[k] == Approx(1.0 / static_cast<double>(k + 1)).epsilon(1e-12));
}

TEST_CASE("Gauss-Legendre with n nodes is exact for degree 2n-1 and its weights sum to 2", "[null]") {
  for (int n : {1, 2, 5, 16, 64}) {
    const auto rule = gauss_legendre_rule(n);
    double wsum = 0.0, moment = 0.0;
    const int deg = 2 * n - 2;  // even degree 2n-2: ∫_{-1}^{1} x^d = 2/(d+1)
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      wsum += rule.weights[i];
      moment += rule.weights[i] * std::pow(rule.nodes[i], deg);
    }
    CHECK(wsum == Approx(2.0).epsilon(1e-13));
    CHECK(moment == Approx(2.0 / (deg + 1)).epsilon(1e-12));
  }
}

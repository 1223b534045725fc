// HG phase: normalisation and first moment g (closed forms), and the truncated series against reference/hg_legendre.json.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/hg_phase.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::math;

TEST_CASE("HG integrates to 1 over the sphere and its mean cosine is g", "[null]") {
  // Adaptive Gauss–Kronrod at rel 1e-12; the integrand is smooth (peak width ~ 1-g), so 1e-10 is safe.
  for (double g : {-0.7, 0.0, 0.3, 0.9, 0.99}) {
    const auto norm = integrate_adaptive([g](double mu) { return kTwoPi * hg_phase(g, mu); }, -1.0, 1.0);
    const auto mean = integrate_adaptive([g](double mu) { return kTwoPi * mu * hg_phase(g, mu); }, -1.0, 1.0);
    CHECK(norm.value[0] == Approx(1.0).margin(1e-10));
    CHECK(mean.value[0] == Approx(g).margin(1e-10));
  }
}

TEST_CASE("The HG Legendre series matches reference/hg_legendre.json at θ = 0 and θ = π", "[null]") {
  // The reference values are independent (12-digit); the series is a finite sum, so 1e-10 relative.
  const auto ref = brume::test::load_reference("hg_legendre.json");
  int checked = 0;
  for (const auto& row : ref.at("table")) {
    const double g = row.at("g");
    const int n = row.at("N");
    CHECK(hg_legendre_phase(g, n, 1.0) == Approx(row.at("pN_theta0").get<double>()).epsilon(1e-10));
    CHECK(hg_legendre_phase(g, n, -1.0) == Approx(row.at("pN_thetaPi").get<double>()).epsilon(1e-10).margin(1e-14));
    CHECK(hg_phase(g, 1.0) == Approx(row.at("p_exact_theta0").get<double>()).epsilon(1e-10));
    CHECK(hg_phase(g, -1.0) == Approx(row.at("p_exact_thetaPi").get<double>()).epsilon(1e-10));
    ++checked;
  }
  CHECK(checked >= 20);
}

TEST_CASE("The HG Legendre series' relative L2 error matches the reference table", "[null]") {
  // relL2 = sqrt(∫(p_N - p)² dω / ∫ p² dω), integrated adaptively here; reference is 1e-12, 1e-7 allows quadrature.
  const auto ref = brume::test::load_reference("hg_legendre.json");
  for (const auto& row : ref.at("table")) {
    const double g = row.at("g");
    const int n = row.at("N");
    const double expected = row.at("relL2_closed");
    const auto e2 = integrate_adaptive(
        [&](double mu) {
          const double d = hg_legendre_phase(g, n, mu) - hg_phase(g, mu);
          return kTwoPi * d * d;
        },
        -1.0, 1.0);
    const auto p2 = integrate_adaptive([&](double mu) { return kTwoPi * hg_phase(g, mu) * hg_phase(g, mu); }, -1.0, 1.0);
    CHECK(std::sqrt(e2.value[0] / p2.value[0]) == Approx(expected).margin(1e-7));
  }
}

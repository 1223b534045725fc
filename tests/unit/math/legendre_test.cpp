// Legendre polynomials against their closed forms and their orthogonality relation.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "brume/math/gauss_legendre.hpp"
#include "brume/math/legendre.hpp"

using namespace brume::math;

TEST_CASE("P_0..P_3 equal Hong et al.'s Appendix B closed forms", "[null]") {
  // The recurrence is exact in rational arithmetic; in double the only error is rounding (~1e-16).
  for (double x = -1.0; x <= 1.0; x += 0.125) {
    CHECK(legendre_p(0, x) == 1.0);
    CHECK(legendre_p(1, x) == x);
    CHECK(legendre_p(2, x) == Approx(0.5 * (3 * x * x - 1)).margin(1e-15));
    CHECK(legendre_p(3, x) == Approx(0.5 * (5 * x * x * x - 3 * x)).margin(1e-15));
    CHECK(legendre_p(7, x) ==
          Approx((429 * std::pow(x, 7) - 693 * std::pow(x, 5) + 315 * std::pow(x, 3) - 35 * x) / 16).margin(1e-14));
  }
}

TEST_CASE("legendre_p_all agrees with legendre_p and P_k(1) = 1, P_k(-1) = (-1)^k", "[null]") {
  std::vector<double> all(11);
  legendre_p_all(0.3, all);
  for (int k = 0; k <= 10; ++k) CHECK(all[k] == Approx(legendre_p(k, 0.3)).margin(1e-15));
  legendre_p_all(1.0, all);
  for (int k = 0; k <= 10; ++k) CHECK(all[k] == Approx(1.0).margin(1e-14));
  legendre_p_all(-1.0, all);
  for (int k = 0; k <= 10; ++k) CHECK(all[k] == Approx(k % 2 ? -1.0 : 1.0).margin(1e-14));
}

TEST_CASE("Legendre polynomials are orthogonal: ∫ P_j P_k dx = 2/(2k+1) δ_jk", "[null]") {
  // A 12-point Gauss–Legendre rule is exact for degree <= 23 >= j + k, so only rounding remains.
  const auto rule = gauss_legendre_rule(12);
  for (int j = 0; j <= 8; ++j)
    for (int k = 0; k <= 8; ++k) {
      double s = 0.0;
      for (std::size_t i = 0; i < rule.nodes.size(); ++i)
        s += rule.weights[i] * legendre_p(j, rule.nodes[i]) * legendre_p(k, rule.nodes[i]);
      CHECK(s == Approx(j == k ? 2.0 / (2 * k + 1) : 0.0).margin(1e-13));
    }
}

// Face coefficients across a jump of D: with no absorption the 1-D flux J is constant, so the
// solution between phi(0) = 1 and phi(L) = 0 is fixed by the series resistances of the links,
// phi_j = 1 - J sum_{links left of j} h / D_link, J = 1 / sum_all h / D_link.
// The continuum medium with D1 on the nodes left of the jump and D2 right of it, the interface at
// the link's midpoint, has the same nodal values when D_link is the HARMONIC mean of D1 and D2
// (the link's resistance (h/2)/D1 + (h/2)/D2): exact. The arithmetic mean is not.
#include <catch2/catch.hpp>
#include <cmath>

#include "clouds_test_support.hpp"

using namespace brume::clouds;
using namespace brume::clouds::test;

namespace {

constexpr std::uint32_t kN = 20, kJump = 9;  // nodes 0..9 have D1, 10..20 have D2

BoxProblem layered(double D1, double D2, FaceMean mean) {
  auto p = slab(kN, 10.0, 1.0, 0.0, dirichlet(1.0), dirichlet(0.0));
  p.diffusion.assign(static_cast<std::size_t>(kN + 1) * 4, D2);
  for (std::uint32_t k = 0; k < 2; ++k)
    for (std::uint32_t j = 0; j < 2; ++j)
      for (std::uint32_t i = 0; i <= kJump; ++i) p.diffusion[(k * 2 + j) * (kN + 1) + i] = D1;
  p.face_mean = mean;
  return p;
}

std::vector<double> series_solution(double h, double D1, double D2, double D_jump) {
  std::vector<double> resistance(kN);
  for (std::uint32_t l = 0; l < kN; ++l) resistance[l] = h / (l < kJump ? D1 : l == kJump ? D_jump : D2);
  double total = 0.0;
  for (const double r : resistance) total += r;
  std::vector<double> phi(kN + 1, 1.0);
  double acc = 0.0;
  for (std::uint32_t j = 1; j <= kN; ++j) {
    acc += resistance[j - 1];
    phi[j] = 1.0 - acc / total;
  }
  return phi;
}

// The continuum: piecewise linear with the interface at x = (kJump + 1/2) h.
double continuum(double x, double h, double D1, double D2) {
  const double xi = (kJump + 0.5) * h, L = kN * h;
  const double total = xi / D1 + (L - xi) / D2;
  const double r = x <= xi ? x / D1 : xi / D1 + (x - xi) / D2;
  return 1.0 - r / total;
}

}  // namespace

TEST_CASE("Harmonic face mean: a jump of D is solved exactly (the continuum nodal values)", "[null]") {
  for (const double ratio : {1e-3, 0.1, 1.0, 10.0, 1e3}) {
    const double D1 = 0.5, D2 = 0.5 * ratio;
    const auto p = layered(D1, D2, FaceMean::harmonic);
    const auto phi = solve(p);
    for (std::uint32_t j = 0; j <= kN; ++j) {
      CAPTURE(ratio, j);
      CHECK(phi[j] == Approx(continuum(j * p.h, p.h, D1, D2)).margin(1e-11));
    }
  }
}

TEST_CASE("Arithmetic face mean: the series solution with the mean's resistance, not the continuum", "[null]") {
  for (const double ratio : {1e-3, 0.1, 10.0, 1e3}) {
    const double D1 = 0.5, D2 = 0.5 * ratio;
    const auto p = layered(D1, D2, FaceMean::arithmetic);
    const auto phi = solve(p);
    const auto expected = series_solution(p.h, D1, D2, 0.5 * (D1 + D2));
    double worst = 0.0;
    for (std::uint32_t j = 0; j <= kN; ++j) {
      CAPTURE(ratio, j);
      CHECK(phi[j] == Approx(expected[j]).margin(1e-11));
      worst = std::max(worst, std::abs(phi[j] - continuum(j * p.h, p.h, D1, D2)));
    }
    // The arithmetic mean under-estimates the jump link's resistance: a visible error.
    CHECK(worst > 1e-3);
  }
}

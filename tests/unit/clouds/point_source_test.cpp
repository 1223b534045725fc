// A point source in an infinite medium (tests/data/reference/diffusion.json): phi = Q e^{-k r} / (4 pi D r),
// k = sqrt(sigma_a / D). Solved on one octant: the source sits on the corner node of neumann faces
// x-, y-, z- (mirror symmetry; the corner node's control volume is 1/8 of a full one, so it takes
// Q / 8), with phi = 0 on the far faces at R = 16 (the images there change phi(4) by ~3e-7 relative,
// four orders below the discretisation error at the finest h).
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/test/reference_data.hpp"
#include "clouds_test_support.hpp"

using namespace brume::clouds;
using namespace brume::clouds::test;

namespace {

BoxProblem octant(double h, double R, double Q, double D, double sa) {
  BoxProblem p;
  const auto n = static_cast<std::uint32_t>(std::lround(R / h));
  p.cells = {n, n, n};
  p.h = h;
  p.diffusion = {D};
  p.absorption = {sa};
  p.faces = {neumann(), dirichlet(0.0), neumann(), dirichlet(0.0), neumann(), dirichlet(0.0)};
  p.sources.push_back({{0, 0, 0}, Q / 8.0});
  return p;
}

}  // namespace

TEST_CASE("Point source converges to the infinite-medium solution at second order as h halves", "[null]") {
  const auto ref = brume::test::load_reference("diffusion.json")["point_source"];
  const double Q = ref["Q"], D = ref["D"], sa = ref["sigma_a"];
  const double hs[] = {1.0, 0.5, 0.25};
  std::vector<std::vector<double>> phis;
  std::vector<BoxProblem> problems;
  for (const double h : hs) {
    problems.push_back(octant(h, 16.0, Q, D, sa));
    phis.push_back(solve(problems.back(), 1e-12));
  }
  int checked = 0;
  for (const auto& v : ref["values"]) {
    const double r = v["r"], exact = v["phi"];
    // r = 1 is one node from the singular source at h = 1, r = 8 is where the far faces' images
    // (~5e-5 relative) reach the size of the finest error: both are printed, not checked.
    const bool checkable = r == 2.0 || r == 4.0;
    std::vector<double> err;
    for (std::size_t g = 0; g < 3; ++g) {
      const auto i = static_cast<std::uint32_t>(std::lround(r / hs[g]));
      err.push_back(phis[g][i] - exact);  // node (i, 0, 0) on the x axis
    }
    for (std::size_t g = 0; g + 1 < err.size(); ++g) {
      print_order("point source r=" + std::to_string(r), hs[g], err[g], err[g + 1]);
      if (checkable) {
        CAPTURE(r, hs[g]);
        CHECK(observed_order(err[g], err[g + 1]) >= 1.9);
        ++checked;
      }
    }
    // From r = 2 on (r = 1 is the node next to the source at h = 1), the error shrinks each time h halves.
    if (r >= 2.0) {
      CAPTURE(r);
      CHECK(std::abs(err[2]) < std::abs(err[1]));
      CHECK(std::abs(err[1]) < std::abs(err[0]));
    }
  }
  CHECK(checked == 4);
}

TEST_CASE("Point source: the octant's solution is symmetric under every permutation of the axes", "[null]") {
  const BoxProblem p = octant(1.0, 8.0, 1.0, 1.0 / 3.0, 0.1);
  const auto phi = solve(p);
  const std::uint32_t n = p.cells[0] + 1;
  auto at = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k) { return phi[(k * n + j) * n + i]; };
  for (std::uint32_t k = 0; k < n; ++k)
    for (std::uint32_t j = 0; j < n; ++j)
      for (std::uint32_t i = 0; i < n; ++i) {
        const double v = at(i, j, k);
        CAPTURE(i, j, k);
        CHECK(at(j, i, k) == Approx(v).epsilon(1e-10).margin(1e-15));
        CHECK(at(k, j, i) == Approx(v).epsilon(1e-10).margin(1e-15));
        CHECK(at(i, k, j) == Approx(v).epsilon(1e-10).margin(1e-15));
      }
}

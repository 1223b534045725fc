// The Dirichlet slab of tests/data/reference/diffusion.json: the exact solution of the 3-point
// scheme, and second-order convergence to the continuum solution as h halves.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/test/reference_data.hpp"
#include "clouds_test_support.hpp"

using namespace brume::clouds;
using namespace brume::clouds::test;

TEST_CASE("Dirichlet slab: the solver reproduces the exact 3-point finite-difference solution to 1e-9", "[null]") {
  const auto ref = brume::test::load_reference("diffusion.json")["slab_dirichlet"];
  const double L = ref["L"], D = ref["D"], sa = ref["sigma_a"];
  int checked = 0;
  for (const auto& grid : ref["finite_difference_exact"]) {
    const auto N = grid["N_intervals"].get<std::uint32_t>();
    const BoxProblem p = slab(N, L, D, sa, dirichlet(1.0), dirichlet(0.0));
    REQUIRE(p.h == Approx(grid["h"].get<double>()).epsilon(1e-15));
    const auto phi = solve(p);
    for (const auto& v : grid["values"]) {
      const auto j = v["j"].get<std::uint32_t>();
      const double expected = v["phi_fd_exact"];
      CAPTURE(N, j);
      // The reference is the closed form of the discrete system (cosh/sinh of lambda); 1e-9 is the
      // requirement, the solver's residual of 1e-13 puts it near 1e-12.
      CHECK(std::abs(slab_node(phi, j) - expected) <= 1e-9);
      ++checked;
    }
  }
  CHECK(checked == 15);
}

TEST_CASE("Dirichlet slab converges to the continuum solution at second order as h halves", "[null]") {
  const auto ref = brume::test::load_reference("diffusion.json")["slab_dirichlet"];
  const double L = ref["L"], D = ref["D"], sa = ref["sigma_a"];
  // N = 8 .. 128 keeps x = 2.5, 5, 7.5 on nodes (multiples of h = 10 / N).
  const std::uint32_t Ns[] = {8, 16, 32, 64, 128};
  for (const auto& v : ref["values"]) {
    const double x = v["x"], exact = v["phi"];
    std::vector<double> err;
    for (const std::uint32_t N : Ns) {
      const BoxProblem p = slab(N, L, D, sa, dirichlet(1.0), dirichlet(0.0));
      const auto phi = solve(p);
      err.push_back(slab_node(phi, static_cast<std::uint32_t>(std::lround(x / p.h))) - exact);
    }
    for (std::size_t i = 0; i + 1 < err.size(); ++i) {
      print_order("dirichlet slab x=" + std::to_string(x), L / Ns[i], err[i], err[i + 1]);
      CAPTURE(x, Ns[i]);
      CHECK(observed_order(err[i], err[i + 1]) >= 1.9);
    }
  }
}

TEST_CASE("Dirichlet slab: the solution is linear in the boundary values (superposition)", "[null]") {
  // phi(a, b) = a phi(1, 0) + b phi(0, 1) for any end values, and phi(0, 1)(x) = phi(1, 0)(L - x).
  const std::uint32_t N = 20;
  const auto p10 = slab(N, 10.0, 1.0 / 3.0, 0.05, dirichlet(1.0), dirichlet(0.0));
  const auto p01 = slab(N, 10.0, 1.0 / 3.0, 0.05, dirichlet(0.0), dirichlet(1.0));
  const auto pab = slab(N, 10.0, 1.0 / 3.0, 0.05, dirichlet(-3.5), dirichlet(250.0));
  const auto a = solve(p10), b = solve(p01), c = solve(pab);
  for (std::uint32_t i = 0; i <= N; ++i) {
    CHECK(a[i] == Approx(b[N - i]).epsilon(1e-11).margin(1e-13));
    CHECK(c[i] == Approx(-3.5 * a[i] + 250.0 * b[i]).epsilon(1e-10).margin(1e-10));
  }
}

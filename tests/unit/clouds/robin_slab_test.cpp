// Slabs with Robin (Marshak) and Neumann ends against closed forms: the exact solution of the
// discrete scheme (to rounding) and second-order convergence to the continuum solution.
//
// With a Dirichlet end phi(0) = 1 and -D phi'' + sigma_a phi = 0, kappa = sqrt(sigma_a / D), written
// in cosh/sinh of the distance to the far end so that no large terms cancel (k L reaches 30 here):
//   continuum, Robin end phi + 2 A D phi'(L) = 0:
//     phi = (2 A D k cosh(k (L - x)) + sinh(k (L - x))) / (2 A D k cosh(k L) + sinh(k L));
//   discrete, cosh(lambda) = 1 + sigma_a h^2 / (2 D), the ghost phi_{N+1} = phi_{N-1} - r phi_N,
//   r = h / (A D):
//     phi_j = (2 sinh(lambda) cosh(lambda (N - j)) + r sinh(lambda (N - j)))
//             / (2 sinh(lambda) cosh(lambda N) + r sinh(lambda N));
//   a neumann end is the limit A -> infinity: cosh(k (L - x)) / cosh(k L), cosh(lambda (N - j)) / cosh(lambda N).
#include <catch2/catch.hpp>
#include <cmath>

#include "clouds_test_support.hpp"

using namespace brume::clouds;
using namespace brume::clouds::test;

namespace {

double continuum_robin(double x, double L, double D, double sa, double A) {
  const double k = std::sqrt(sa / D), c = 2.0 * A * D * k;
  return (c * std::cosh(k * (L - x)) + std::sinh(k * (L - x))) / (c * std::cosh(k * L) + std::sinh(k * L));
}

double discrete_robin(std::uint32_t j, std::uint32_t N, double h, double D, double sa, double A) {
  const double lambda = std::acosh(1.0 + sa * h * h / (2.0 * D));
  const double s = 2.0 * std::sinh(lambda), r = h / (A * D);
  const double n = static_cast<double>(N), m = static_cast<double>(N - j);
  return (s * std::cosh(lambda * m) + r * std::sinh(lambda * m)) / (s * std::cosh(lambda * n) + r * std::sinh(lambda * n));
}

double continuum_neumann(double x, double L, double D, double sa) {
  const double k = std::sqrt(sa / D);
  return std::cosh(k * (L - x)) / std::cosh(k * L);
}

double discrete_neumann(std::uint32_t j, std::uint32_t N, double h, double D, double sa) {
  const double lambda = std::acosh(1.0 + sa * h * h / (2.0 * D));
  return std::cosh(lambda * static_cast<double>(N - j)) / std::cosh(lambda * static_cast<double>(N));
}

}  // namespace

TEST_CASE("Robin slab end: the solver reproduces the discrete closed form", "[null]") {
  // A from nearly Dirichlet (A D << h) to nearly Neumann (A D >> L); D, sigma_a over two decades.
  for (const double A : {0.01, 0.5, 1.0, 2.0, 100.0})
    for (const double D : {0.1, 1.0 / 3.0, 10.0})
      for (const double sa : {0.01, 0.1, 1.0}) {
        const std::uint32_t N = 40;
        const double L = 10.0;
        const auto p = slab(N, L, D, sa, dirichlet(1.0), robin(A));
        const auto phi = solve(p);
        for (std::uint32_t j = 0; j <= N; j += 5) {
          CAPTURE(A, D, sa, j);
          CHECK(std::abs(slab_node(phi, j) - discrete_robin(j, N, p.h, D, sa, A)) <= 1e-10);
        }
      }
}

TEST_CASE("Robin slab end converges to the continuum closed form at second order", "[null]") {
  const double L = 10.0, D = 1.0 / 3.0, sa = 0.05;
  for (const double A : {0.5, 1.0, 2.0}) {
    const std::uint32_t Ns[] = {8, 16, 32, 64};
    for (const double x : {5.0, 10.0}) {  // the middle, and the Robin face itself
      std::vector<double> err;
      for (const std::uint32_t N : Ns) {
        const auto p = slab(N, L, D, sa, dirichlet(1.0), robin(A));
        const auto phi = solve(p);
        err.push_back(slab_node(phi, static_cast<std::uint32_t>(std::lround(x / p.h))) -
                      continuum_robin(x, L, D, sa, A));
      }
      for (std::size_t i = 0; i + 1 < err.size(); ++i) {
        print_order("robin slab A=" + std::to_string(A) + " x=" + std::to_string(x), L / Ns[i], err[i], err[i + 1]);
        CAPTURE(A, x, Ns[i]);
        CHECK(observed_order(err[i], err[i + 1]) >= 1.9);
      }
    }
  }
}

TEST_CASE("Neumann slab end: discrete closed form and second-order convergence", "[null]") {
  const double L = 10.0, D = 1.0 / 3.0, sa = 0.05;
  std::vector<double> err;
  for (const std::uint32_t N : {8u, 16u, 32u, 64u}) {
    const auto p = slab(N, L, D, sa, dirichlet(1.0), neumann());
    const auto phi = solve(p);
    for (std::uint32_t j = 0; j <= N; ++j) {
      CAPTURE(N, j);
      CHECK(std::abs(slab_node(phi, j) - discrete_neumann(j, N, p.h, D, sa)) <= 1e-10);
    }
    err.push_back(slab_node(phi, N) - continuum_neumann(L, L, D, sa));
  }
  for (std::size_t i = 0; i + 1 < err.size(); ++i) {
    print_order("neumann slab x=L", L / (8 << i), err[i], err[i + 1]);
    CHECK(observed_order(err[i], err[i + 1]) >= 1.9);
  }
}

TEST_CASE("Uniform source with neumann faces everywhere: phi = S / sigma_a exactly", "[null]") {
  // No flux leaves the box: absorption balances the source node by node.
  BoxProblem p;
  p.cells = {6, 5, 4};
  p.h = 0.7;
  p.diffusion = {2.0};
  p.absorption = {0.3};
  p.source_density.assign(7 * 6 * 5, 1.5);
  const auto phi = solve(p);
  for (const double v : phi) CHECK(v == Approx(5.0).epsilon(1e-12));
}

TEST_CASE("Uniform source, Robin at both ends: second order to the continuum closed form", "[null]") {
  // phi = (S / sigma_a)(1 - c cosh(k (x - L/2))), c = 1 / (cosh(kL/2) + 2 A D k sinh(kL/2)).
  const double L = 4.0, D = 0.5, sa = 0.2, S = 1.0, A = 1.0;
  const double k = std::sqrt(sa / D);
  const double c = 1.0 / (std::cosh(k * L / 2) + 2 * A * D * k * std::sinh(k * L / 2));
  auto exact = [&](double x) { return S / sa * (1.0 - c * std::cosh(k * (x - L / 2))); };
  for (const double x : {0.0, 1.0, 2.0}) {
    std::vector<double> err;
    for (const std::uint32_t N : {8u, 16u, 32u, 64u}) {
      auto p = slab(N, L, D, sa, robin(A), robin(A));
      p.source_density.assign(static_cast<std::size_t>(N + 1) * 4, S);
      // The source is small against the terms of A phi that cancel: the residual's rounding floor
      // is ~1e-12 at N = 64.
      const auto phi = solve(p, 1e-11);
      err.push_back(slab_node(phi, static_cast<std::uint32_t>(std::lround(x / p.h))) - exact(x));
      // Mirror symmetry of the problem about L / 2.
      for (std::uint32_t j = 0; j <= N; ++j) CHECK(phi[j] == Approx(phi[N - j]).epsilon(1e-11));
    }
    for (std::size_t i = 0; i + 1 < err.size(); ++i) {
      print_order("robin-robin source slab x=" + std::to_string(x), L / (8 << i), err[i], err[i + 1]);
      CHECK(observed_order(err[i], err[i + 1]) >= 1.9);
    }
  }
}

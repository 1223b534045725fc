// Helpers shared by the clouds tests: 1-D slabs as BoxProblems, solving to a tight tolerance, orders.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "brume/clouds/box_problem.hpp"
#include "brume/clouds/diffusion_solver.hpp"

namespace brume::clouds::test {

// A slab along x of `cells` cells over [0, L]; y and z one cell with neumann faces, so the
// solution does not vary across them: the 1-D problem exactly.
inline BoxProblem slab(std::uint32_t cells, double L, double D, double sigma_a, FaceCondition left,
                       FaceCondition right) {
  BoxProblem p;
  p.cells = {cells, 1, 1};
  p.h = L / cells;
  p.diffusion = {D};
  p.absorption = {sigma_a};
  p.faces = {left, right, FaceCondition{}, FaceCondition{}, FaceCondition{}, FaceCondition{}};
  return p;
}

inline FaceCondition dirichlet(double v) { return {FaceCondition::Type::dirichlet, v, 1.0}; }
inline FaceCondition neumann() { return {FaceCondition::Type::neumann, 0.0, 1.0}; }
inline FaceCondition robin(double A) { return {FaceCondition::Type::robin, 0.0, A}; }

// Multigrid to a relative residual of 1e-12 by default: far below every tolerance the tests use,
// and above the rounding floor (~eps times the ratio of |A||phi| to |b|) of the problems here.
inline std::vector<double> solve(const BoxProblem& p, double tolerance = 1e-12) {
  REQUIRE(validate(p).ok());
  DiffusionSolverSettings s;
  s.solve.tolerance = tolerance;
  s.solve.max_iterations = 200;
  auto r = solve_diffusion(assemble_box_problem(p), s);
  REQUIRE(r.ok());
  REQUIRE(r->converged);
  return r->phi;
}

// phi at node i of the slab's y = z = 0 line.
inline double slab_node(const std::vector<double>& phi, std::uint32_t i) { return phi[i]; }

// Observed order of convergence between two errors at h and h / 2.
inline double observed_order(double e_h, double e_half) { return std::log2(std::abs(e_h) / std::abs(e_half)); }

inline void print_order(const std::string& what, double h, double e_h, double e_half) {
  std::printf("%s: h %.6g -> %.6g: error %.3e -> %.3e, observed order %.3f\n", what.c_str(), h, h / 2, e_h, e_half,
              observed_order(e_h, e_half));
}

}  // namespace brume::clouds::test

// Multigrid for a DiffusionSystem: red-black Gauss-Seidel smoothing, coarse levels built from the
// fine coefficients, a dense Cholesky solve on the coarsest level; V, W or F cycles.
//
// Coarsening merges 2 nodes per coarsened axis (the last node of an odd axis alone). An axis is
// coarsened only while its links are at least 0.4 times as strong as the strongest axis's, so a
// grid with flat cells (the cloudscape's 40 x 20 x 40 m) is first halved along its strong axis
// until it is isotropic (semi-coarsening), which keeps point smoothing effective.
//
// Coarse coefficients: a coarse node is active when any of its children is; its sink is the sum of
// theirs (absorption and boundary coupling are extensive). A coarse link along a halved axis sums,
// over the fine links crossing the coarse face, the series conductance from one coarse centre to
// the next (half the first node's internal link, the crossing link, half the second's), which is
// the uniform medium's l / 2 and follows a jump of D instead of averaging across it; along an
// axis that is not halved the crossing links add in parallel.
// Transfers: prolongation is cell-centred trilinear (weights 3/4, 1/4 per coarsened axis), using
// only active coarse nodes and renormalised; restriction is its transpose. Their orders (2 + 2)
// exceed the PDE's (2), which piecewise-constant transfer would not. The interpolated correction
// is scaled by the step minimising the error's energy norm along it: where D jumps by orders of
// magnitude the coarse equation is only an approximation of the fine one, and the plain
// correction can overshoot (measured: divergence on the cloudscape's thin fringe without it).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/clouds/diffusion_system.hpp"
#include "brume/clouds/solve_report.hpp"

namespace brume::clouds {

enum class CycleType { v, w, f };

struct MultigridSettings {
  CycleType cycle = CycleType::v;
  // V(1,2) with over-relaxed sweeps: on the cloudscape (clouds_bench) 5 cycles to 1e-6 against
  // V(2,2) plain Gauss-Seidel's 6, one sweep fewer per cycle (README, "The cloudscape solve").
  std::uint32_t pre_smooth = 1;   // red-black sweeps before the coarse correction
  std::uint32_t post_smooth = 2;  // and after
  double relaxation = 1.3;        // each smoothing step moves omega times the Gauss-Seidel step
  std::uint32_t coarsest_max_unknowns = 128;  // coarsen until at most this many (dense solve there)
};

class Multigrid {
 public:
  // Builds the hierarchy for `fine` (copied). Fails when the coarsest matrix is not positive
  // definite: a part of the domain with no absorption, no Dirichlet and no Robin boundary.
  [[nodiscard]] static Result<Multigrid> build(const DiffusionSystem& fine, const MultigridSettings& settings = {});

  // Cycles from phi = 0 until the relative residual reaches settings.tolerance or
  // settings.max_iterations cycles ran; the history has the residual before and after each cycle.
  [[nodiscard]] SolveReport solve(const SolveSettings& settings, jobs::JobSystem* jobs = nullptr);

  // The right-hand side of the finest level (same matrix, e.g. a re-solve with new sources).
  void set_rhs(const std::vector<double>& rhs);

  [[nodiscard]] std::size_t level_count() const { return levels_.size(); }
  [[nodiscard]] std::array<std::uint32_t, 3> level_size(std::size_t level) const { return levels_[level].sys.size; }
  [[nodiscard]] const DiffusionSystem& finest() const { return levels_.front().sys; }

 private:
  struct Level {
    DiffusionSystem sys;
    std::array<std::uint32_t, 3> factor{1, 1, 1};  // coarsening to the next level
    std::vector<double> inv_weight;                // 1 / sum of the active coarse weights, per node
    std::vector<double> b, x, r, e, Ae;            // work vectors
    double weight = 1.0;                           // active nodes over the finest level's (SolveReport::work_sweeps)
  };
  void cycle(std::size_t level, CycleType type, jobs::JobSystem* jobs);
  void coarse_solve();

  MultigridSettings settings_;
  std::vector<Level> levels_;
  std::vector<std::size_t> coarse_unknowns_;  // coarsest level: node index of each unknown
  std::vector<double> cholesky_;              // its dense lower factor, row-major
  double work_ = 0.0;                         // SolveReport::work_sweeps of the solve under way
  double fine_active_ = 1.0;                  // the finest level's active nodes
};

}  // namespace brume::clouds

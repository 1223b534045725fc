// SolveSettings and SolveReport: what both diffusion solvers take and return.
#pragma once

#include <cstdint>
#include <vector>

namespace brume::clouds {

struct SolveSettings {
  double tolerance = 1e-8;          // stop when ||b - A phi|| / ||b|| <= tolerance
  std::uint32_t max_iterations = 100;  // multigrid cycles, or Gauss-Seidel sweeps
  // Gauss-Seidel only: the residual costs about one sweep, so a long run may check it every n
  // sweeps (the history then has one entry per check).
  std::uint32_t check_every = 1;
};

struct SolveReport {
  std::vector<double> phi;               // every node; inactive nodes hold their known value
  std::uint32_t iterations = 0;          // cycles or sweeps done
  bool converged = false;                // residual <= tolerance within max_iterations
  std::vector<double> residual_history;  // relative residual before the first and after every iteration
  // The work done, in fine-grid sweep equivalents: every pass over a level's active rows that
  // applies the 7-point operator (a smoothing sweep, a residual, the energy step's A e) or a
  // transfer (restriction, prolongation) counts that level's active nodes over the finest
  // level's; the coarsest level's dense triangular solves count m^2 / 7 rows (7 multiply-adds a
  // row). Convergence checks count too. Both solvers count the same way, so the ratio of their
  // counts is the ratio of their work, whatever the machine's load.
  double work_sweeps = 0.0;
  [[nodiscard]] double residual() const { return residual_history.empty() ? 0.0 : residual_history.back(); }
};

}  // namespace brume::clouds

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
  [[nodiscard]] double residual() const { return residual_history.empty() ? 0.0 : residual_history.back(); }
};

}  // namespace brume::clouds

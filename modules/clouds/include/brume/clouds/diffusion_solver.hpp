// solve_diffusion: one entry point over both solvers, for the tool and the cloud bake.
#pragma once

#include "brume/base/error.hpp"
#include "brume/clouds/diffusion_system.hpp"
#include "brume/clouds/multigrid.hpp"
#include "brume/clouds/solve_report.hpp"

namespace brume::clouds {

enum class SolverMethod { multigrid, gauss_seidel };

struct DiffusionSolverSettings {
  SolverMethod method = SolverMethod::multigrid;
  SolveSettings solve{};
  MultigridSettings multigrid{};
};

// Fails only where the multigrid hierarchy cannot be built (a singular system).
[[nodiscard]] Result<SolveReport> solve_diffusion(const DiffusionSystem& s, const DiffusionSolverSettings& settings,
                                                  jobs::JobSystem* jobs = nullptr);

}  // namespace brume::clouds

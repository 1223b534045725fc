// solve_diffusion: dispatch to multigrid or red-black Gauss-Seidel.
#include "brume/clouds/diffusion_solver.hpp"

#include "brume/clouds/red_black_gauss_seidel.hpp"

namespace brume::clouds {

Result<SolveReport> solve_diffusion(const DiffusionSystem& s, const DiffusionSolverSettings& settings,
                                    jobs::JobSystem* jobs) {
  if (settings.method == SolverMethod::gauss_seidel) return solve_gauss_seidel(s, settings.solve, jobs);
  auto mg = Multigrid::build(s, settings.multigrid);
  if (!mg) return mg.error();
  return mg->solve(settings.solve, jobs);
}

}  // namespace brume::clouds

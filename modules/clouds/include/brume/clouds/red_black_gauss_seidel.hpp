// Red-black Gauss-Seidel on a DiffusionSystem: the multigrid smoother and the baseline solver.
//
// Nodes with i + j + k even ("red") are updated first from their black neighbours, then the black
// ones from the new red values. A node of one colour reads only the other colour, so every node's
// update is the same arithmetic whichever thread runs it: bit-identical for any thread count.
#pragma once

#include <vector>

#include "brume/clouds/diffusion_system.hpp"
#include "brume/clouds/solve_report.hpp"

namespace brume::clouds {

// One red sweep then one black sweep, in place, for rhs `b` (the system's own rhs or a residual).
void red_black_sweep(const DiffusionSystem& s, const std::vector<double>& b, std::vector<double>& phi,
                     jobs::JobSystem* jobs = nullptr);

// The same with each node moved omega times its Gauss-Seidel step (omega = 1: exactly the above).
void red_black_sweep(const DiffusionSystem& s, const std::vector<double>& b, std::vector<double>& phi, double omega,
                     jobs::JobSystem* jobs = nullptr);

// Sweeps from phi = 0 until the relative residual reaches settings.tolerance or
// settings.max_iterations sweeps ran; the history holds the residual after every sweep.
[[nodiscard]] SolveReport solve_gauss_seidel(const DiffusionSystem& s, const SolveSettings& settings,
                                             jobs::JobSystem* jobs = nullptr);

}  // namespace brume::clouds

// PROBLEM.json of `brume-reference diffusion`: parsed into a BoxProblem, probes and solver settings.
//
//   size [nx, ny, nz]   cells (>= 1); nodes at the cell corners, (nx+1)(ny+1)(nz+1) of them
//   h                   cell size (m)
//   D, sigma_a          numbers, for the whole domain
//   sources             optional [{"index": [i, j, k], "Q": q}]: q added at that node
//   boundary            every face "x-", "x+", "y-", "y+", "z-", "z+": {"type": "dirichlet", "value": v},
//                       {"type": "neumann"} or {"type": "robin", "A": a}
//   probes              optional [{"index": [i, j, k]} | {"m": [x, y, z]}] (absent: every node)
//   tolerance           optional relative residual, default 1e-10
//   solver              optional "multigrid" (default) or "gauss_seidel"
//   cycle               optional "V" (default), "W" or "F"
//   max_cycles          optional, default 200 (multigrid) or 1000000 (gauss_seidel sweeps)
// Unknown fields are errors (a misspelt optional field would otherwise be silently ignored).
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/clouds/box_problem.hpp"
#include "brume/clouds/diffusion_solver.hpp"

namespace brume::clouds {

struct Probe {
  bool at_node = true;
  std::array<std::uint32_t, 3> node{0, 0, 0};
  std::array<double, 3> m{0, 0, 0};
};

struct DiffusionProblem {
  BoxProblem box;
  std::vector<Probe> probes;  // empty: report every node
  DiffusionSolverSettings solver;
};

// Errors name the field: "boundary.x+.A: -1 (must be finite and > 0)", "probes[3].m: ...".
[[nodiscard]] Result<DiffusionProblem> parse_diffusion_problem(const nlohmann::json& j);

}  // namespace brume::clouds

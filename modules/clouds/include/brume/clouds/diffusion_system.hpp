// DiffusionSystem: the linear system A phi = b of a diffusion problem on a lattice of nodes, in the
// 7-point, conservative (finite-volume) form every assembly in this module produces.
//
// Row p of an active node: diag[p] phi[p] - sum over its six neighbours q of c(p,q) phi[q] = rhs[p],
// with diag[p] = sink[p] + sum of c(p,q). Everything is integrated over the node's control volume
// (units: flux), so A is symmetric and an M-matrix: conductances c >= 0, sinks >= 0. The sink holds
// absorption (sigma_a V) and whatever couples the node to a known value (a Dirichlet node, a
// Robin surface); the known part of that coupling is already in rhs. Inactive nodes (Dirichlet,
// empty cells) are not unknowns: no link reaches them and the solvers never read their phi.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace brume::jobs {
class JobSystem;
}

namespace brume::clouds {

struct DiffusionSystem {
  std::array<std::uint32_t, 3> size{0, 0, 0};  // nodes along x, y, z; index (k * ny + j) * nx + i
  std::vector<std::uint8_t> active;            // 1: unknown
  // link[a][p]: conductance between p and its +a neighbour (0 at the lattice edge or when either
  // end is inactive).
  std::array<std::vector<double>, 3> link;
  std::vector<double> sink;
  std::vector<double> diag;  // sink + incident links, kept so sweeps do not re-add them
  std::vector<double> rhs;
  std::vector<double> known;  // value reported for inactive nodes (Dirichlet value, 0 when empty)

  [[nodiscard]] std::size_t node_count() const {
    return static_cast<std::size_t>(size[0]) * size[1] * size[2];
  }
  [[nodiscard]] std::size_t index(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return (static_cast<std::size_t>(k) * size[1] + j) * size[0] + i;
  }
};

// Sizes every array for `size` nodes: all inactive, zero coefficients.
[[nodiscard]] DiffusionSystem make_empty_system(std::array<std::uint32_t, 3> size);

// Recomputes diag from sink and links, and zeroes links that touch an inactive node.
void finalize_system(DiffusionSystem& s);

// r = rhs - A phi on active nodes, 0 elsewhere. Parallel over z-slices when jobs is given;
// the result does not depend on the thread count.
void compute_residual(const DiffusionSystem& s, const std::vector<double>& phi, std::vector<double>& r,
                      jobs::JobSystem* jobs = nullptr);

// Euclidean norm over active nodes, summed slice by slice in a fixed order (thread-count independent).
[[nodiscard]] double active_norm(const DiffusionSystem& s, const std::vector<double>& v,
                                 jobs::JobSystem* jobs = nullptr);

// ||rhs - A phi|| / ||rhs|| (||rhs - A phi|| when rhs is 0).
[[nodiscard]] double relative_residual(const DiffusionSystem& s, const std::vector<double>& phi,
                                       jobs::JobSystem* jobs = nullptr);

// phi with every inactive node set to its known value: what solvers return.
void apply_known_values(const DiffusionSystem& s, std::vector<double>& phi);

}  // namespace brume::clouds

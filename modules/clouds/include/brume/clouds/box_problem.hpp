// BoxProblem: a diffusion problem on a box with one boundary condition per face, discretised
// vertex-centred: the box [0, nx h] x [0, ny h] x [0, nz h] of nx*ny*nz cells has its nodes at the
// cell corners (i h, j h, k h), i = 0..nx, so (nx+1)(ny+1)(nz+1) nodes and nodes ON every face.
//
//   -div(D grad phi) + sigma_a phi = S,  on each face one of
//   dirichlet: phi = value (the face's nodes are fixed);
//   neumann:   d phi / dn = 0;
//   robin:     phi + 2 A D d phi / dn = 0, n outward (Marshak's condition for A = 1).
//
// Finite volumes on the dual cells: a face node's control volume is cut in half by the face
// (a quarter on an edge, an eighth at a corner), a neumann face adds no flux, a robin face the
// outward flux phi / (2 A) through the node's share of the face. This is the same equation as the
// centred ghost value phi_{-1} = phi_1 - h phi_0 / (A D) on the full stencil, and it keeps A
// symmetric. A point source of strength q at a node adds q to that node's row (q / h^3 per unit
// volume at an interior node). Face coefficients: D on the link between two nodes is their
// harmonic or arithmetic mean.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/clouds/diffusion_system.hpp"

namespace brume::clouds {

enum class FaceMean { harmonic, arithmetic };

struct FaceCondition {
  enum class Type { dirichlet, neumann, robin } type = Type::neumann;
  double value = 0.0;  // dirichlet
  double A = 1.0;      // robin; > 0
};

struct PointSource {
  std::array<std::uint32_t, 3> node{0, 0, 0};
  double strength = 0.0;
};

struct BoxProblem {
  std::array<std::uint32_t, 3> cells{0, 0, 0};  // >= 1 each
  double h = 1.0;                               // cell size (m), > 0
  // Per node (x fastest), or one value for the whole box when the vector has one entry.
  std::vector<double> diffusion{1.0};   // D > 0
  std::vector<double> absorption{0.0};  // sigma_a >= 0
  std::vector<double> source_density;   // S per unit volume per node; empty = none
  std::vector<PointSource> sources;
  std::array<FaceCondition, 6> faces{};  // x-, x+, y-, y+, z-, z+
  FaceMean face_mean = FaceMean::harmonic;

  [[nodiscard]] std::array<std::uint32_t, 3> nodes() const { return {cells[0] + 1, cells[1] + 1, cells[2] + 1}; }
};

inline constexpr const char* kFaceNames[6] = {"x-", "x+", "y-", "y+", "z-", "z+"};

// Errors name the field: "h", "D", "sigma_a", "sources[2].index", "boundary.x+.A", ... and also
// reject a problem with no unique solution (no absorption, no dirichlet or robin face).
[[nodiscard]] Status validate(const BoxProblem& p);

// A node on two dirichlet faces takes the value of the first in x-, x+, y-, y+, z-, z+ order.
// The problem must validate.
[[nodiscard]] DiffusionSystem assemble_box_problem(const BoxProblem& p);

// phi (all nodes) trilinearly interpolated at m (metres) inside the box; m must lie in it.
[[nodiscard]] double interpolate_at(const BoxProblem& p, const std::vector<double>& phi, std::array<double, 3> m);

}  // namespace brume::clouds

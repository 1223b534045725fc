// The cloud's diffusion problem (Max et al. 2004, section 2), assembled cell-centred on its voxels.
//
// Unknown: I0, the sphere-averaged diffuse radiance (W m^-2 sr^-1), one node per voxel centre.
// With kappa = extinction (1/m), albedo a and HG asymmetry g per voxel:
//   sigma_tr = kappa (1 - a g)   (the paper's "transport cross section": the reduced extinction
//                                 sigma_t' of the dipole literature; NOT the effective attenuation
//                                 sqrt(sigma_a / D) that tests/data/reference/diffusion.json calls
//                                 sigma_tr)
//   D        = 1 / (3 sigma_tr),  sigma_a = kappa (1 - a)
//   -div(D grad I0) + sigma_a I0 = Q0 - div(3 D Q1)
// which is the paper's eq. (4), div(grad I0 / (3 sigma_tr)) - sigma_a I0 = -Q0 + div(Q1 / sigma_tr),
// with 1 / sigma_tr = 3 D. Q0 and Q1 are the first-scattered source averaged over the sphere with
// the paper's 1/(4 pi) (eqs. 5, 6), so the fluence-form equation (phi = 4 pi I0) is this one times
// 4 pi. The diffuse flux is J = I1 / 3 = -D grad I0 + 3 D Q1 and the equation is div J = Q0 - sigma_a I0.
//
// Boundary: a voxel is empty when kappa <= empty_extinction; outside the grid counts as empty. On
// every face between a full and an empty voxel, Marshak's condition of no inward diffuse flux,
// I0 + (2/3) I1 . n_in = 0, i.e. J . n_out = I0 / (2 A) with A = 1 (A > 1 models a reflecting
// boundary), holds at the face, imposed through a ghost value in the empty voxel:
//   J_out = (2 D I0_full + 3 D h Q1 . n_out) / (4 A D + h)     (D, Q1 of the full voxel)
// The ghost is per face, so an empty voxel between two full ones has a different ghost for each
// (the paper's "temporary value"). Face coefficients: harmonic or arithmetic mean of the two
// voxels' D (the paper uses the arithmetic mean); 3 D Q1 on a face is the arithmetic mean of the
// two voxels' values (it is a flux, of either sign).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/box_problem.hpp"
#include "brume/clouds/diffusion_system.hpp"

namespace brume::clouds {

struct CloudDiffusionInput {
  std::array<std::uint32_t, 3> size{0, 0, 0};  // voxels
  std::array<double, 3> spacing{1, 1, 1};      // voxel edge lengths (m)
  std::vector<float> extinction;               // kappa per voxel (1/m), x fastest
  double albedo = 0.99;                        // [0, 1]
  double g = 0.85;                             // (-1, 1)
  std::vector<float> q0;                       // per voxel
  std::vector<glm::vec3> q1;                   // per voxel; empty = 0
  double marshak_A = 1.0;                      // > 0
  double empty_extinction = 0.0;               // voxels with kappa <= this are empty
  FaceMean face_mean = FaceMean::arithmetic;
};

// Errors name the field ("extinction", "q0", "spacing", ...) and the voxel.
[[nodiscard]] Status validate(const CloudDiffusionInput& in);

// The input must validate. Empty voxels are inactive (their I0 is reported as 0).
[[nodiscard]] DiffusionSystem assemble_cloud_diffusion(const CloudDiffusionInput& in);

}  // namespace brume::clouds

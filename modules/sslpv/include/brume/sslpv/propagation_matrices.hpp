// The LPV transfer matrices, computed by numerical integration (never typed in).
//
// Unit cells; the destination cell is [-1/2, 1/2]^3 and the source cell's centre sits at one of the
// six axial offsets. Seen from the source centre, each of the destination's 5 faces that it does not
// share with the source subtends a solid angle; the flux of the source intensity through the face,
//   Phi_f = sum_k c_k W_fk,  W_fk = integral over the face of Y_k(w) dw,
// is re-emitted from the destination as a clamped cosine lobe about the face's outward normal n_f,
// intensity (Phi_f / pi) max(0, n_f.w), whose SH coefficients are (Phi_f / pi) Z(n_f). So
//   c_dest = M_s c_src,  M_s = sum_f Z(n_f) W_f^T / pi   (rows are destination coefficients).
#pragma once

#include <array>

#include "brume/sslpv/sh2.hpp"

namespace brume::sslpv {

using Mat4 = std::array<std::array<double, 4>, 4>;

// Where the SOURCE cell sits relative to the destination, in this order.
enum class SourceSide : int { minus_x = 0, plus_x, minus_y, plus_y, minus_z, plus_z };
inline constexpr int kSourceSides = 6;
// The unit offset of a side (integers, as a direction).
[[nodiscard]] Dir3 source_offset(SourceSide s);

// One face's share of a transfer.
struct FaceTransfer {
  double solid_angle = 0.0;  // of the face seen from the source centre
  Sh2 w{};                   // integral over the face of each Y_k
  Sh2 z{};                   // projection of max(0, n_f.w), by quadrature over the hemisphere about n_f
  Mat4 m{};                  // Z W^T / pi
};

// The face of the destination with outward normal `face_normal` (an axis, not the shared face) seen
// from the source at side s, integrated with an order x order Gauss-Legendre rule over the face.
[[nodiscard]] FaceTransfer face_transfer(SourceSide s, Dir3 face_normal, int order);

// M_s summed over the 5 non-shared faces.
[[nodiscard]] Mat4 propagation_matrix(SourceSide s, int order);

// All six, computed once (order 48, converged to ~1e-15) on first use; thread-safe.
[[nodiscard]] const std::array<Mat4, kSourceSides>& propagation_matrices();

}  // namespace brume::sslpv

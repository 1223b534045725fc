// 2-band real spherical harmonics (4 coefficients), in the order and normalisation of
// tests/data/reference/lpv_propagation.json:
//   index 0: Y00  = 1/(2 sqrt(pi))
//   index 1: Y1-1 = sqrt(3/(4 pi)) y
//   index 2: Y10  = sqrt(3/(4 pi)) z
//   index 3: Y11  = sqrt(3/(4 pi)) x
// (orthonormal on the unit sphere, no Condon-Shortley sign). An intensity I(w) = sum_k c_k Y_k(w)
// carries the flux  integral I dw = 2 sqrt(pi) c0.
#pragma once

#include <array>

namespace brume::sslpv {

using Sh2 = std::array<double, 4>;

inline constexpr double kY00 = 0.28209479177387814347;  // 1 / (2 sqrt(pi))
inline constexpr double kY1 = 0.48860251190291992159;   // sqrt(3 / (4 pi))

struct Dir3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// The four basis functions at a unit direction.
[[nodiscard]] Sh2 sh2_basis(Dir3 w);
// sum_k c_k Y_k(w).
[[nodiscard]] double sh2_eval(const Sh2& c, Dir3 w);
// Total flux of the intensity c: integral over the sphere of sh2_eval = 2 sqrt(pi) c0.
[[nodiscard]] double sh2_flux(const Sh2& c);

// Projection of the clamped cosine max(0, n.w) about the unit normal n (closed form:
// c0 = sqrt(pi)/2, band 1 = sqrt(pi/3) n).
[[nodiscard]] Sh2 sh2_clamped_cosine(Dir3 n);

// The band-1 coefficient along the normal after rotating c into the frame whose z axis is n
// (zyz Euler angles tan(alpha) = ny/nx, cos(beta) = nz, gamma = 0):
//   c10(n) = sin(alpha) sin(beta) c1-1 + cos(beta) c10 + cos(alpha) sin(beta) c11.
// c00 is rotation invariant. n must be a unit vector; at n = +-z alpha is taken as 0.
[[nodiscard]] double sh2_c10_in_normal_frame(const Sh2& c, Dir3 n);

// The factor K of the exit radiance Lo = T(wi, wo) * K / A for the accumulated intensity c of the
// cell at a surface point with unit normal n (into the object, toward where the light is) and the
// equivalent area light of cross-section A:
//   K = 2 (sqrt(1/(4 pi)) c00 + 1/2 sqrt(3/(4 pi)) c10(n)),
// which equals (1/pi) * integral over the hemisphere about n of I(w) dw (un-weighted, not cosine).
[[nodiscard]] double sh2_exit_factor(const Sh2& c, Dir3 n);

}  // namespace brume::sslpv

// Solid angles of a light's reflective shadow map (RSM) texels, as in the paper's Sec. 3.1.
//
// The map spans a rectangle at unit distance from the light: width 2 tan(FOV/2), height
// 2 alpha tan(FOV/2), alpha the HEIGHT-TO-WIDTH aspect ratio, Nx x Ny texels. A texel whose centre
// is seen at angle theta_p off the axis subtends
//   dw_p = 4 alpha tan^2(FOV/2) cos^3(theta_p) / (Nx Ny)
// (its area over the squared distance, times the cosine of its tilt), and a point light of
// intensity I sends the flux Phi_p = I dw_p through it.
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"

namespace brume::sslpv {

struct ShadowMapDesc {
  double fov = 0.0;    // full angle across the width, radians, (0, pi)
  double alpha = 1.0;  // height / width, > 0
  std::uint32_t nx = 0, ny = 0;
};

[[nodiscard]] Status validate_shadow_map(const ShadowMapDesc& d);

// dw_p of texel (i, j), 0 <= i < nx, 0 <= j < ny.
[[nodiscard]] double rsm_texel_solid_angle(const ShadowMapDesc& d, std::uint32_t i, std::uint32_t j);
// Sum over every texel.
[[nodiscard]] double rsm_solid_angle_sum(const ShadowMapDesc& d);
// The exact solid angle of the map's rectangle: 4 asin(a b / sqrt((1 + a^2)(1 + b^2))), a and b its
// half-width and half-height at unit distance.
[[nodiscard]] double rsm_frustum_solid_angle(const ShadowMapDesc& d);

}  // namespace brume::sslpv

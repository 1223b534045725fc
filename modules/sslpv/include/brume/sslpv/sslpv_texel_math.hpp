// The per-texel and per-pixel float arithmetic of the SSLPV passes, one definition for the null
// device's kernels; sslpv_common.glsl spells the same operations for GL.
#pragma once

#include <array>
#include <glm/vec3.hpp>

#include "brume/sslpv/sslpv_blocks.hpp"

namespace brume::sslpv {

// The flux reaching the surface point p through the RSM texel whose centre is at window
// coordinates (fx, fy) of its face: Phi = I(w) dw with dw = (2 t / N)^2 cos^3(theta) for a
// perspective face (t = tan of its half field of view, theta the texel centre's angle to the axis:
// the solid-angle formula of TECHNIQUES.md section 3 at aspect 1), or E A for a directional face (A
// the texel's area across the beam). Spot lights weigh I by the core's cone falloff t^2, bounded
// lights by its range window, as scene-lighting does.
[[nodiscard]] glm::vec3 rsm_texel_flux(const RsmFaceBlock& face, float fx, float fy, glm::vec3 p);

// Solid angle of the texel at (fx, fy) of a perspective face (the dw above).
[[nodiscard]] float rsm_texel_solid_angle(float tan_half_fov, float texels, float fx, float fy);

// Unpolarised Fresnel transmittance into a medium of relative index eta at cos_i in [0, 1]; 0
// under total internal reflection (eta < 1).
[[nodiscard]] float fresnel_transmittance_f(float cos_i, float eta);

// SH per unit flux of the virtual point light of a texel: light travelling along unit w meets the
// surface of outward unit normal n; the refracted direction wt carries (1/pi) T max(0, wt.w').
// Returns false (nothing injected) when the light reaches the surface from behind or is totally
// reflected.
[[nodiscard]] bool texel_vpl_per_flux(glm::vec3 w, glm::vec3 n, float eta, std::array<float, 4>& c);

// K = 2 (Y00 c0 + 1/2 Y1 c10(n)) = (1/pi) times the integral of I over the hemisphere about the
// unit outward normal n: light leaving the object through the surface travels along w.n > 0.
[[nodiscard]] float exit_factor_f(const std::array<float, 4>& c, glm::vec3 n);

}  // namespace brume::sslpv

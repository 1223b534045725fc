// Which point lights a view ray's in-scatter may leave out, and what leaving one out can cost.
//
// A point light of intensity I at distance D from the eye, in a homogeneous medium (extinction kt,
// scattering albedo kt, phase p <= p_max), scatters into a view ray segment whose nearest point is
// rho from the light at most
//   L <= albedo kt p_max I pi e^{-kt D} / rho
// (light_cull.hpp derives it for the infinite line, rho = h; for a segment whose nearest point is an
// end, with h the line's distance and u the end's distance past the foot of the perpendicular,
// int ds / r^2 over the segment <= (1/h) atan(h/u) <= min(1/u, pi/(2h)) <= pi/rho since
// rho^2 = h^2 + u^2). A light is left out of a ray when that bound is below `cutoff` in every
// channel, i.e. when rho exceeds the light's radius
//   rho_cut = max_c albedo_c kt_c I_c e^{-kt_c D} * (p_max pi / cutoff),
// so a pixel loses at most (lights left out) x cutoff of albedo La per channel. airlight_resolve.frag
// evaluates the same two functions in the same float order (airlight_inscatter_cull.glsl).
#pragma once

#include <glm/vec3.hpp>

namespace brume::airlight {

// p_max pi / cutoff, the factor of the radius; the Henyey-Greenstein maximum
// (1 + |g|) / (4 pi (1 - |g|)^2) also bounds its truncated Legendre series (render::medium_cull_radius_m).
// cutoff in W/(m^2 sr), > 0; |g| < 1.
[[nodiscard]] float inscatter_cull_scale(float g, float cutoff_w_per_m2_sr);

// rho_cut of a light at distance `dsv` from the eye (metres); kt, albedo and intensity per channel.
[[nodiscard]] float inscatter_cull_radius_m(glm::vec3 intensity_w_per_sr, float dsv, glm::vec3 kt, glm::vec3 albedo,
                                            float scale);

// The distance from a point at `s` (relative to the eye) to the view ray segment from the eye along
// the unit `dir` to `d_vp` metres (d_vp < 0: the ray runs to infinity).
[[nodiscard]] float ray_segment_distance_m(glm::vec3 s, glm::vec3 dir, float d_vp);

}  // namespace brume::airlight

// Surface radiance Lp = Lp,d + Lp,a of Hong et al. (Eq. 10, 11, 16) for one light: CPU reference and tabulated.
//
// BRDF as in the paper: Lambertian kd (no 1/π: kd is the ratio of radiance to irradiance) plus
// Phong ks cos^n θs' about the reflected view direction R, reparameterised as the paper does
// (no extra cos θi in the Phong term). Lp,a integrates the airlight arriving from every
// direction of the hemisphere (unoccluded, to infinity) through that BRDF.
#pragma once

#include <array>

#include "brume/airlight/airlight_params.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/airlight/j_table.hpp"

namespace brume::airlight {

struct SurfaceSample {
  double dsp = 1.0;          // surface point – light distance, m
  double cos_theta_s = 1.0;  // normal · direction to the light
  double cos_theta_r = 1.0;  // reflected view direction · direction to the light
  double kd = 1.0;           // diffuse coefficient
  double ks = 0.0;           // Phong coefficient
  double n = 1.0;            // Phong exponent, >= 1
};

// Lp,d = I0 e^{−κt d_sp} / d_sp² (kd cos θs + ks cos^n θs'), cosines clamped at 0.
[[nodiscard]] double surface_direct(const SurfaceSample& s, double kt, double intensity);

// Lp,a = (I0 κt / d_sp) Σ_c w_c [kd J_c(T, θs, 1) + ks J_c(T, θs', n)] in double (no tables).
[[nodiscard]] double surface_airlight_exact(const SurfaceSample& s, double kt, double intensity,
                                            const AirlightPhase& phase);

// The same from the J tables in float as the shader does it (`table` matches the phase mode).
[[nodiscard]] float surface_airlight_tabulated(const SurfaceSample& s, double kt, double intensity,
                                               const AirlightPhase& phase, const JTable& table);

// The channel-independent float part of a surface lookup (table rows, layer, scales' cosines):
// computed once per light and shared by a pixel's channels.
struct SurfaceGeometryF {
  float d = 1.0f;              // d_sp, clamped like surface_direct
  float cos_s = 1.0f, cos_r = 1.0f;  // clamped to [−1, 1]
  float b_s = 0.0f, b_r = 0.0f;      // θ / π of the diffuse and Phong lookups
  float layer = 0.0f;          // 2 log2(n)
  float inv_n1 = 0.5f;         // 1 / (n + 1)
};
[[nodiscard]] SurfaceGeometryF surface_geometry(const SurfaceSample& s);
// Lp,a per unit kd and per unit ks for one channel (`pw` = phase_weights(phase)), before the clamp:
// Lp,a = max(0, kd·x + ks·y), as airlight_surface_la_terms in the shader.
[[nodiscard]] std::array<float, 2> surface_airlight_terms(const SurfaceGeometryF& g, float kt, float intensity,
                                                          const PhaseWeights& pw, const JTable& table);

}  // namespace brume::airlight

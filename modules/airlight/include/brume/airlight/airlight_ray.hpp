// One view ray against one point light in the angle form of Sun et al. / Hong et al., plus the phase it sees.
//
// Conventions (checked against tests/data/reference/airlight_point_light.json):
//  * viewer at the origin, light at distance dsv (m), γ = angle between the view direction and
//    the direction to the light, the ray runs from 0 to `length` (m; +inf when nothing is hit);
//  * h = dsv sin γ (closest approach), t = dsv cos γ (where it happens along the ray);
//  * the scattering angle θ is between light's travel direction (light → point) and the
//    direction point → eye; θ = 0 is forward scattering. Substituting x − t = h tan τ gives
//    θ = τ + π/2 = 2ξ with ξ = π/4 + τ/2.
#pragma once

#include <limits>

#include "brume/airlight/airlight_params.hpp"

namespace brume::airlight {

struct AirlightRay {
  double dsv = 1.0;          // viewer–light distance, m
  double gamma = 0.0;        // angle between the view ray and the direction to the light, rad, [0, π]
  double kt = 0.0;           // extinction coefficient, 1/m (albedo 1: scattering = extinction)
  double length = std::numeric_limits<double>::infinity();  // ray length d_vp, m
  double intensity = 1.0;    // I0, W/sr
};

// The phase function the model uses at cos θ: exact HG, or the truncated series of order N.
[[nodiscard]] double phase_value(const AirlightPhase& phase, double cos_theta);

// The frame paths' regularisation (tables, shader, airlight_fallback): h clamped to
// BRUME_AIRLIGHT_MIN_DISTANCE, so a ray through a point light sees a finite glow. It costs accuracy
// only for h < h_min, where the frame shows La(h_min) instead of La(h) ~ 1/h: the peak part is low by
// the factor h / h_min (50% at h = 0.5 mm). airlight_exact does not use it.
[[nodiscard]] double regularised_h(const AirlightRay& ray);

}  // namespace brume::airlight

// Single-scattering in-scatter from a directional light (the sun) over lit intervals: a closed form.
//
// Model: the light travels along the unit `travel` with irradiance E0 (W/m²) on the plane through
// `entry` perpendicular to it: the light-side cap of the orthographic shadow volume, where the sun
// enters the medium. A point P of the medium receives E0 e^{−κt s(P)}, s(P) = (P − entry)·travel
// (m along the sun path, no 1/d² falloff); points with s < 0 lie outside the volume and get none.
// The scattering angle is fixed along a ray: cos θ = −travel·dir. With s(x) = s0 + x (dir·travel)
// and k = κt (1 + dir·travel) >= 0:
//   La[a, b] = κt p(θ) E0 ∫_a^b e^{−κt (s(x) + x)} dx = κt p(θ) E0 e^{−κt (s(a) + a)} (1 − e^{−k (b − a)}) / k,
// (b − a at k = 0: looking straight at the sun), each interval first cut to s >= 0.
#pragma once

#include <glm/vec3.hpp>
#include <span>

#include "brume/airlight/airlight_params.hpp"
#include "brume/light_volumes/lit_interval.hpp"

namespace brume::light_volumes {

struct DirectionalLightRay {
  glm::dvec3 eye{0.0};
  glm::dvec3 dir{0.0, 0.0, -1.0};     // unit
  glm::dvec3 travel{0.0, -1.0, 0.0};  // unit direction the light travels
  glm::dvec3 entry{0.0};              // a point on the plane where the light enters the medium
  double kt = 0.0;                    // extinction = scattering, 1/m
  double irradiance = 1.0;            // E0 at the entry plane, W/m²
};

// ∫_a^b (0 <= a <= b, b may be +inf).
[[nodiscard]] double directional_inscatter_interval(const DirectionalLightRay& ray,
                                                    const airlight::AirlightPhase& phase, double a, double b);

[[nodiscard]] double directional_inscatter(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase,
                                           std::span<const LitInterval> lit);

// ∫_0^x (the +F / −F of a directional light's volume faces).
[[nodiscard]] double directional_antiderivative(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase,
                                                double x);

}  // namespace brume::light_volumes

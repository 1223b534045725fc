// Single-scattering in-scatter from a point light over the lit intervals of a view ray (double, pure functions).
//
// Model (tests/data/reference/lit_intervals.json's conventions): homogeneous medium, extinction
// κt = scattering (albedo 1), point light of intensity I0 (W/sr) at `light`, viewer at `eye`
// looking along the unit `dir`. The ray is lit on the given intervals and shadowed elsewhere;
// shadows do not change attenuation. With x the distance from the eye and d(x) the distance from
// the light:
//   La = Σ_i ∫_{a_i}^{b_i} κt p(θ(x)) I0 e^{−κt d(x)} / d(x)² e^{−κt x} dx,
// θ between the light's travel direction (light → point) and point → eye; θ = 0 is forward.
//
// Two evaluations of one interval, both free of the F(b) − F(a) cancellation:
//  * exact HG (any AirlightPhase; the default path): the eye moved to the interval's start,
//    La[a, b] = e^{−κt a} · airlight_exact(ray from a + dir·0 of length b − a) — brume_airlight's
//    double quadrature of the angle form (airlight_exact.hpp), which is exact in the phase;
//  * isotropic (g = 0): Sun et al.'s form La[a, b] = A0 [F(A1, ξ(b)) − F(A1, ξ(a))],
//    A0 = κt I0 e^{−κt t} / (2π h), A1 = κt h, ξ(x) = π/4 + ½ atan((x − t)/h), written as
//    κt I0 e^{−κt (a + d(a))} / (2π h) · sun_f_scaled_difference(A1, ξ(a), ξ(b) − ξ(a)).
// The light on the ray (h = 0) takes the exact path (its closed forms; +inf where the light lies on
// a lit interval).
#pragma once

#include <glm/vec3.hpp>
#include <limits>
#include <span>

#include "brume/airlight/airlight_params.hpp"
#include "brume/light_volumes/lit_interval.hpp"

namespace brume::light_volumes {

struct PointLightRay {
  glm::dvec3 eye{0.0};
  glm::dvec3 dir{0.0, 0.0, -1.0};  // unit
  glm::dvec3 light{0.0};           // light position, m
  double kt = 0.0;                 // extinction = scattering, 1/m
  double intensity = 1.0;          // I0, W/sr
};

// Exact HG phase at asymmetry g: the default phase of the light volumes.
[[nodiscard]] inline airlight::AirlightPhase exact_hg(double g) { return {airlight::PhaseMode::kExact, g, 0}; }

// ∫_a^b of the in-scatter (0 <= a <= b, b may be +inf), by the exact path.
[[nodiscard]] double point_inscatter_interval(const PointLightRay& ray, const airlight::AirlightPhase& phase, double a,
                                              double b);

// The same for the isotropic phase through Sun et al.'s special function.
[[nodiscard]] double point_inscatter_interval_isotropic(const PointLightRay& ray, double a, double b);

// Σ over the lit intervals: isotropic exact-mode phases (g = 0) go through Sun et al.'s F, every
// other phase through the exact path.
[[nodiscard]] double point_inscatter(const PointLightRay& ray, const airlight::AirlightPhase& phase,
                                     std::span<const LitInterval> lit);

// The antiderivative along the ray, F(x) = ∫_0^x: what a light volume's back faces add (+F) and
// front faces subtract (−F) at eye distance x. Σ F(b) − F(a) equals point_inscatter up to the
// cancellation a difference of two F has where an interval holds little of F.
[[nodiscard]] double point_antiderivative(const PointLightRay& ray, const airlight::AirlightPhase& phase, double x);

// The ray's checks: finite eye and light, unit-length direction (within 1e-9), κt and I0 as the
// airlight module checks them (validate_medium_params, validate_point_light), g in (−1, 1).
[[nodiscard]] Status validate_point_light_ray(const PointLightRay& ray, const airlight::AirlightPhase& phase,
                                              std::string_view where);

}  // namespace brume::light_volumes

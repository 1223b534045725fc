// The brute-force reference of the light volumes: a ray march against the same shadow face (midpoint rule, exact HG phase).
//
// Two readings of the map decide whether a point is lit:
//  * kTexel: the map as the lighting pass reads it without filtering — the nearest texel's depth,
//    lit where the point's window depth is not beyond it (outside the face: unlit);
//  * kMesh: the light-volume mesh's own surface — the depth linearly interpolated over the same
//    triangles of texel centres the mesh has (planar in world, so planar in window coordinates),
//    outside the texel centres' square unlit. A march with kMesh converges to the light volumes'
//    exact La; with kTexel it differs from it by the texel-scale edge mismatch.
#pragma once

#include <glm/vec3.hpp>

#include "brume/airlight/airlight_params.hpp"
#include "brume/light_volumes/directional_inscatter.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/light_volumes/shadow_face.hpp"

namespace brume::light_volumes {

enum class ShadowReading { kTexel, kMesh };

[[nodiscard]] bool face_lit(const ShadowFace& face, glm::dvec3 p, ShadowReading reading);

// Midpoint rule over [0, length] (finite, m) with `samples` points: Σ Δx κt p(θ) I0 e^{−κt (d + x)} / d² V(x).
[[nodiscard]] double march_point_inscatter(const PointLightRay& ray, const airlight::AirlightPhase& phase,
                                           const ShadowFace& face, ShadowReading reading, double length, int samples);

// The same for a directional light (its model in directional_inscatter.hpp).
[[nodiscard]] double march_directional_inscatter(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase,
                                                 const ShadowFace& face, ShadowReading reading, double length,
                                                 int samples);

}  // namespace brume::light_volumes

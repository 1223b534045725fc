// The light-volume mesh of one shadow face (Billeter et al. 2010) and a view ray against it: the ray's sorted lit intervals.
//
// Mesh: one vertex per texel, at the texel's light ray displaced to its stored depth; two triangles
// per 2x2 block of texel centres (split along the (i, j)-(i+1, j+1) diagonal); closed by the side
// faces from the grid's boundary to the light — the matrix's centre of projection, so the sides lie
// in the frustum's planes — (perspective) or, for an orthographic face, by side
// quads to the near plane (window depth 0) and that plane's square as a cap. It covers the texel
// centres' square, not the half texel beyond them. Faces are oriented outwards (checked by the
// mesh's signed volume), so a ray's crossings alternate entry / exit.
#pragma once

#include <array>
#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>
#include <vector>

#include "brume/light_volumes/lit_interval.hpp"
#include "brume/light_volumes/shadow_face.hpp"

namespace brume::light_volumes {

struct LightVolumeMesh {
  std::vector<glm::dvec3> vertices;            // world, m
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

[[nodiscard]] LightVolumeMesh build_light_volume_mesh(const ShadowFace& face);

// Volume enclosed (m³; > 0 for a well-formed mesh).
[[nodiscard]] double enclosed_volume(const LightVolumeMesh& mesh);

// The mesh's winding number about p: 1 inside, 0 outside (½ on the surface), from the triangles'
// signed solid angles — robust where faces coincide.
[[nodiscard]] double winding_number(const LightVolumeMesh& mesh, glm::dvec3 p);

// The ray eye + x dir (dir unit), x in [0, length], against the mesh: every crossing with x > 0,
// sorted; the inside count starts at the eye's winding number (the eye inside a volume) and moves
// by +1 per entry, −1 per exit (two crossings of one kind at one distance — the ray through an
// edge two triangles share — count once). Lit intervals are the stretches where it is positive,
// cut to [0, length].
[[nodiscard]] std::vector<LitInterval> lit_intervals(const LightVolumeMesh& mesh, glm::dvec3 eye, glm::dvec3 dir,
                                                     double length = std::numeric_limits<double>::infinity());

}  // namespace brume::light_volumes

// ShadowFace: one face of a shadow map as the light volumes read it — depth texels and view_proj, in double.
//
// The texels are what render::ShadowMaps stores (shadow_maps.hpp): window depth in [0, 1] of the
// nearest caster along texel (x, y)'s light ray, rows from the bottom; texel (x, y) at depth z is
// the world point inverse(view_proj) * (2 uv − 1, 2 z − 1, 1), divided by w, uv = ((x, y) + ½) / r.
// Perspective faces (point, spot) have their apex at the light; orthographic ones (directional
// cascades) a near plane (window depth 0) on the light's side.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <span>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/render/shadow_maps.hpp"

namespace brume::light_volumes {

struct ShadowFace {
  glm::dmat4 view_proj{1.0};      // world -> the face's clip space (GL: z in [−w, w])
  glm::dmat4 inv_view_proj{1.0};
  std::uint32_t resolution = 0;   // r texels per side
  std::vector<float> depth;       // r * r window depths, index y * r + x, row 0 at the bottom
  bool orthographic = false;
  glm::dvec3 light{0.0};          // perspective: the light position (the apex), m
};

// A face from its matrix and texels; checks r >= 2, r * r texels, each finite in [0, 1], an
// invertible matrix, and for a perspective face that the apex lies behind the near plane.
[[nodiscard]] Result<ShadowFace> make_shadow_face(const glm::mat4& view_proj, std::uint32_t resolution,
                                                  std::span<const float> depth, bool orthographic, glm::dvec3 light,
                                                  std::string_view where);

// Face `face` of a ShadowRecord, its texels cut from the map's depth layers (`layers`: size x size
// texels per layer, layer after layer, as a readback of the depth array gives them), at the tile
// shadow_sampling's shadow_tile() names.
[[nodiscard]] Result<ShadowFace> shadow_face_from_record(const render::ShadowRecord& record, int face,
                                                         std::span<const float> layers, std::uint32_t size,
                                                         std::string_view where);

// The world point texel (x, y) stores at window depth `depth` (double).
[[nodiscard]] glm::dvec3 texel_world(const ShadowFace& face, double x, double y, double depth);

// World point -> (u, v, window depth, w): u, v in texel units (texel centres at i + ½), w the clip
// w (> 0 in front of a perspective light; 1 for orthographic faces).
[[nodiscard]] glm::dvec4 face_coordinates(const ShadowFace& face, glm::dvec3 p);

}  // namespace brume::light_volumes

// Where a shadow face lies in the frame's depth array, and the world point one of its texels stores.
#include "brume/render/shadow_maps.hpp"

#include <glm/matrix.hpp>

namespace brume::render {

ShadowTile shadow_tile(const ShadowRecord& record, int face) {
  const glm::vec4 extent = record.extent;
  const int per_row = static_cast<int>(1.0f / extent.y + 0.5f);
  const int tile = record.info.w + face;
  const int in_layer = tile % (per_row * per_row);
  ShadowTile t;
  t.origin_uv = glm::vec2(static_cast<float>(in_layer % per_row), static_cast<float>(in_layer / per_row)) * extent.y;
  t.layer = static_cast<std::uint32_t>(extent.w + static_cast<float>(tile / (per_row * per_row)));
  const auto r = static_cast<std::uint32_t>(extent.x);
  t.origin_texel = glm::uvec2(static_cast<std::uint32_t>(in_layer % per_row) * r, static_cast<std::uint32_t>(in_layer / per_row) * r);
  return t;
}

glm::vec3 shadow_texel_world(const ShadowRecord& record, int face, glm::uvec2 texel, float depth) {
  const float r = record.extent.x;
  const glm::vec2 uv = (glm::vec2(texel) + 0.5f) / r;
  const glm::vec4 ndc(uv * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
  const glm::vec4 w = glm::inverse(record.view_proj[face]) * ndc;
  return glm::vec3(w) / w.w;
}

}  // namespace brume::render

// The GPU light buffer and tile grid: std430 layouts (mirrors of lights.glsl) and their CPU readers.
//
// Light buffer (BRUME_SSBO_LIGHTS): a LightBufferHeader, then one LightRecord per light, points
// first, then spots, then directionals, each group in FrameView order. Tile grid
// (BRUME_SSBO_LIGHT_GRID): a LightGridHeader, then a uint array `data`: data[2t] is the offset in
// `data` of tile t's list and data[2t + 1] its length; the lists hold indices into the light
// records (points and spots only, ascending). Tile t = ty * tiles_x + tx counts from the bottom
// left pixel (gl_FragCoord's origin). Directional lights reach every pixel and are in no list.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>

#include "brume/render/light_layout.h"
#include "brume/render/shader_bindings.h"
#include "brume/rhi/cpu_kernel.hpp"

namespace brume::render {

struct LightRecord {
  glm::vec4 position_range;    // xyz metres (point, spot); w = range_m (0 = unbounded)
  glm::vec4 direction_type;    // xyz unit travel direction (spot, directional); w = BRUME_LIGHT_* type
  glm::vec4 intensity_shadow;  // rgb W/sr (point, spot) or W/m^2 (directional); a = shadow index or -1
  glm::vec4 cone_cull;         // x cos_outer, y cos_inner (spot), z angular radius rad (directional) or
                               // surface cull radius metres (point, spot), w cull radius metres (point,
                               // spot: surface and, in a medium, media radii, the larger)
};
static_assert(sizeof(LightRecord) == 64, "LightRecord must match BrumeLight (std430) in lights.glsl");

struct LightBufferHeader {
  glm::ivec4 counts;  // total, points, spots, directionals
};
static_assert(sizeof(LightBufferHeader) == 16, "LightBufferHeader must match u_light_counts in lights.glsl");

struct LightGridHeader {
  glm::uvec4 dims;  // tiles_x, tiles_y, tile_size_px, max_per_tile
};
static_assert(sizeof(LightGridHeader) == 16, "LightGridHeader must match u_light_grid in lights.glsl");

// Byte sizes of the two buffers for a frame.
[[nodiscard]] constexpr std::size_t light_buffer_bytes(std::size_t lights) {
  return sizeof(LightBufferHeader) + lights * sizeof(LightRecord);
}
// max_per_tile is the number of point and spot lights, so a list never overflows: no light is dropped.
[[nodiscard]] constexpr std::size_t light_grid_bytes(std::uint32_t tiles_x, std::uint32_t tiles_y,
                                                     std::uint32_t max_per_tile) {
  const std::size_t tiles = std::size_t{tiles_x} * tiles_y;
  return sizeof(LightGridHeader) + 4 * (2 * tiles + tiles * std::size_t{max_per_tile});
}
[[nodiscard]] constexpr std::uint32_t light_tiles(std::uint32_t pixels) {
  return (pixels + BRUME_LIGHT_TILE_SIZE_PX - 1) / BRUME_LIGHT_TILE_SIZE_PX;
}

// The part of a point or spot light's intensity that reaches p per unit area facing it, before
// shadows and media: inverse square, glTF's range window and spot cone (lights.glsl's
// brume_light_falloff, term for term). l: the unit direction to the light; d2: the squared distance.
[[nodiscard]] inline float light_falloff(const LightRecord& light, glm::vec3 p, glm::vec3& l, float& d2) {
  const glm::vec3 to_light = glm::vec3(light.position_range) - p;
  d2 = std::max(glm::dot(to_light, to_light), 1e-8f);
  l = to_light * (1.0f / std::sqrt(d2));
  float e = 1.0f / d2;
  const float range = light.position_range.w;
  if (range > 0.0f) {
    const float q = d2 / (range * range);
    const float w = std::clamp(1.0f - q * q, 0.0f, 1.0f);
    e *= w * w;
  }
  if (static_cast<int>(light.direction_type.w) == BRUME_LIGHT_SPOT) {
    const float cd = -glm::dot(l, glm::vec3(light.direction_type));
    const float t = std::clamp((cd - light.cone_cull.x) / std::max(light.cone_cull.y - light.cone_cull.x, 1e-3f), 0.0f, 1.0f);
    e *= t * t;
  }
  return e;
}

// The C++ twins of lights.glsl's walkers, over a kernel's bound storage buffers.
class LightBufferView {
 public:
  explicit LightBufferView(const rhi::KernelBindings& b);
  [[nodiscard]] int total() const { return header_.counts.x; }
  [[nodiscard]] int points() const { return header_.counts.y; }
  [[nodiscard]] int spots() const { return header_.counts.z; }
  [[nodiscard]] int directionals() const { return header_.counts.w; }
  [[nodiscard]] int first_directional() const { return header_.counts.y + header_.counts.z; }
  [[nodiscard]] LightRecord light(int i) const;

 private:
  LightBufferHeader header_{};
  std::span<const std::byte> records_;
};

class LightGridView {
 public:
  explicit LightGridView(const rhi::KernelBindings& b);
  [[nodiscard]] const LightGridHeader& header() const { return header_; }
  // brume_light_tile: the tile of the pixel at window coordinates (x, y) (gl_FragCoord.xy).
  [[nodiscard]] std::uint32_t tile(float x, float y) const;
  [[nodiscard]] std::uint32_t count(std::uint32_t tile) const;
  // The k-th light (index into the light buffer) of the tile's list, k < count(tile).
  [[nodiscard]] int light(std::uint32_t tile, std::uint32_t k) const;

 private:
  LightGridHeader header_{};
  std::span<const std::uint32_t> data_;
};

}  // namespace brume::render

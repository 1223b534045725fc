// The frame's light buffer and tile grid (std430; C++ mirror and layout notes: light_records.hpp).
//
// Walk the lights reaching a fragment:
//   uint tile = brume_light_tile(gl_FragCoord.xy);
//   for (uint k = 0u; k < brume_tile_light_count(tile); ++k) { BrumeLight l = u_lights[brume_tile_light(tile, k)]; ... }
//   for (int i = brume_first_directional(); i < u_light_counts.x; ++i) { BrumeLight l = u_lights[i]; ... }
#include "shader_bindings.h"
#include "light_layout.h"

struct BrumeLight {        // 64 bytes
  vec4 position_range;     // xyz metres (point, spot); w = range_m (0 = unbounded)
  vec4 direction_type;     // xyz unit travel direction (spot, directional); w = BRUME_LIGHT_* type
  vec4 intensity_shadow;   // rgb W/sr (point, spot) or W/m^2 (directional); a = shadow index, -1 = none
  vec4 cone_cull;          // x cos_outer, y cos_inner, z angular radius (directional) or surface cull radius, w cull radius metres
};

layout(std430, binding = BRUME_SSBO_LIGHTS) readonly buffer BrumeLightBuffer {
  ivec4 u_light_counts;  // total, points, spots, directionals (records in that order)
  BrumeLight u_lights[];
};

// The part of a point or spot light's intensity that reaches p per unit area facing it, before
// shadows and media: inverse square, glTF's range window and spot cone (C++ twin: light_falloff()
// in light_records.hpp). l: the unit direction to the light; d2: the squared distance.
float brume_light_falloff(BrumeLight light, vec3 p, out vec3 l, out float d2) {
  vec3 to_light = light.position_range.xyz - p;
  d2 = max(dot(to_light, to_light), 1e-8);
  l = to_light * inversesqrt(d2);
  float e = 1.0 / d2;
  float range = light.position_range.w;
  if (range > 0.0) {
    float q = d2 / (range * range);
    float w = clamp(1.0 - q * q, 0.0, 1.0);
    e *= w * w;
  }
  if (int(light.direction_type.w) == BRUME_LIGHT_SPOT) {
    float cd = -dot(l, light.direction_type.xyz);
    float t = clamp((cd - light.cone_cull.x) / max(light.cone_cull.y - light.cone_cull.x, 1e-3), 0.0, 1.0);
    e *= t * t;
  }
  return e;
}

// The cull pass, which writes the grid, declares it itself (BRUME_LIGHTS_NO_GRID).
#ifndef BRUME_LIGHTS_NO_GRID
layout(std430, binding = BRUME_SSBO_LIGHT_GRID) readonly buffer BrumeLightGridBuffer {
  uvec4 u_light_grid;        // tiles_x, tiles_y, tile_size_px, max_per_tile
  uint u_light_grid_data[];  // [2t] offset of tile t's list in this array, [2t + 1] its length; the lists
};

uint brume_light_tile(vec2 frag_xy) {
  uint tx = min(uint(frag_xy.x) / u_light_grid.z, u_light_grid.x - 1u);
  uint ty = min(uint(frag_xy.y) / u_light_grid.z, u_light_grid.y - 1u);
  return ty * u_light_grid.x + tx;
}

uint brume_tile_light_count(uint tile) { return u_light_grid_data[2u * tile + 1u]; }

int brume_tile_light(uint tile, uint k) { return int(u_light_grid_data[u_light_grid_data[2u * tile] + k]); }

#endif

int brume_first_directional() { return u_light_counts.y + u_light_counts.z; }

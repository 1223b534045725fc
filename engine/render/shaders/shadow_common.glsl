// Shadow lookup for surface lighting: brume_shadow_visibility() over render::ShadowMaps (shadow_maps.hpp).
//
// Declares its own bindings: the frame's depth32f 2-D array at BRUME_TEX_SHADOW_MAPS (bind it
// with a comparison sampler: less_equal, linear, clamp to edge) and the ShadowRecord array at
// BRUME_SSBO_SHADOW_RECORDS. Its C++ twin is render::shadow_visibility (shadow_sampling.hpp):
// the same formulas in the same order, so CPU kernels and GL agree up to the GPU's rounding.
#include "shader_bindings.h"
#include "shadow_constants.h"

struct BrumeShadowRecord {
  mat4 view_proj[BRUME_SHADOW_MAX_FACES];
  vec4 light;    // point/spot: position (m), w 0; directional: unit direction towards the light, w 1
  vec4 splits;   // directional: view depth (m) where cascade i ends
  vec4 texel_m;  // texel size: per cascade, metres (ortho); x for every face, metres per metre of clip w (perspective)
  vec4 bias;     // x normal offset, y offset towards the light (texels); z, w near/far (m)
  vec4 extent;   // x resolution r, y r / array size, z 1 / array size, w first layer of r's tiles
  ivec4 info;    // x light index, y type, z face count, w first tile (faces take consecutive tiles)
};

layout(std430, binding = BRUME_SSBO_SHADOW_RECORDS) readonly buffer BrumeShadowRecords {
  BrumeShadowRecord brume_shadow_records[];
};
layout(binding = BRUME_TEX_SHADOW_MAPS) uniform sampler2DArrayShadow brume_shadow_maps;

// Cube face of direction d (from the light): the major axis, ties to x before y before z.
int brume_shadow_cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0.0 ? 2 : 3;
  return d.z >= 0.0 ? 4 : 5;
}

// Where face `face` of a map lies: maps of resolution r share layers as a grid of (size / r)^2
// tiles, filled row by row from layer extent.w on; a face is tile info.w + face of that grid.
// Returns the layer, and the tile's lower-left corner in uv.
float brume_shadow_tile(vec4 extent, int first_tile, int face, out vec2 origin) {
  int per_row = int(1.0 / extent.y + 0.5);
  int tile = first_tile + face;
  int in_layer = tile % (per_row * per_row);
  origin = vec2(float(in_layer % per_row), float(in_layer / per_row)) * extent.y;
  return extent.w + float(tile / (per_row * per_row));
}

// PCF of face `face` at clip position `clip`: (2R+1)^2 hardware 2x2 comparisons one texel apart,
// each tap clamped to the texel centres of the face's tile. Outside the map's frustum (beyond its
// sides or far plane) the point is lit.
float brume_shadow_pcf(int shadow_index, int face, vec4 clip) {
  vec3 ndc = clip.xyz / clip.w;
  if (clip.w <= 0.0 || abs(ndc.x) > 1.0 || abs(ndc.y) > 1.0 || ndc.z > 1.0) return 1.0;
  vec4 extent = brume_shadow_records[shadow_index].extent;
  vec2 origin;
  float layer = brume_shadow_tile(extent, brume_shadow_records[shadow_index].info.w, face, origin);
  vec2 uv = origin + (ndc.xy * 0.5 + 0.5) * extent.y;
  float reference = ndc.z * 0.5 + 0.5;
  vec2 lo = origin + vec2(0.5 * extent.z);
  vec2 hi = origin + vec2((extent.x - 0.5) * extent.z);
  float sum = 0.0;
  for (int dy = -BRUME_SHADOW_PCF_RADIUS; dy <= BRUME_SHADOW_PCF_RADIUS; ++dy) {
    for (int dx = -BRUME_SHADOW_PCF_RADIUS; dx <= BRUME_SHADOW_PCF_RADIUS; ++dx) {
      vec2 t = clamp(uv + vec2(float(dx), float(dy)) * extent.z, lo, hi);
      sum += texture(brume_shadow_maps, vec4(t, layer, reference));
    }
  }
  const float taps = float((2 * BRUME_SHADOW_PCF_RADIUS + 1) * (2 * BRUME_SHADOW_PCF_RADIUS + 1));
  return sum / taps;
}

// Fraction of the light reaching world point p with unit normal n: 1 lit, 0 shadowed; 1 for
// shadow_index < 0 (the light casts none). The receiver is moved off its surface before the
// lookup, along n and towards the light, by bias.x and bias.y texels of its face (perspective
// texels grow with distance), so a lit surface does not shadow itself (acne).
float brume_shadow_visibility(int shadow_index, vec3 p_world, vec3 n_world) {
  if (shadow_index < 0) return 1.0;
  ivec4 info = brume_shadow_records[shadow_index].info;
  vec4 light = brume_shadow_records[shadow_index].light;
  vec4 bias = brume_shadow_records[shadow_index].bias;
  if (info.y == BRUME_SHADOW_DIRECTIONAL) {
    vec3 to_light = light.xyz;
    // The first (finest) cascade that holds the offset point with the PCF footprint inside.
    for (int c = 0; c < info.z; ++c) {
      float texel = brume_shadow_records[shadow_index].texel_m[c];
      vec3 q = p_world + n_world * (bias.x * texel) + to_light * (bias.y * texel);
      vec4 clip = brume_shadow_records[shadow_index].view_proj[c] * vec4(q, 1.0);
      float margin = 1.0 - float(BRUME_SHADOW_PCF_RADIUS + 1) * 2.0 / brume_shadow_records[shadow_index].extent.x;
      if (abs(clip.x) <= margin * clip.w && abs(clip.y) <= margin * clip.w) return brume_shadow_pcf(shadow_index, c, clip);
    }
    return 1.0;
  }
  vec3 to_light = normalize(light.xyz - p_world);
  int face = info.z == BRUME_SHADOW_CUBE_FACES ? brume_shadow_cube_face(p_world - light.xyz) : 0;
  // Every face of a perspective map has the same texel angle: texel_m.x.
  float texel = brume_shadow_records[shadow_index].texel_m.x *
                (brume_shadow_records[shadow_index].view_proj[face] * vec4(p_world, 1.0)).w;
  vec3 q = p_world + n_world * (bias.x * texel) + to_light * (bias.y * texel);
  if (info.z == BRUME_SHADOW_CUBE_FACES) face = brume_shadow_cube_face(q - light.xyz);
  return brume_shadow_pcf(shadow_index, face, brume_shadow_records[shadow_index].view_proj[face] * vec4(q, 1.0));
}

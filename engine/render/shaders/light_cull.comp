#version 450 core
// Light lists per 16 x 16 screen tile (the layout: light_records.hpp; the test and its bound:
// light_cull.hpp). Its CPU twin is light_cull_kernel (light_cull.cpp, light_cull_kernel.cpp): the
// same formulas in the same order.
#define BRUME_LIGHTS_NO_GRID
#include "lights.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

layout(std140, binding = BRUME_UBO_PASS) uniform LightCullBlock {
  mat4 u_cull_view;       // world -> view
  vec4 u_cull_proj;       // P[0][0], P[1][1], near, far
  uvec4 u_cull_grid;      // tiles_x, tiles_y, tile_size_px, max_per_tile
  uvec4 u_cull_viewport;  // width, height, z = 1: depth range from the eye (medium), w = 1: surface radii
};

layout(std430, binding = BRUME_SSBO_LIGHT_GRID) writeonly buffer BrumeLightGridOut {
  uvec4 u_grid_header;
  uint u_grid_data[];
};

layout(binding = BRUME_TEX_GBUFFER_DEPTH) uniform sampler2D u_cull_depth;

const float kSlack = 1e-4;

shared uint s_zmin, s_zmax, s_sky, s_drawn;
shared uint s_hit[256];

float view_depth_from_window(float window_depth, float near_m, float far_m) {
  float z_ndc = 2.0 * window_depth - 1.0;
  return 2.0 * far_m * near_m / ((far_m + near_m) - z_ndc * (far_m - near_m));
}

bool light_touches_tile(BrumeLight light, uvec2 tile, float d_lo, float d_hi) {
  vec3 c = (u_cull_view * vec4(light.position_range.xyz, 1.0)).xyz;
  float radius = u_cull_viewport.w != 0u ? light.cone_cull.z : light.cone_cull.w;
  float r = radius + kSlack * (radius + length(c));
  float depth = -c.z;
  if (depth + r < d_lo * (1.0 - kSlack) || depth - r > d_hi * (1.0 + kSlack)) return false;
  float w = float(u_cull_viewport.x), h = float(u_cull_viewport.y);
  float t = float(u_cull_grid.z);
  float x0 = 2.0 * (float(tile.x) * t) / w - 1.0;
  float x1 = 2.0 * min(float(tile.x + 1u) * t, w) / w - 1.0;
  float y0 = 2.0 * (float(tile.y) * t) / h - 1.0;
  float y1 = 2.0 * min(float(tile.y + 1u) * t, h) / h - 1.0;
  float px = u_cull_proj.x, py = u_cull_proj.y;
  if (px * c.x + x0 * c.z < -r * sqrt(px * px + x0 * x0)) return false;
  if (-px * c.x - x1 * c.z < -r * sqrt(px * px + x1 * x1)) return false;
  if (py * c.y + y0 * c.z < -r * sqrt(py * py + y0 * y0)) return false;
  if (-py * c.y - y1 * c.z < -r * sqrt(py * py + y1 * y1)) return false;
  return true;
}

void main() {
  uvec2 tile = gl_WorkGroupID.xy;
  uint lid = gl_LocalInvocationIndex;
  if (lid == 0u) {
    s_zmin = floatBitsToUint(1.0);
    s_zmax = 0u;
    s_sky = 0u;
    s_drawn = 0u;
  }
  barrier();
  uvec2 px = gl_GlobalInvocationID.xy;
  if (px.x < u_cull_viewport.x && px.y < u_cull_viewport.y) {
    float z = texelFetch(u_cull_depth, ivec2(px), 0).r;
    if (z >= 1.0) {
      atomicOr(s_sky, 1u);
    } else {
      // Non-negative floats order as their bit patterns.
      atomicOr(s_drawn, 1u);
      atomicMin(s_zmin, floatBitsToUint(z));
      atomicMax(s_zmax, floatBitsToUint(z));
    }
  }
  barrier();
  float n = u_cull_proj.z, f = u_cull_proj.w;
  bool empty = true;
  float d_lo = 0.0, d_hi = 0.0;
  if (u_cull_viewport.z != 0u) {
    empty = false;
    d_hi = s_sky != 0u ? f : view_depth_from_window(uintBitsToFloat(s_zmax), n, f);
  } else if (s_drawn != 0u) {
    empty = false;
    d_lo = view_depth_from_window(uintBitsToFloat(s_zmin), n, f);
    d_hi = view_depth_from_window(uintBitsToFloat(s_zmax), n, f);
  }
  uint tiles = u_cull_grid.x * u_cull_grid.y;
  uint t = tile.y * u_cull_grid.x + tile.x;
  uint offset = 2u * tiles + t * u_cull_grid.w;
  uint local_lights = uint(u_light_counts.y + u_light_counts.z);
  uint count = 0u;
  if (!empty) {
    // 256 lights tested at once, then listed in ascending order by the first invocation.
    for (uint base = 0u; base < local_lights; base += 256u) {
      uint i = base + lid;
      s_hit[lid] = (i < local_lights && light_touches_tile(u_lights[i], tile, d_lo, d_hi)) ? 1u : 0u;
      barrier();
      if (lid == 0u) {
        for (uint k = 0u; k < 256u && base + k < local_lights; ++k)
          if (s_hit[k] != 0u) u_grid_data[offset + count++] = base + k;
      }
      barrier();
    }
  }
  if (lid == 0u) {
    u_grid_data[2u * t] = offset;
    u_grid_data[2u * t + 1u] = count;
    if (t == 0u) u_grid_header = u_cull_grid;
  }
}

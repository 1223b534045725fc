#version 450 core
// sslpv-inject: one invocation per cell gathers the RSM texels whose surface point lies in it (only
// the texels of the cell's projected rectangle on each face can), each a virtual point light
// (1/pi) T Phi max(0, wt.w) on SH, in texel order; writes g_0 and the accumulation's start.
// CPU twin: inject_kernel (sslpv_kernels.cpp).
#include "shader_bindings.h"
#include "sslpv_common.glsl"

layout(local_size_x = SSLPV_LOCAL_SIZE) in;

layout(std140, binding = BRUME_UBO_PASS) uniform InjectBlock {
  uvec4 u_dims;    // nx, ny, nz, faces
  vec4 u_origin;   // xyz origin, w cell width
  uvec4 u_rsm;     // x texels per side, y accumulate g_0
  uvec4 u_cell_lo;  // cells [lo, hi) can hold a translucent texel
  uvec4 u_cell_hi;
  mat4 u_view_proj[SSLPV_MAX_FACES];
  vec4 u_light[SSLPV_MAX_FACES];
};
layout(std430, binding = SSLPV_SSBO_GRIDS) buffer Grids { float grid[]; };
layout(binding = SSLPV_TEX_RSM_POSITION) uniform sampler2DArray t_position;
layout(binding = SSLPV_TEX_RSM_NORMAL) uniform sampler2DArray t_normal;
layout(binding = SSLPV_TEX_RSM_FLUX) uniform sampler2DArray t_flux;

bool texel_rect(mat4 vp, vec3 b0, vec3 b1, int n, out ivec2 lo, out ivec2 hi) {
  vec2 mn = vec2(1e30), mx = vec2(-1e30);
  lo = ivec2(0);
  hi = ivec2(n - 1);
  for (int i = 0; i < 8; ++i) {
    vec4 c = vp * vec4((i & 1) != 0 ? b1.x : b0.x, (i & 2) != 0 ? b1.y : b0.y, (i & 4) != 0 ? b1.z : b0.z, 1.0);
    if (!(c.w > 1e-6)) return true;
    vec2 v = (c.xy / c.w * 0.5 + 0.5) * float(n);
    mn = min(mn, v);
    mx = max(mx, v);
  }
  for (int a = 0; a < 2; ++a)
    if (mx[a] < -1.0 || mn[a] > float(n) + 1.0) return false;
  lo = max(ivec2(0), ivec2(floor(clamp(mn, -2.0, float(n) + 2.0))) - 1);
  hi = min(ivec2(n - 1), ivec2(floor(clamp(mx, -2.0, float(n) + 2.0))) + 1);
  return true;
}

void main() {
  uint id = gl_GlobalInvocationID.x;
  uvec3 d = u_dims.xyz;
  if (id >= d.x * d.y * d.z) return;
  uvec3 cell = uvec3(id % d.x, (id / d.x) % d.y, id / (d.x * d.y));
  vec3 origin = u_origin.xyz;
  float w_cell = u_origin.w;
  vec3 b0 = origin + w_cell * vec3(cell);
  vec3 b1 = origin + w_cell * vec3(cell + 1u);
  int n = int(u_rsm.x);
  vec4 c[3] = vec4[3](vec4(0.0), vec4(0.0), vec4(0.0));
  bool lit = all(greaterThanEqual(cell, u_cell_lo.xyz)) && all(lessThan(cell, u_cell_hi.xyz));
  for (uint f = 0u; lit && f < u_dims.w; ++f) {
    ivec2 lo, hi;
    if (!texel_rect(u_view_proj[f], b0, b1, n, lo, hi)) continue;
    vec4 light = u_light[f];
    for (int ty = lo.y; ty <= hi.y; ++ty)
      for (int tx = lo.x; tx <= hi.x; ++tx) {
        ivec3 tc = ivec3(tx, ty, int(f));
        vec4 p4 = texelFetch(t_position, tc, 0);
        if (!(p4.w > 0.5)) continue;
        vec3 g = (p4.xyz - origin) / w_cell;
        if (!(all(greaterThanEqual(g, vec3(0.0))) && all(lessThan(g, vec3(d))))) continue;
        if (uvec3(g) != cell) continue;
        vec4 n4 = texelFetch(t_normal, tc, 0);
        vec3 w = int(light.w) == SSLPV_LIGHT_DIRECTIONAL ? light.xyz : normalize(p4.xyz - light.xyz);
        vec4 sh;
        if (!sslpv_texel_vpl_per_flux(w, n4.xyz, n4.w, sh)) continue;
        vec4 phi = texelFetch(t_flux, tc, 0);
        for (int ch = 0; ch < 3; ++ch) c[ch] += phi[ch] * sh;
      }
  }
  uint pc = sslpv_padded_cells(d);
  uint i = sslpv_padded_index(d, cell);
  for (uint ch = 0u; ch < 3u; ++ch)
    for (uint k = 0u; k < 4u; ++k) {
      grid[(SSLPV_GRID_A + 4u * ch + k) * pc + i] = c[ch][k];
      grid[(SSLPV_GRID_ACCUM + 4u * ch + k) * pc + i] = u_rsm.y != 0u ? c[ch][k] : 0.0;
    }
}

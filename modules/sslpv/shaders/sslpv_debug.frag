#version 450 core
// sslpv-debug (surfaces stage, over SceneColor, only with sslpv.debug_view = cells | flux | sh_lobes):
// every surface point inside the grid shows what its grid holds, read half a cell inside the surface
// as sslpv-render reads it; other pixels keep SceneColor. CPU twin: debug_kernel (sslpv_debug_kernel.cpp).
//   cells     the cell's colour from an integer hash of its index, at a quarter brightness where its
//             accumulated band 0 is zero in every colour (the cells that hold no light)
//   flux      2 sqrt(pi) c00 / dx^2 per colour, trilinear: the accumulated flux per cell face area
//   sh_lobes  the direction d of the nearest cell's band-1 vector summed over the colours,
//             (c11, c1-1, c10) = (x, y, z), as 0.5 + 0.5 d (so +x red, +y green, +z blue), at full
//             saturation however small the vector is against band 0 (a strongly scattering medium's
//             light is nearly isotropic); grey 0.5 where band 1 is zero, black where the cell holds no light
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"
#include "sslpv_common.glsl"

layout(std140, binding = BRUME_UBO_PASS) uniform DebugBlock {
  vec4 u_origin;  // xyz origin, w cell width
  vec4 u_dims;    // nx, ny, nz; w the view: 1 cells, 2 flux, 3 sh_lobes
};
layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_scene_color;
layout(binding = BRUME_TEX_MODULE_FIRST) uniform sampler3D t_accum_r;
layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler3D t_accum_g;
layout(binding = BRUME_TEX_MODULE_FIRST + 2) uniform sampler3D t_accum_b;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  o_color = texture(t_scene_color, v_uv);
  vec4 n4 = texture(t_normal, v_uv);
  if (!(n4.w > 0.5)) return;
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 n = normalize(n4.xyz);
  float cell = u_origin.w;
  vec3 dims = u_dims.xyz;
  vec3 gp = (p - u_origin.xyz) / cell;
  if (!(gp.x >= 0.0 && gp.y >= 0.0 && gp.z >= 0.0 && gp.x <= dims.x && gp.y <= dims.y && gp.z <= dims.z)) return;
  vec3 q = gp - 0.5 * n;
  if (u_dims.w < 1.5 || u_dims.w > 2.5) {
    ivec3 c = clamp(ivec3(floor(q)), ivec3(0), ivec3(dims) - 1);
    vec4 ar = texelFetch(t_accum_r, c, 0), ag = texelFetch(t_accum_g, c, 0), ab = texelFetch(t_accum_b, c, 0);
    if (u_dims.w < 1.5) {
      uint h = (uint(c.x) * 73856093u) ^ (uint(c.y) * 19349663u) ^ (uint(c.z) * 83492791u);
      h *= 2654435761u;
      vec3 rgb = vec3(float((h >> 8) & 255u), float((h >> 16) & 255u), float((h >> 24) & 255u)) * (0.75 / 255.0) + 0.25;
      bool lit = ar.x != 0.0 || ag.x != 0.0 || ab.x != 0.0;
      o_color = vec4((lit ? 1.0 : 0.25) * rgb, 1.0);
    } else {
      float c0 = ar.x + ag.x + ab.x;
      vec3 v = vec3(ar.w + ag.w + ab.w, ar.y + ag.y + ab.y, ar.z + ag.z + ab.z);
      float len = length(v);
      vec3 rgb = vec3(0.0);
      if (c0 > 0.0) rgb = len > 0.0 ? 0.5 + (0.5 / len) * v : vec3(0.5);
      o_color = vec4(rgb, 1.0);
    }
    return;
  }
  vec3 uvw = q / dims;
  float k = 2.0 * 1.7724538509055159 / (cell * cell);
  o_color = vec4(k * texture(t_accum_r, uvw).x, k * texture(t_accum_g, uvw).x, k * texture(t_accum_b, uvw).x, 1.0);
}

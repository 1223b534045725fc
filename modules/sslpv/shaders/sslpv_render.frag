#version 450 core
// sslpv-render (surfaces stage, added onto SceneColor): the subsurface radiance of translucent
// pixels inside the grid, Lo = T(view) K / dx^2 with K the cell's hemispherical exit factor about
// the outward normal (sampled trilinearly half a cell inside the surface), the equivalent area light
// of one cell face. CPU twin: render_kernel (sslpv_kernels.cpp).
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"
#include "sslpv_common.glsl"

layout(std140, binding = BRUME_UBO_PASS) uniform RenderBlock {
  vec4 u_origin;  // xyz origin, w cell width
  vec4 u_dims;    // nx, ny, nz; w 1 = debug view
  vec4 u_eta[SSLPV_MAX_ETAS / 4];
};
layout(binding = BRUME_TEX_MODULE_FIRST) uniform sampler3D t_accum_r;
layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler3D t_accum_g;
layout(binding = BRUME_TEX_MODULE_FIRST + 2) uniform sampler3D t_accum_b;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  o_color = vec4(0.0);
  vec4 n4 = texture(t_normal, v_uv);
  bool debug = u_dims.w > 0.5;
  int material = n4.w > 1.5 ? int(n4.w - 1.5) : -1;
  if (!(debug ? n4.w > 0.5 : material >= 0)) return;
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 n = normalize(n4.xyz);
  float cell = u_origin.w;
  vec3 dims = u_dims.xyz;
  vec3 gp = (p - u_origin.xyz) / cell;
  if (!(gp.x >= 0.0 && gp.y >= 0.0 && gp.z >= 0.0 && gp.x <= dims.x && gp.y <= dims.y && gp.z <= dims.z)) return;
  vec3 uvw = (gp - 0.5 * n) / dims;
  float cos_v = clamp(dot(n, normalize(u_camera_pos.xyz - p)), 0.0, 1.0);
  float eta = 1.5;
  if (material >= 0 && material < SSLPV_MAX_ETAS) eta = u_eta[material / 4][material % 4];
  float t = debug ? 1.0 : sslpv_fresnel_transmittance(cos_v, eta);
  float inv_area = 1.0 / (cell * cell);
  o_color.r = max(0.0, t * sslpv_exit_factor(texture(t_accum_r, uvw), n) * inv_area);
  o_color.g = max(0.0, t * sslpv_exit_factor(texture(t_accum_g, uvw), n) * inv_area);
  o_color.b = max(0.0, t * sslpv_exit_factor(texture(t_accum_b, uvw), n) * inv_area);
}

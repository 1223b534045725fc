#version 450 core
// translucent-brdf-transmission: Lcr, the compensational transmission of Wang et al.'s Eq. 4 (lcr_term):
//   Lcr = sum_lights Ft(eta, cos_back) Ft(eta, N.V) e^{-sigma_t' d} E_light(x_b) / pi,
// x_b the back face the view ray leaves the object by (the thickness pass's depth at this pixel),
// d = |x_b - x_o| the thickness along the view ray, cos_back = N_b.L at x_b with N_b rebuilt from the
// back depth, E_light the light's shadowed irradiance at x_b (lights that x_b faces only). The
// straight view-ray chord stands for the refracted path (equal at normal incidence).
// rgb = Lcr, a = d (m); 0 where the pixel is not this module's or no back face lies behind it.
// CPU twin: transmission_kernel (translucent_brdf_kernels.cpp).
#include "translucent_brdf_common.glsl"

layout(binding = BRUME_TEX_MODULE_FIRST) uniform sampler2D t_back_depth;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_lcr;

vec3 tbrdf_back_light(BrumeLight light, vec3 xb, vec3 nb, out float cos_back) {
  vec3 l;
  vec3 el = tbrdf_light_irradiance(light, xb, nb, l);
  cos_back = dot(nb, l);
  return el;
}

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  int m = tbrdf_material(n4.w);
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 xb;
  if (m < 0 || !tbrdf_owned(p) || !tbrdf_back_point(t_back_depth, v_uv, xb)) {
    o_lcr = vec4(0.0);
    return;
  }
  vec3 n = normalize(n4.xyz);
  float cos_o = dot(n, normalize(u_camera_pos.xyz - p));
  float d = max(dot(xb - p, normalize(p - u_camera_pos.xyz)), 0.0);
  vec3 nb = tbrdf_back_normal(t_back_depth, v_uv, xb);
  vec3 lcr = vec3(0.0);
  uint tile = brume_light_tile(gl_FragCoord.xy);
  uint count = brume_tile_light_count(tile);
  for (uint k = 0u; k < count; ++k) {
    float cos_back;
    vec3 e = tbrdf_back_light(u_lights[brume_tile_light(tile, k)], xb, nb, cos_back);
    if (cos_back > 0.0) lcr += tbrdf_lcr(m, cos_o, cos_back, d, e);
  }
  for (int i = brume_first_directional(); i < u_light_counts.x; ++i) {
    float cos_back;
    vec3 e = tbrdf_back_light(u_lights[i], xb, nb, cos_back);
    if (cos_back > 0.0) lcr += tbrdf_lcr(m, cos_o, cos_back, d, e);
  }
  o_lcr = vec4(lcr, d);
}

#version 450 core
// translucent-brdf-irradiance: the irradiance transmitted into the medium at every translucent pixel,
//   E_t = sum_lights Ft(eta, N.L) max(N.L, 0) E_light (shadowed) + Ft(eta, 1) E_sky(N),
// E_sky the sky's closed form or, with the cube light box on, its six faces (tbrdf_ambient_irradiance),
// rgb; a = 1 on translucent pixels, 0 elsewhere (rgb 0). The gathers read it at neighbours.
// CPU twin: irradiance_kernel (translucent_brdf_kernels.cpp).
#include "translucent_brdf_common.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_irradiance;

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  int m = tbrdf_material(n4.w);
  if (m < 0) {
    o_irradiance = vec4(0.0);
    return;
  }
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 n = normalize(n4.xyz);
  float eta = u_sigma_a_eta[m].w;
  vec3 e = vec3(0.0);
  uint tile = brume_light_tile(gl_FragCoord.xy);
  uint count = brume_tile_light_count(tile);
  for (uint k = 0u; k < count; ++k) {
    vec3 l;
    vec3 el = tbrdf_light_irradiance(u_lights[brume_tile_light(tile, k)], p, n, l);
    float c = dot(n, l);
    if (c > 0.0) e += el * (c * tbrdf_fresnel_t(eta, c));
  }
  for (int i = brume_first_directional(); i < u_light_counts.x; ++i) {
    vec3 l;
    vec3 el = tbrdf_light_irradiance(u_lights[i], p, n, l);
    float c = dot(n, l);
    if (c > 0.0) e += el * (c * tbrdf_fresnel_t(eta, c));
  }
  if (u_flags.z != 0) e += tbrdf_ambient_irradiance(n) * tbrdf_fresnel_t(eta, 1.0);
  o_irradiance = vec4(e, 1.0);
}

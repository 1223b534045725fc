#version 450 core
// sslpv-rsm: per texel the surface point, its outward normal and eta, and the INCOMING flux
// Phi = I dw (point, spot) or E A (directional); opaque draws occlude with w = 0 and no flux.
// CPU twin: rsm_stages (sslpv_kernels.cpp), rsm_texel_flux (sslpv_texel_math.cpp).
#include "shader_bindings.h"
#include "sslpv_common.glsl"
#include "sslpv_rsm_blocks.glsl"

layout(location = 0) in vec4 v_world;
layout(location = 1) in vec4 v_normal;
layout(location = 0) out vec4 o_position;
layout(location = 1) out vec4 o_normal;
layout(location = 2) out vec4 o_flux;

vec3 texel_flux(vec3 p) {
  int type = int(u_light.w);
  if (type == SSLPV_LIGHT_DIRECTIONAL) return u_intensity.rgb * u_frame.y;
  vec3 to_p = p - u_light.xyz;
  float d2 = dot(to_p, to_p);
  float w = 1.0;
  if (u_intensity.w > 0.0) {
    float q = d2 / (u_intensity.w * u_intensity.w);
    float r = clamp(1.0 - q * q, 0.0, 1.0);
    w = r * r;
  }
  if (type == SSLPV_LIGHT_SPOT) {
    float cd = dot(to_p / sqrt(max(d2, 1e-20)), u_spot.xyz);
    float t = clamp((cd - u_spot.w) / max(u_frame.x - u_spot.w, 1e-3), 0.0, 1.0);
    w *= t * t;
  }
  return u_intensity.rgb * (w * sslpv_texel_solid_angle(u_frame.y, u_frame.z, gl_FragCoord.x, gl_FragCoord.y));
}

void main() {
  vec3 p = v_world.xyz;
  vec3 n = normalize(v_normal.xyz);
  bool translucent = u_draw_params.x > 0.5;
  o_position = vec4(p, translucent ? 1.0 : 0.0);
  o_normal = vec4(n, u_draw_params.y);
  o_flux = vec4(translucent ? texel_flux(p) : vec3(0.0), 0.0);
}

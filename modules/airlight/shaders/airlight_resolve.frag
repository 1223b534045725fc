#version 450 core
// airlight-resolve: every pixel, every point light: e^{-kt d_vp} (Lp,d + Lp,a) + La (Hong et al. Eq. 2).
#include "render_common.glsl"
// Hardware bilinear/trilinear table filtering: 3e-4 relative (measured; modules/airlight/README.md).
#define BRUME_AIRLIGHT_HARDWARE_FILTER 1
#include "airlight_math.glsl"

#include "gbuffer_inputs.glsl"
#include "airlight_pass_inputs.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  bool hit = n4.w > 0.5;
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(v_uv);
  vec3 p = eye;
  float d_vp = -1.0;  // the ray runs to infinity
  if (hit) {
    p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
    d_vp = length(p - eye);
  }
  vec3 n = normalize(n4.xyz);
  vec3 kd = texture(t_albedo, v_uv).rgb;
  vec4 ks_n = texture(t_specular, v_uv);
  vec3 r = reflect(dir, n);
  AirlightPhaseGpu ph = AirlightPhaseGpu(u_params.y > 0.5, u_params.x, u_w_lo, u_w_hi);
  // One channel serves all three when kt and albedo are grey (the common case): 1/3 of the lookups.
  int channels = u_kt.w > 0.5 ? 1 : 3;
  bool surface = hit && u_params.w < 0.5;
  vec3 transmittance = surface ? exp(-u_kt.rgb * d_vp) : vec3(0.0);

  // Emitters (lantern globes) are seen through the fog like any surface.
  vec3 color = surface ? transmittance * texture(t_emission, v_uv).rgb : vec3(0.0);
  for (int i = 0; i < u_light_count.x; ++i) {
    vec3 s = u_light_position[i].xyz - eye;
    float dsv = max(length(s), BRUME_AIRLIGHT_MIN_DISTANCE);
    float gamma = acos(clamp(dot(dir, s / dsv), -1.0, 1.0));
    vec3 I = u_light_intensity[i].rgb;
    vec3 la = vec3(0.0), lp = vec3(0.0);
    float cos_s = 0.0, cos_r = 0.0, d_sp = 0.0;
    if (hit) {
      vec3 to_light = u_light_position[i].xyz - p;
      d_sp = length(to_light);
      vec3 l = to_light / max(d_sp, 1e-6);
      cos_s = dot(n, l);
      cos_r = dot(r, l);
    }
    for (int c = 0; c < channels; ++c) {
      float kt = u_kt[c];
      float ic = channels == 1 ? 1.0 : I[c];
      float a = airlight_la(t_h_lo, t_h_hi, ph, dsv, gamma, kt, d_vp, ic);
      if (channels == 1) {
        la = a * I;
      } else {
        la[c] = a;
      }
      if (!surface) continue;
      // Lp = Lp,d + albedo Lp,a; kd and ks enter linearly, so one set of J lookups serves every
      // channel of a grey medium (the clamp of a negative Legendre sum is applied per channel).
      vec2 j = airlight_surface_la_terms(t_j_lo, t_j_hi, ph, d_sp, cos_s, cos_r, ks_n.a, kt, ic);
      float dd = airlight_surface_direct(d_sp, cos_s, cos_r, 1.0, 0.0, ks_n.a, kt, ic);
      float ds = airlight_surface_direct(d_sp, cos_s, cos_r, 0.0, 1.0, ks_n.a, kt, ic);
      if (channels == 1) {
        vec3 pa = max(vec3(0.0), kd * j.x + ks_n.rgb * j.y);
        lp = (kd * dd + ks_n.rgb * ds + u_albedo.rgb * pa) * I;
      } else {
        lp[c] = kd[c] * dd + ks_n[c] * ds + u_albedo[c] * max(0.0, kd[c] * j.x + ks_n[c] * j.y);
      }
    }
    color += transmittance * lp + la * u_albedo.rgb;
  }
  o_color = vec4(color, 1.0);
}

#version 450 core
// airlight-surface (surfaces stage, added onto SceneColor): the airlight each surface receives and
// reflects, albedo · Lp,a (Hong et al. Eq. 16: the diffuse and Phong J terms), for every point light.
// The direct term Lp,d is the core's scene-lighting (light-to-surface attenuation included); the view
// ray's transmittance and La are airlight-resolve's (media stage). CPU twin: airlight_surface_kernel.
#include "render_common.glsl"
// Hardware bilinear/trilinear table filtering: 3e-4 relative (measured; modules/airlight/README.md).
#define BRUME_AIRLIGHT_HARDWARE_FILTER 1
#include "airlight_math.glsl"

#include "gbuffer_inputs.glsl"
#include "airlight_pass_inputs.glsl"
// Every point light of the frame (SceneLights; records 0 .. u_light_counts.y - 1 are the points).
#define BRUME_LIGHTS_NO_GRID 1
#include "lights.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  // Sky pixels have no surface; the La-only debug view shows no surface light.
  if (n4.w < 0.5 || u_params.w > 0.5) {
    o_color = vec4(0.0);
    return;
  }
  vec3 dir = brume_view_dir(v_uv);
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 n = normalize(n4.xyz);
  vec3 kd = texture(t_albedo, v_uv).rgb;
  vec4 ks_n = texture(t_specular, v_uv);
  vec3 r = reflect(dir, n);
  AirlightPhaseGpu ph = AirlightPhaseGpu(u_params.y > 0.5, u_params.x, u_w_lo, u_w_hi);
  // One channel serves all three when kt and albedo are grey: kd and ks enter linearly, so one set of
  // J lookups serves every channel (the clamp of a negative Legendre sum is applied per channel).
  int channels = u_kt.w > 0.5 ? 1 : 3;
  vec3 color = vec3(0.0);
  for (int i = 0; i < u_light_counts.y; ++i) {
    vec3 to_light = u_lights[i].position_range.xyz - p;
    float d_sp = length(to_light);
    vec3 l = to_light / max(d_sp, 1e-6);
    float cos_s = dot(n, l);
    float cos_r = dot(r, l);
    vec3 I = u_lights[i].intensity_shadow.rgb;
    for (int c = 0; c < channels; ++c) {
      float ic = channels == 1 ? 1.0 : I[c];
      vec2 j = airlight_surface_la_terms(t_j_lo, t_j_hi, ph, d_sp, cos_s, cos_r, ks_n.a, u_kt[c], ic);
      if (channels == 1) {
        color += u_albedo.rgb * max(vec3(0.0), kd * j.x + ks_n.rgb * j.y) * I;
      } else {
        color[c] += u_albedo[c] * max(0.0, kd[c] * j.x + ks_n[c] * j.y);
      }
    }
  }
  // Added onto SceneColor: alpha 0 leaves its alpha as the core wrote it.
  o_color = vec4(color, 0.0);
}

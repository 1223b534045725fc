#version 450 core
// airlight-resolve (media stage): SceneColor <- T(d_vp) SceneColor + albedo La, every point light
// (Hong et al. Eq. 2 with Lp = SceneColor: the core's direct light, attenuated light to surface, plus
// airlight-surface's albedo Lp,a). A pixel where nothing was drawn (the sky) is a surface at infinite
// distance: T = e^{-kt * inf} = 0 in every channel with kt > 0 (the sky is not seen through a medium
// that fills space), 1 where kt = 0, and La runs to infinity. CPU twin: airlight_resolve_kernel.
#include "render_common.glsl"
// Hardware bilinear/trilinear table filtering: 3e-4 relative (measured; modules/airlight/README.md).
#define BRUME_AIRLIGHT_HARDWARE_FILTER 1
#include "airlight_math.glsl"

#include "gbuffer_inputs.glsl"
#include "airlight_pass_inputs.glsl"
// Every point light of the frame (SceneLights; records 0 .. u_light_counts.y - 1 are the points).
#define BRUME_LIGHTS_NO_GRID 1
#include "lights.glsl"

layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_scene_color;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  bool hit = n4.w > 0.5;
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(v_uv);
  float d_vp = -1.0;  // the ray runs to infinity
  if (hit) d_vp = length(brume_world_from_depth(v_uv, texture(t_depth, v_uv).r) - eye);
  vec3 transmittance = hit ? exp(-u_kt.rgb * d_vp) : vec3(equal(u_kt.rgb, vec3(0.0)));
  // The La-only debug view drops what the stages before wrote (the ray still ends at the surface).
  vec3 color = u_params.w > 0.5 ? vec3(0.0) : transmittance * texture(t_scene_color, v_uv).rgb;
  AirlightPhaseGpu ph = AirlightPhaseGpu(u_params.y > 0.5, u_params.x, u_w_lo, u_w_hi);
  // One channel serves all three when kt and albedo are grey (the common case): 1/3 of the lookups.
  int channels = u_kt.w > 0.5 ? 1 : 3;
  for (int i = 0; i < u_light_counts.y; ++i) {
    if (u_albedo.w < 0.5 && u_lights[i].intensity_shadow.a >= 0.0) continue;  // a shadowed light: not ours
    vec3 s = u_lights[i].position_range.xyz - eye;
    float dsv = max(length(s), BRUME_AIRLIGHT_MIN_DISTANCE);
    float gamma = acos(clamp(dot(dir, s / dsv), -1.0, 1.0));
    vec3 I = u_lights[i].intensity_shadow.rgb;
    vec3 la = vec3(0.0);
    for (int c = 0; c < channels; ++c) {
      float ic = channels == 1 ? 1.0 : I[c];
      float a = airlight_la(t_h_lo, t_h_hi, ph, dsv, gamma, u_kt[c], d_vp, ic);
      if (channels == 1) {
        la = a * I;
      } else {
        la[c] = a;
      }
    }
    color += la * u_albedo.rgb;
  }
  o_color = vec4(color, 1.0);
}

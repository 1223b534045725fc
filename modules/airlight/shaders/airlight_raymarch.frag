#version 450 core
// airlight-raymarch (media stage): the reference airlight-resolve is measured against, composed the
// same way: SceneColor <- T SceneColor + La, La by the midpoint rule along each view ray with N samples
// (exact HG phase); the surfaces stage's airlight-surface is the same pass for both methods.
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

float hg(float g, float mu) {
  float d = 1.0 + g * g - 2.0 * g * mu;
  return (1.0 - g * g) * kAlInv4Pi / (d * sqrt(d));
}

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  bool hit = n4.w > 0.5;
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(v_uv);
  float kt_min = max(min(u_kt.r, min(u_kt.g, u_kt.b)), 1e-6);
  // To infinity: march until e^{-kt t} < 1e-4 (beyond, the integrand is below the analytic error).
  float d_vp = min(9.21 / kt_min, 1000.0);
  if (hit) {
    d_vp = length(brume_world_from_depth(v_uv, texture(t_depth, v_uv).r) - eye);
  }
  int n_samples = int(u_params.z);
  float dt = d_vp / float(n_samples);
  // The sky is a surface at infinite distance, as in airlight-resolve.
  vec3 transmittance = hit ? exp(-u_kt.rgb * d_vp) : vec3(equal(u_kt.rgb, vec3(0.0)));
  vec3 color = u_params.w > 0.5 ? vec3(0.0) : transmittance * texture(t_scene_color, v_uv).rgb;
  for (int i = 0; i < u_light_counts.y; ++i) {
    if (u_albedo.w < 0.5 && u_lights[i].intensity_shadow.a >= 0.0) continue;  // a shadowed light: not ours
    vec3 lpos = u_lights[i].position_range.xyz;
    vec3 I = u_lights[i].intensity_shadow.rgb;
    vec3 la = vec3(0.0);
    for (int k = 0; k < n_samples; ++k) {
      float t = (float(k) + 0.5) * dt;
      vec3 x = eye + t * dir;
      vec3 to_x = x - lpos;
      float d2 = max(dot(to_x, to_x), BRUME_AIRLIGHT_MIN_DISTANCE * BRUME_AIRLIGHT_MIN_DISTANCE);
      float d = sqrt(d2);
      // Scattering angle: light travels lpos -> x, then x -> eye (= -dir).
      float mu = dot(to_x / d, -dir);
      la += exp(-u_kt.rgb * (d + t)) / d2 * hg(u_params.x, mu);
    }
    color += la * u_albedo.rgb * u_kt.rgb * I * dt;
  }
  o_color = vec4(color, 1.0);
}

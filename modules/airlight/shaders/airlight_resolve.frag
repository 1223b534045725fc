#version 450 core
// airlight-resolve (media stage): SceneColor <- T(d_vp) SceneColor + albedo La, every point light
// (Hong et al. Eq. 2 with Lp = SceneColor: the core's direct light, attenuated light to surface, plus
// airlight-surface's albedo Lp,a). A pixel where nothing was drawn (the sky) is a surface at infinite
// distance: T = e^{-kt * inf} = 0 in every channel with kt > 0 (the sky is not seen through a medium
// that fills space), 1 where kt = 0, and La runs to infinity. CPU twin: airlight_resolve_kernel.
// Lights: the point lights of the pixel's tile list (the core culls it in a medium over the view
// column from the eye to the tile's farthest depth), each skipped where the ray segment stays
// farther from it than its in-scatter cull radius (what it would add is then below the cutoff,
// airlight_inscatter_cull.glsl); u_cull.x < 0 walks every point light of the frame instead.
#include "render_common.glsl"
// Hardware bilinear/trilinear table filtering: 3e-4 relative (measured; modules/airlight/README.md).
#define BRUME_AIRLIGHT_HARDWARE_FILTER 1
#include "airlight_math.glsl"

#include "gbuffer_inputs.glsl"
#include "airlight_pass_inputs.glsl"
#include "airlight_inscatter_cull.glsl"
// SceneLights and its tile grid (records 0 .. u_light_counts.y - 1 are the points).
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
  bool every_light = u_cull.x < 0.0;
  uint tile = brume_light_tile(gl_FragCoord.xy);
  int listed = every_light ? u_light_counts.y : int(brume_tile_light_count(tile));
  for (int k = 0; k < listed; ++k) {
    int i = every_light ? k : brume_tile_light(tile, uint(k));
    if (i >= u_light_counts.y) continue;  // a spot light: no analytic airlight
    if (u_albedo.w < 0.5 && u_lights[i].intensity_shadow.a >= 0.0) continue;  // a shadowed light: not ours
    vec3 s = u_lights[i].position_range.xyz - eye;
    vec3 I = u_lights[i].intensity_shadow.rgb;
    if (!every_light && airlight_ray_segment_distance(s, dir, d_vp) >
                            airlight_inscatter_cull_radius(I, length(s), u_kt.rgb, u_albedo.rgb, u_cull.x))
      continue;
    float dsv = max(length(s), BRUME_AIRLIGHT_MIN_DISTANCE);
    float gamma = acos(clamp(dot(dir, s / dsv), -1.0, 1.0));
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

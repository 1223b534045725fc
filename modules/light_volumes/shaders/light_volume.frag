#version 450 core
// light-volumes-accumulate, fragment stage: +G(t) on back faces, -G(t) on front faces (additive
// blending into an rgba32f target), G(x) = F(clamp(x, lo, hi)), F the in-scatter from the eye to
// distance x along the pixel's ray, t the fragment's eye distance clamped to the pixel's scene
// depth, [lo, hi] the ray's stretch inside a spot light's cone or a directional cascade's view-depth
// slab (else [0, inf)). The faces then sum to the lit integral over [lo, hi] plus inside(eye) G(0):
// a face's eye term (grid.z = 0, full screen) subtracts F(lo) where its volume holds the eye
// (F(0) = 0, so only lo > 0 needs it). An unshadowed spot light is a full-screen draw with no face
// (grid.x = 0): F(clamp(d, lo, hi)) - F(lo), its cone's one interval. In the depth-tested draw the
// faces behind the scene surface are culled and a face's scene term (grid.z = 0, march.w = 1, full
// screen) adds G(d) where the point at d (1 + push) lies inside its volume (kDepthTestPush in
// light_volume_draw.hpp says why that counts every crossing once). CPU twin: light_volume_fragment_kernel.
#include "render_common.glsl"
#define BRUME_AIRLIGHT_HARDWARE_FILTER 1
#include "airlight_math.glsl"
#include "gbuffer_inputs.glsl"
#include "light_volume_block.glsl"

layout(binding = BRUME_TEX_MODULE_FIRST + 0) uniform sampler2D t_h_exact;        // airlight's exact-HG H table for g
layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler2DArray t_shadow_depth;  // window depth, nearest

layout(location = 0) in vec4 v_world;
layout(location = 0) out vec4 o_color;

// The directional model of directional_inscatter.hpp: E0 e^{-kt s} from the entry plane, no 1/d^2.
float lv_directional(vec3 eye, vec3 dir, float t, float kt, float e0, float phase) {
  vec3 travel = u_light.xyz;
  float s0 = dot(eye - u_entry.xyz, travel);
  float k = kt * (1.0 + dot(dir, travel));
  float kx = k * t;
  // (1 - e^{-k t}) / k; its series where the difference would cancel.
  float len = kx < 1e-2 ? t * (1.0 - kx * (0.5 - kx * (1.0 / 6.0 - kx * (1.0 / 24.0)))) : (1.0 - exp(-kx)) / k;
  return kt * phase * e0 * exp(-kt * s0) * len;
}

// F(t) along the pixel's ray, times albedo, every channel.
vec3 lv_f(vec3 eye, vec3 dir, float t) {
  vec3 f = vec3(0.0);
  int channels = u_albedo.w > 0.5 ? 1 : 3;
  AirlightPhaseGpu ph = AirlightPhaseGpu(true, u_kt.w, vec4(1.0, 0.0, 0.0, 0.0), vec4(0.0));
  if (u_light.w > 0.5) {
    float phase = airlight_phase(ph, -dot(u_light.xyz, dir));
    for (int c = 0; c < channels; ++c) f[c] = lv_directional(eye, dir, t, u_kt[c], channels == 1 ? 1.0 : u_intensity[c], phase);
  } else {
    vec3 s = u_light.xyz - eye;
    float dsv = max(length(s), BRUME_AIRLIGHT_MIN_DISTANCE);
    float gamma = acos(clamp(dot(dir, s / dsv), -1.0, 1.0));
    for (int c = 0; c < channels; ++c)
      f[c] = airlight_la(t_h_exact, t_h_exact, ph, dsv, gamma, u_kt[c], t, channels == 1 ? 1.0 : u_intensity[c]);
  }
  return (channels == 1 ? f.x * u_intensity.rgb : f) * u_albedo.rgb;
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec2 uv = gl_FragCoord.xy / u_viewport.xy;
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(uv);
  bool eye_term = u_grid.z == 0;
  bool cone_term = eye_term && u_grid.x == 0;
  bool scene_term = eye_term && !cone_term && u_march.w > 0.5;
  bool surface = texelFetch(t_normal, px, 0).w > 0.5;
  float t = cone_term || scene_term ? uintBitsToFloat(0x7f800000u) : length(v_world.xyz - eye);
  if (surface) t = min(t, length(brume_world_from_depth(uv, texelFetch(t_depth, px, 0).r) - eye));
  float lo = 0.0;
  float hi = uintBitsToFloat(0x7f800000u);
  bool lit = true;
  if (u_cone.w >= -1.0) lit = lv_cone_interval(eye, dir, u_light.xyz, u_cone.xyz, u_cone.w, lo, hi);
  if (u_slab.y > 0.0) {
    float df = dot(dir, u_forward.xyz);
    lit = df > 0.0;
    lo = u_slab.x / df;
    hi = u_slab.y / df;
  }
  // An unshadowed spot light (grid.x = 0, no face): its whole cone interval to the scene depth, +G(t) - G(0).
  if (scene_term) {
    // Sky pixels cull no face: their rays leave every closed volume.
    lit = lit && surface && lv_point_inside(t_shadow_depth, lv_face_coordinates(eye + (t * (1.0 + LV_DEPTH_TEST_PUSH)) * dir));
  } else if (eye_term && !cone_term) {
    lit = lit && lv_eye_inside(t_shadow_depth);
    t = lo;
  }
  t = clamp(t, lo, hi);
  vec3 la = vec3(0.0);
  if (lit) {
    la = lv_f(eye, dir, t);
    if (cone_term) la -= lv_f(eye, dir, lo);
  }
  o_color = vec4((gl_FrontFacing || eye_term) && !cone_term && !scene_term ? -la : la, 0.0);
}

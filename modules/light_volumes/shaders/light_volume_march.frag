#version 450 core
// light-volumes-raymarch: the brute-force twin of light-volumes-accumulate, one full-screen draw per
// shadow face (additive into the same rgba32f target): the midpoint rule with u_march.x samples,
// not jittered, over the ray's stretch [lo, min(hi, scene depth, u_march.y)] ([lo, hi] the spot
// cone or the cascade's slab, as the light volumes clamp F), a sample lit where it lies under the
// light-volume mesh's surface (depth interpolated over the mesh's triangles of texel centres:
// ShadowReading::kMesh of shadow_march.hpp, whose double march is this pass's reference). Same
// integrand as F: kt p(theta) I0 e^{-kt (d + x)} / d^2 (directional: kt p E0 e^{-kt (s + x)}).
// CPU twin: light_volume_march_kernel.
#include "render_common.glsl"
#include "airlight_math.glsl"
#include "gbuffer_inputs.glsl"
#include "light_volume_block.glsl"

layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler2DArray t_shadow_depth;  // window depth, nearest

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

float lv_depth_at(int x, int y) { return texelFetch(t_shadow_depth, ivec3(u_tile.xy + ivec2(x, y), u_tile.z), 0).r; }

// face_lit(face, p, ShadowReading::kMesh).
bool lv_lit(vec3 p) {
  vec4 c = u_face_view_proj * vec4(p, 1.0);
  bool ortho = u_grid.w != 0;
  if (!ortho && !(c.w > 0.0)) return false;
  float r = float(u_grid.x);
  float z = c.z / c.w * 0.5 + 0.5;
  if (ortho && z < 0.0) return false;
  float u = (c.x / c.w * 0.5 + 0.5) * r - 0.5;
  float v = (c.y / c.w * 0.5 + 0.5) * r - 0.5;
  if (!(u >= 0.0 && u <= r - 1.0 && v >= 0.0 && v <= r - 1.0)) return false;
  int i = int(min(floor(u), r - 2.0));
  int j = int(min(floor(v), r - 2.0));
  float fu = u - float(i);
  float fv = v - float(j);
  float d00 = lv_depth_at(i, j);
  float d10 = lv_depth_at(i + 1, j);
  float d01 = lv_depth_at(i, j + 1);
  float d11 = lv_depth_at(i + 1, j + 1);
  float surface = fu >= fv ? d00 + fu * (d10 - d00) + fv * (d11 - d10) : d00 + fv * (d01 - d00) + fu * (d11 - d01);
  return z <= surface;
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec2 uv = gl_FragCoord.xy / u_viewport.xy;
  vec3 eye = u_camera_pos.xyz;
  vec3 dir = brume_view_dir(uv);
  float t = u_march.y;
  if (texelFetch(t_normal, px, 0).w > 0.5)
    t = min(t, length(brume_world_from_depth(uv, texelFetch(t_depth, px, 0).r) - eye));
  float lo = 0.0;
  float hi = u_march.y;
  bool lit = true;
  if (u_cone.w >= -1.0) lit = lv_cone_interval(eye, dir, u_light.xyz, u_cone.xyz, u_cone.w, lo, hi);
  if (u_slab.y > 0.0) {
    float df = dot(dir, u_forward.xyz);
    lit = df > 0.0;
    lo = u_slab.x / df;
    hi = u_slab.y / df;
  }
  float b = min(t, hi);
  vec3 sum = vec3(0.0);
  int channels = u_albedo.w > 0.5 ? 1 : 3;
  bool directional = u_light.w > 0.5;
  int n = int(u_march.x);
  if (lit && b > lo) {
    float dx = (b - lo) / float(n);
    float g = u_kt.w;
    for (int k = 0; k < n; ++k) {
      float x = lo + (float(k) + 0.5) * dx;
      vec3 p = eye + x * dir;
      if (!lv_lit(p)) continue;
      float mu;
      float path;
      float w;
      if (directional) {
        float s = dot(p - u_entry.xyz, u_light.xyz);
        if (s < 0.0) continue;
        mu = -dot(dir, u_light.xyz);
        path = s + x;
        w = 1.0;
      } else {
        vec3 lp = p - u_light.xyz;
        float d = length(lp);
        mu = -dot(lp, dir) / d;
        path = d + x;
        w = 1.0 / (d * d);
      }
      float hd = 1.0 + g * g - 2.0 * g * mu;
      float phase = (1.0 - g * g) * kAlInv4Pi / (hd * sqrt(hd));
      for (int c = 0; c < channels; ++c) sum[c] += u_kt[c] * phase * w * exp(-u_kt[c] * path);
    }
    sum *= dx;
  }
  vec3 la = (channels == 1 ? sum.x * u_intensity.rgb : sum * u_intensity.rgb) * u_albedo.rgb;
  o_color = vec4(la, 0.0);
}

#version 450 core
// Direct lighting of the G-buffer by every light of the frame, the sky's ambient term, and the sky
// where nothing was drawn. Its CPU twin is core_cpu::lighting_fragment (core_cpu_kernels.cpp):
// the same statements in the same order.
//
// Per light, radiance = E (kd cos_s + ks cos_r^n), the scene's units (kd is the BRDF times pi), with
//   point/spot: E = I / d^2 * window * cone * shadow * attenuation
//     window (range_m = r > 0): glTF's recommended clamp(1 - (d / r)^4, 0, 1)^2; none when r = 0;
//     cone (spot): glTF's t^2, t = clamp((cos - cos_outer) / max(cos_inner - cos_outer, 1e-3), 0, 1);
//     attenuation (in a medium that a media module draws): e^(-kt d) over the light-to-surface
//     distance; the medium is treated as filling space;
//   directional: E = irradiance * shadow, never attenuated (the sun's path through the medium has
//     no defined length), its angular radius not used for surfaces;
//   sky ambient: kd * E_sky(n), E_sky the exact cosine-weighted integral over the sphere of the
//     two-colour sky L(w) = H + (Z - H) max(w_y, 0) (sky.hpp), unoccluded:
//     E_sky(n) = pi H + (Z - H) (2/3) ((pi - a) cos a + sin a), a the angle between n and up (+Y).
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"
#include "lights.glsl"
#include "shadow_common.glsl"

layout(std140, binding = BRUME_UBO_PASS) uniform LightingBlock {
  vec4 u_extinction;   // xyz kt (1/m); w = 1: attenuate light between light and surface
  vec4 u_sky_zenith;   // rgb W/(m^2 sr); w = 1 when the scene has a Sky
  vec4 u_sky_horizon;  // rgb W/(m^2 sr)
  ivec4 u_lighting_flags;  // x = 1: ShadowMaps bound (some light has a map)
};

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

const float kPi = 3.14159265358979;

vec3 sky_radiance(vec3 dir) { return mix(u_sky_horizon.rgb, u_sky_zenith.rgb, max(dir.y, 0.0)); }

vec3 sky_irradiance(vec3 n) {
  float c = clamp(n.y, -1.0, 1.0);
  float a = acos(c);
  float s = sqrt(max(1.0 - c * c, 0.0));
  return kPi * u_sky_horizon.rgb + (u_sky_zenith.rgb - u_sky_horizon.rgb) * ((2.0 / 3.0) * ((kPi - a) * c + s));
}

vec3 phong(vec3 l, vec3 n, vec3 r, vec3 kd, vec4 ks_n) {
  float cos_s = max(dot(n, l), 0.0);
  float cos_r = max(dot(r, l), 0.0);
  return kd * cos_s + ks_n.rgb * pow(cos_r, max(ks_n.a, 1.0));
}

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  if (n4.w < 0.5) {
    o_color = vec4(u_sky_zenith.w > 0.5 ? sky_radiance(brume_view_dir(v_uv)) : vec3(0.0), 1.0);
    return;
  }
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 n = normalize(n4.xyz);
  vec3 kd = texture(t_albedo, v_uv).rgb;
  vec4 ks_n = texture(t_specular, v_uv);
  vec3 to_eye = normalize(u_camera_pos.xyz - p);
  vec3 r = reflect(-to_eye, n);
  vec3 color = texture(t_emission, v_uv).rgb;
  if (u_sky_zenith.w > 0.5) color += kd * sky_irradiance(n);
  uint tile = brume_light_tile(gl_FragCoord.xy);
  uint count = brume_tile_light_count(tile);
  for (uint k = 0u; k < count; ++k) {
    BrumeLight light = u_lights[brume_tile_light(tile, k)];
    vec3 l;
    float d2;
    float e = brume_light_falloff(light, p, l, d2);
    float inv_d = inversesqrt(d2);
    // The lookup only in frames with maps, on a uniform: llvmpipe runs the inlined lookup's body
    // past its early return otherwise (the pass took 7x as long without any map, measured).
    if (u_lighting_flags.x != 0) e *= brume_shadow_visibility(int(light.intensity_shadow.a), p, n);
    vec3 att = u_extinction.w > 0.5 ? exp(-u_extinction.xyz * (d2 * inv_d)) : vec3(1.0);
    color += light.intensity_shadow.rgb * att * e * phong(l, n, r, kd, ks_n);
  }
  for (int i = brume_first_directional(); i < u_light_counts.x; ++i) {
    BrumeLight light = u_lights[i];
    vec3 l = -light.direction_type.xyz;
    float e = 1.0;
    if (u_lighting_flags.x != 0) e = brume_shadow_visibility(int(light.intensity_shadow.a), p, n);
    color += light.intensity_shadow.rgb * e * phong(l, n, r, kd, ks_n);
  }
  o_color = vec4(color, 1.0);
}

#version 450 core
// Clear-air lighting of the G-buffer: inverse-square point lights, Phong (kd cos + ks cos^n).
#include "render_common.glsl"
#include "gbuffer_inputs.glsl"

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() {
  vec4 n4 = texture(t_normal, v_uv);
  if (n4.w < 0.5) {
    o_color = vec4(0.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 p = brume_world_from_depth(v_uv, texture(t_depth, v_uv).r);
  vec3 n = normalize(n4.xyz);
  vec3 kd = texture(t_albedo, v_uv).rgb;
  vec4 ks_n = texture(t_specular, v_uv);
  vec3 to_eye = normalize(u_camera_pos.xyz - p);
  vec3 r = reflect(-to_eye, n);
  vec3 color = texture(t_emission, v_uv).rgb;
  for (int i = 0; i < u_light_count.x; ++i) {
    vec3 to_light = u_light_position[i].xyz - p;
    float d2 = max(dot(to_light, to_light), 1e-8);
    vec3 l = to_light * inversesqrt(d2);
    float cos_s = max(dot(n, l), 0.0);
    float cos_r = max(dot(r, l), 0.0);
    color += u_light_intensity[i].rgb / d2 * (kd * cos_s + ks_n.rgb * pow(cos_r, max(ks_n.a, 1.0)));
  }
  o_color = vec4(color, 1.0);
}

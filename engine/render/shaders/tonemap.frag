#version 450 core
// HDR radiance to display: exposure, a filmic curve (ACES fit) or Reinhard, then sRGB encoding.
#include "shader_bindings.h"

layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_color;
layout(std140, binding = BRUME_UBO_PASS) uniform TonemapBlock { vec4 u_params; };

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

vec3 aces_fit(vec3 x) {
  // Narkowicz's fit of the ACES reference rendering transform.
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 srgb_encode(vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

void main() {
  vec3 hdr = max(texture(t_color, v_uv).rgb, vec3(0.0)) * u_params.x;
  vec3 ldr = u_params.y > 0.5 ? aces_fit(hdr) : hdr / (1.0 + hdr);
  o_color = vec4(srgb_encode(ldr), 1.0);
}

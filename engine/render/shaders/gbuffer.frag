#version 450 core
// G-buffer fragment stage: world normal (facing the viewer) and surface id, kd, ks, the Phong exponent, emission.
#include "gbuffer_common.glsl"

layout(location = 0) in vec3 v_normal;
layout(location = 0) out vec4 o_normal;
layout(location = 1) out vec4 o_albedo;
layout(location = 2) out vec4 o_specular;
layout(location = 3) out vec4 o_emission;

void main() {
  vec3 n = normalize(v_normal);
  // Thin and open meshes are seen from both sides: shade the side facing the camera.
  if (!gl_FrontFacing) n = -n;
  o_normal = vec4(n, u_emission.w);
  o_albedo = vec4(u_kd.rgb, 1.0);
  o_specular = u_ks_n;
  o_emission = u_emission;
}

#version 450 core
// G-buffer vertex stage: object to clip space, world normal.
#include "render_common.glsl"
#include "gbuffer_common.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 0) out vec3 v_normal;

void main() {
  v_normal = mat3(u_normal_matrix) * a_normal;
  gl_Position = u_view_proj * (u_model * vec4(a_position, 1.0));
}

#version 450 core
// sslpv-rsm: object space to one RSM face's clip space; world position and normal to the fragment stage.
// CPU twin: rsm_stages (sslpv_kernels.cpp).
#include "shader_bindings.h"
#include "sslpv_rsm_blocks.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 0) out vec4 v_world;
layout(location = 1) out vec4 v_normal;

void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = vec4(w.xyz, 1.0);
  v_normal = vec4(mat3(u_normal_matrix) * a_normal, 0.0);
  gl_Position = u_face_view_proj * w;
}

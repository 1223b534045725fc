#version 450 core
// Shadow-map depth pass: object space to the clip space of one face or cascade; no fragment stage (depth only).
#include "shader_bindings.h"

layout(std140, binding = BRUME_UBO_PASS) uniform ShadowFaceBlock {
  mat4 u_face_view_proj;  // world -> the face's clip space (ShadowRecord::view_proj)
};
layout(std140, binding = BRUME_UBO_DRAW) uniform ShadowDrawBlock {
  mat4 u_model;  // object -> world
};

layout(location = 0) in vec3 a_position;

void main() { gl_Position = u_face_view_proj * (u_model * vec4(a_position, 1.0)); }

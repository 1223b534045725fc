#version 450 core
// One triangle covering the viewport; z from a uniform so depth tests can place it.
layout(std140, binding = 1) uniform Depth { float z; };
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, z, 1.0);
}

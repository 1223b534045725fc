#version 450 core
// Writes the pixel centre divided by the target size, so each texel's value is known in closed form.
layout(std140, binding = 0) uniform Target { vec2 size; };
layout(location = 0) out vec4 color;
void main() {
  color = vec4(gl_FragCoord.xy / size, 0.25, 1.0);
}

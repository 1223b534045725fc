#version 450 core
// Present: the renderer's tone-mapped output, stretched over the window's default framebuffer.
layout(binding = 0) uniform sampler2D t_output;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(texture(t_output, v_uv).rgb, 1.0); }

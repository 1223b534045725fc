#version 450 core
// scene-host-composite: the frame's composed radiance, texel for texel, into the host's colour
// texture (rgba16f or rgba32f: the store converts). CPU twin: host_target_passes.cpp.
#include "shader_bindings.h"

layout(binding = BRUME_TEX_SCENE_COLOR) uniform sampler2D t_color;

layout(location = 0) out vec4 o_color;

void main() { o_color = texelFetch(t_color, ivec2(gl_FragCoord.xy), 0); }

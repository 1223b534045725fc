#version 450 core
// light-volumes-compose: the accumulated in-scatter added onto SceneColor (additive blending, alpha 0).
// CPU twin: light_volumes_compose_kernel.
#include "shader_bindings.h"

layout(binding = BRUME_TEX_MODULE_FIRST + 0) uniform sampler2D t_inscatter;

layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;

void main() { o_color = vec4(texelFetch(t_inscatter, ivec2(gl_FragCoord.xy), 0).rgb, 0.0); }

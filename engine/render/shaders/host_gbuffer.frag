#version 450 core
// scene-host-gbuffer: the G-buffer a host that drew its own geometry implies through its depth alone.
// Surface id 1 (opaque) where the host drew something (depth < 1), 0 (sky) where its depth keeps the
// cleared 1; the normal is unknown, (0, 1, 0); no albedo, specular or emission. CPU twin:
// host_target_passes.cpp.
#include "shader_bindings.h"

layout(binding = BRUME_TEX_GBUFFER_DEPTH) uniform sampler2D t_depth;

layout(location = 0) out vec4 o_normal;
layout(location = 1) out vec4 o_albedo;
layout(location = 2) out vec4 o_specular;
layout(location = 3) out vec4 o_emission;

void main() {
  float depth = texelFetch(t_depth, ivec2(gl_FragCoord.xy), 0).r;
  // As scene-gbuffer leaves an undrawn pixel: every target cleared to 0.
  o_normal = depth < 1.0 ? vec4(0.0, 1.0, 0.0, 1.0) : vec4(0.0);
  o_albedo = vec4(0.0);
  o_specular = vec4(0.0);
  o_emission = vec4(0.0);
}

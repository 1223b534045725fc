#version 450 core
// Test probe: GL's own depth comparison, texture(sampler2DArrayShadow, (u, v, layer, reference)), one lookup per invocation.
#include "shader_bindings.h"

layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Lookups { vec4 lookups[]; };  // u, v, layer, reference
layout(std430, binding = 1) writeonly buffer Results { float results[]; };
layout(std140, binding = BRUME_UBO_PASS) uniform LookupBlock {
  ivec4 u_lookup;  // x = count
};
layout(binding = BRUME_TEX_SHADOW_MAPS) uniform sampler2DArrayShadow u_maps;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(u_lookup.x)) return;
  results[i] = texture(u_maps, lookups[i]);
}

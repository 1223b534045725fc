#version 450 core
// Test probe: brume_shadow_visibility at given world points and normals, one invocation each.
#include "shadow_common.glsl"

layout(local_size_x = 64) in;

struct Probe {
  vec4 p;  // xyz world position (m)
  vec4 n;  // xyz unit normal
};
layout(std430, binding = 0) readonly buffer Probes { Probe probes[]; };
layout(std430, binding = 1) writeonly buffer Results { float visibility[]; };
layout(std140, binding = BRUME_UBO_PASS) uniform ProbeBlock {
  ivec4 u_probe;  // x = probe count, y = shadow index
};

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(u_probe.x)) return;
  visibility[i] = brume_shadow_visibility(u_probe.y, probes[i].p.xyz, probes[i].n.xyz);
}

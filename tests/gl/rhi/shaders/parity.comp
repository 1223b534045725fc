#version 450 core
// Parity kernel: the same integer and float work the null device's CPU kernel does.
#include "rhi_test_constants.h"
#include "rhi_test_common.glsl"
layout(local_size_x = BRUME_PARITY_GROUP_SIZE) in;
layout(std430, binding = 0) buffer Ints { uint ints[]; };
layout(std430, binding = 1) buffer Floats { float floats[]; };
layout(std140, binding = 0) uniform Params { uint seed; float scale; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  ints[i] = brume_hash(i ^ seed);
  floats[i] = brume_rational(float(i) * scale);
}

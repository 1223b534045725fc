#version 450 core
// sslpv-propagate, one step: each cell gathers from its 6 axial neighbours through the sparse
// transfer matrices (the neighbour's medium factors first), then joins the accumulation.
// CPU twin: propagate_kernel -> propagate_cells (lpv_propagator.cpp), the same sequence per cell.
#include "shader_bindings.h"
#include "sslpv_common.glsl"

layout(local_size_x = SSLPV_LOCAL_SIZE) in;

layout(std140, binding = BRUME_UBO_PASS) uniform PropagateBlock {
  uvec4 u_dims;   // nx, ny, nz, accumulate
  uvec4 u_bases;  // source, destination, accumulation, medium
  vec4 u_sides[12];
};
layout(std430, binding = SSLPV_SSBO_GRIDS) buffer Grids { float grid[]; };

float src(uint ch, uint k, uint i, uint pc) { return grid[(u_bases.x + 4u * ch + k) * pc + i]; }

// One side: a the band-1 slot along its axis, b and c the two others.
void side(inout vec4 dst, uint ch, uint j, uint pc, uint s, int a, int b, int c) {
  vec4 m = u_sides[2u * s];
  float mbb = u_sides[2u * s + 1u].x;
  float f0 = grid[(u_bases.w + ch) * pc + j];
  float f1 = grid[(u_bases.w + 3u + ch) * pc + j];
  float s0 = src(ch, 0u, j, pc) * f0;
  float sa = src(ch, uint(a), j, pc) * f1;
  dst[0] += m.x * s0 + m.y * sa;
  dst[a] += m.z * s0 + m.w * sa;
  dst[b] += mbb * (src(ch, uint(b), j, pc) * f1);
  dst[c] += mbb * (src(ch, uint(c), j, pc) * f1);
}

void main() {
  uint id = gl_GlobalInvocationID.x;
  uvec3 d = u_dims.xyz;
  if (id >= d.x * d.y * d.z) return;
  uvec3 cell = uvec3(id % d.x, (id / d.x) % d.y, id / (d.x * d.y));
  uint pc = sslpv_padded_cells(d);
  uint i = sslpv_padded_index(d, cell);
  uint sy = d.x + 2u, sz = sy * (d.y + 2u);
  for (uint ch = 0u; ch < 3u; ++ch) {
    vec4 dst = vec4(0.0);
    // SourceSide order: -x, +x, -y, +y, -z, +z (the source's side of the destination).
    side(dst, ch, i - 1u, pc, 0u, 3, 1, 2);
    side(dst, ch, i + 1u, pc, 1u, 3, 1, 2);
    side(dst, ch, i - sy, pc, 2u, 1, 2, 3);
    side(dst, ch, i + sy, pc, 3u, 1, 2, 3);
    side(dst, ch, i - sz, pc, 4u, 2, 1, 3);
    side(dst, ch, i + sz, pc, 5u, 2, 1, 3);
    for (uint k = 0u; k < 4u; ++k) {
      grid[(u_bases.y + 4u * ch + k) * pc + i] = dst[k];
      if (u_dims.w != 0u) grid[(u_bases.z + 4u * ch + k) * pc + i] += dst[k];
    }
  }
}

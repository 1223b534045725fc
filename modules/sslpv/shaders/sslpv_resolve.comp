#version 450 core
// sslpv-propagate's last dispatch: the accumulation into three rgba32f 3-D images for sslpv-render's
// trilinear lookup. CPU twin: resolve_kernel (sslpv_kernels.cpp).
#include "shader_bindings.h"
#include "sslpv_common.glsl"

layout(local_size_x = SSLPV_LOCAL_SIZE) in;

layout(std140, binding = BRUME_UBO_PASS) uniform ResolveBlock {
  uvec4 u_dims;   // nx, ny, nz, w 1 = the crossing readout
  vec4 u_scale;   // x band 0, y band 1
};
layout(std430, binding = SSLPV_SSBO_GRIDS) readonly buffer Grids { float grid[]; };
layout(rgba32f, binding = SSLPV_IMG_ACCUM_FIRST) uniform writeonly image3D i_accum_r;
layout(rgba32f, binding = SSLPV_IMG_ACCUM_FIRST + 1) uniform writeonly image3D i_accum_g;
layout(rgba32f, binding = SSLPV_IMG_ACCUM_FIRST + 2) uniform writeonly image3D i_accum_b;

// The crossing readout: what the cell passes on (its medium factors), scaled so that sslpv-render's
// exit factor of it is the flux through one face toward the normal over pi (resolve_kernel).
vec4 coeffs(uint ch, uint i, uint pc) {
  uint a = (SSLPV_GRID_ACCUM + 4u * ch) * pc + i;
  vec4 c = vec4(grid[a], grid[a + pc], grid[a + 2u * pc], grid[a + 3u * pc]);
  if (u_dims.w == 0u) return c;
  float f0 = grid[(SSLPV_GRID_MEDIUM + ch) * pc + i];
  float f1 = grid[(SSLPV_GRID_MEDIUM + 3u + ch) * pc + i];
  return vec4(u_scale.x * (f0 * c.x), u_scale.y * (f1 * c.y), u_scale.y * (f1 * c.z), u_scale.y * (f1 * c.w));
}

void main() {
  uint id = gl_GlobalInvocationID.x;
  uvec3 d = u_dims.xyz;
  if (id >= d.x * d.y * d.z) return;
  uvec3 cell = uvec3(id % d.x, (id / d.x) % d.y, id / (d.x * d.y));
  uint pc = sslpv_padded_cells(d);
  uint i = sslpv_padded_index(d, cell);
  ivec3 c = ivec3(cell);
  imageStore(i_accum_r, c, coeffs(0u, i, pc));
  imageStore(i_accum_g, c, coeffs(1u, i, pc));
  imageStore(i_accum_b, c, coeffs(2u, i, pc));
}

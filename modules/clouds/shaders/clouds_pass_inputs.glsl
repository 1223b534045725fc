// What clouds-gather reads besides the G-buffer: the baked fields as five rgba32f 3-D textures at
// the module's slots (clouds_frame_bake.hpp: kFrameTexelFloats), sampled with a linear, clamp-to-edge sampler and the pass block, mirrored in C++
// by clouds::CloudsPassBlock (clouds_gather_kernel.hpp, size pinned by a static_assert).
#include "shader_bindings.h"

layout(binding = BRUME_TEX_MODULE_FIRST + 0) uniform sampler3D t_cloud_medium;  // kappa, T_s, dense, 0
layout(binding = BRUME_TEX_MODULE_FIRST + 1) uniform sampler3D t_cloud_i0;      // I0 r, g, b
layout(binding = BRUME_TEX_MODULE_FIRST + 2) uniform sampler3D t_cloud_sky_r;   // R0, R1 xyz of red
layout(binding = BRUME_TEX_MODULE_FIRST + 3) uniform sampler3D t_cloud_sky_g;
layout(binding = BRUME_TEX_MODULE_FIRST + 4) uniform sampler3D t_cloud_sky_b;
// The low-density segments' cube field (cloud_cube_field.hpp: cube_field_texels): SH coefficient k
// of every probe at x offset k * u_field_size.x; rgb: the channels.
layout(binding = BRUME_TEX_MODULE_FIRST + 5) uniform sampler3D t_cloud_field;

layout(std140, binding = BRUME_UBO_PASS) uniform CloudsBlock {
  vec4 u_origin_albedo;   // xyz: grid minimum corner (m); w: albedo
  vec4 u_spacing_g;       // xyz: voxel edges (m); w: HG g
  ivec4 u_size_substeps;  // xyz: voxels; w: substeps per voxel segment
  vec4 u_sun_travel;      // xyz: unit direction the sunlight travels
  vec4 u_sun_irradiance;  // rgb: W/m^2 facing the sun
  vec4 u_terms;           // x: 1 = single scattering, y: 1 = diffusion
  vec4 u_fog_kt;          // rgb: the medium's extinction between the eye and the cloud (1/m)
  vec4 u_low_density;     // x: 1 = the low-density segments, y: thin below, z: blend band, w: smallest voxel edge (m)
  ivec4 u_field_size;     // xyz: probes of the cube field; w: its SH band limit L
  vec4 u_field_spacing;   // xyz: probe spacing (m)
};

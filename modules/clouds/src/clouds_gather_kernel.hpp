// The CPU twin of clouds_gather.frag, for the null device: the same pixel from the same bindings.
//
// It reads what the shader reads (the camera block, the G-buffer's depth and normal with their
// nearest sampler, SceneColor, the CloudsPassBlock) and marches the pixel's ray with gather_ray():
// the gather's one implementation, over the baked fields in host memory (the arrays the module
// uploaded as the five 3-D textures), so a null frame is the CPU gather per pixel.
#pragma once

#include <memory>

#include <glm/vec4.hpp>

#include "brume/clouds/clouds_frame_bake.hpp"
#include "brume/rhi/cpu_raster.hpp"

namespace brume::clouds {

// Mirror of CloudsBlock in clouds_pass_inputs.glsl (std140).
struct CloudsPassBlock {
  glm::vec4 origin_albedo;   // xyz: the grid's minimum corner (m); w: albedo
  glm::vec4 spacing_g;       // xyz: voxel edges (m); w: HG g
  glm::ivec4 size_substeps;  // xyz: voxels; w: substeps per voxel segment
  glm::vec4 sun_travel;      // xyz: unit direction the sunlight travels; w: 0
  glm::vec4 sun_irradiance;  // rgb: W/m^2 facing the sun (the baked channels'); w: 0
  glm::vec4 terms;           // x: 1 = single scattering, y: 1 = diffusion; zw: 0
  glm::vec4 fog_kt;          // rgb: the medium's extinction between the eye and the cloud (1/m); w: 0
  glm::vec4 low_density;     // x: 1 = the low-density segments, y: thin below, z: blend band, w: smallest voxel edge (m)
  glm::ivec4 field_size;     // xyz: probes of the cube field; w: its SH band limit L
  glm::vec4 field_spacing;   // xyz: probe spacing (m); w: 0
};
static_assert(sizeof(CloudsPassBlock) == 160, "CloudsPassBlock must match std140 in clouds_pass_inputs.glsl");

// The bake behind the textures, shared with the kernel; the module replaces it between frames.
struct CloudsKernelData {
  std::shared_ptr<const CloudsFrameBake> bake;
};

// clouds-gather: T_cloud SceneColor + e^{-fog_kt s_entry} L_cloud (alpha 1).
[[nodiscard]] rhi::CpuFragmentKernel clouds_gather_kernel(std::shared_ptr<const CloudsKernelData> data);

// The settings the block encodes (substeps, the terms, the low-density band; the J term is never
// used in the frame).
[[nodiscard]] GatherSettings gather_settings_of(const CloudsPassBlock& b);

}  // namespace brume::clouds

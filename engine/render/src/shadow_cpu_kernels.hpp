// The depth pass's CPU vertex kernel (shadow_depth.vert's twin) and the std140 blocks both read.
#pragma once

#include <glm/mat4x4.hpp>

#include "brume/rhi/cpu_raster.hpp"

namespace brume::render {

// ShadowFaceBlock at BRUME_UBO_PASS.
struct ShadowFaceBlock {
  glm::mat4 view_proj;
};
static_assert(sizeof(ShadowFaceBlock) == 64, "ShadowFaceBlock must match std140 in shadow_depth.vert");

// ShadowDrawBlock at BRUME_UBO_DRAW.
struct ShadowDrawBlock {
  glm::mat4 model;
};
static_assert(sizeof(ShadowDrawBlock) == 64, "ShadowDrawBlock must match std140 in shadow_depth.vert");

// shadow_depth.vert on the CPU: a vertex kernel and no fragment kernel, so the null device
// rasterises depth only.
[[nodiscard]] rhi::CpuRasterStages shadow_depth_stages();

}  // namespace brume::render

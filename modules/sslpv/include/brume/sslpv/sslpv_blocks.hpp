// The std140 blocks of the SSLPV passes, mirrored from sslpv_common.glsl (sizes pinned).
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "sslpv_layout.h"

namespace brume::sslpv {

// sslpv-rsm, one face (BRUME_UBO_PASS).
struct RsmFaceBlock {
  glm::mat4 view_proj;  // world -> the face's clip space
  glm::vec4 light;      // xyz position m (point, spot) or unit travel direction (directional); w SSLPV_LIGHT_*
  glm::vec4 intensity;  // rgb W/sr (point, spot; on the axis) or W/m^2 (directional); w range m (0 = unbounded)
  glm::vec4 spot;       // xyz unit cone axis, w cos_outer
  glm::vec4 frame;      // x cos_inner, y tan(half field of view) or (directional) texel area m^2, z texels per side
};
static_assert(sizeof(RsmFaceBlock) == 128, "RsmFaceBlock must match std140 in sslpv_common.glsl");

// sslpv-rsm, one draw (BRUME_UBO_DRAW).
struct RsmDrawBlock {
  glm::mat4 model;
  glm::mat4 normal_matrix;  // inverse transpose of model
  glm::vec4 params;         // x 1 translucent (injected) / 0 opaque (occludes only), y eta of its material
};
static_assert(sizeof(RsmDrawBlock) == 144, "RsmDrawBlock must match std140 in sslpv_common.glsl");

// sslpv-inject (BRUME_UBO_PASS).
struct InjectBlock {
  glm::uvec4 dims;    // nx, ny, nz, face count
  glm::vec4 origin;   // xyz grid origin m, w cell width m
  glm::uvec4 rsm;     // x texels per side, y 1 when g_0 is accumulated (skip 0)
  // The cells [lo, hi) that can hold a translucent texel (the lit draws' box); the others are zeroed.
  glm::uvec4 cell_lo;
  glm::uvec4 cell_hi;
  glm::mat4 view_proj[SSLPV_MAX_FACES];
  glm::vec4 light[SSLPV_MAX_FACES];  // as RsmFaceBlock::light
};
static_assert(sizeof(InjectBlock) == 80 + 80 * SSLPV_MAX_FACES, "InjectBlock must match std140 in sslpv_common.glsl");

// sslpv-propagate, one step (BRUME_UBO_PASS).
struct PropagateBlock {
  glm::uvec4 dims;    // nx, ny, nz, 1 when this step is accumulated
  glm::uvec4 bases;   // source, destination, accumulation, medium array bases (SSLPV_GRID_*)
  glm::vec4 sides[12];  // side s: [2s] = (m00, m0a, ma0, maa), [2s+1] = (mbb, band-1 slot a, 0, 0)
};
static_assert(sizeof(PropagateBlock) == 224, "PropagateBlock must match std140 in sslpv_common.glsl");

// sslpv-resolve-grid: the accumulation into the 3-D textures (BRUME_UBO_PASS), as it is (w 0) or
// (w 1, the crossing readout) as the light each cell passes across one face toward n: band 0
// scale.x f0 c00, band 1 scale.y f1 c1m, f0 and f1 the cell's medium factors, written as the
// coefficients whose exit factor is that flux / pi (crossing_scales, lpv_propagator.hpp).
struct ResolveBlock {
  glm::uvec4 dims;  // nx, ny, nz, w 1 = the crossing readout
  glm::vec4 scale;  // x band 0, y band 1 (crossing readout)
};
static_assert(sizeof(ResolveBlock) == 32, "ResolveBlock must match std140 in sslpv_resolve.comp");

// sslpv-render (BRUME_UBO_PASS).
struct RenderBlock {
  glm::vec4 origin;  // xyz grid origin m, w cell width m
  glm::vec4 dims;    // nx, ny, nz; w 1 = debug view (the cell's exit factor on every surface in the grid)
  glm::vec4 eta[SSLPV_MAX_ETAS / 4];  // eta of translucent material i at [i / 4][i % 4]
};
static_assert(sizeof(RenderBlock) == 32 + 4 * SSLPV_MAX_ETAS, "RenderBlock must match std140 in sslpv_common.glsl");

}  // namespace brume::sslpv

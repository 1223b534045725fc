// The CPU twins of airlight_surface.frag and airlight_resolve.frag, for the null device: the same
// pixel from the same bindings.
//
// They read what the shaders read (camera block, the light buffer's point lights, the AirlightPassBlock, the G-buffer
// with its nearest sampler, SceneColor for the resolve) and evaluate the pixel's contribution with
// pixel_surface_airlight_tabulated() / pixel_inscatter_tabulated(): the float table path the
// shaders mirror, over the tables in host memory. The tables are the arrays the
// module uploaded as t_h_* / t_j_*; the kernel takes them from `tables` instead of filtering the
// bound textures, so a null frame is the module's CPU reference per pixel.
#pragma once

#include <glm/vec4.hpp>
#include <memory>

#include "brume/airlight/airlight_tables.hpp"
#include "brume/rhi/cpu_raster.hpp"

namespace brume::airlight {

// Mirror of AirlightBlock in airlight_pass_inputs.glsl (std140).
struct AirlightPassBlock {
  glm::vec4 kt;      // rgb: extinction per channel (1/m); w: 1 when all three are equal
  glm::vec4 w_lo;    // (2k+1) g^k, k = 0..3 (exact mode: 1, 0, 0, 0)
  glm::vec4 w_hi;    // k = 4..7
  glm::vec4 params;  // x: g, y: 1 in exact mode, z: ray-march samples, w: 1 = La only (debug view)
  glm::vec4 albedo;  // rgb: sigma_s / kappa_t per channel; w: 0 = leave shadowed point lights out of La
  glm::vec4 cull;    // x: p_max pi / cutoff (inscatter_cull.hpp); < 0: every point light, no tile list
};
static_assert(sizeof(AirlightPassBlock) == 96, "AirlightPassBlock must match std140 in airlight_pass_inputs.glsl");

// The tables the module currently has on the GPU, shared with the kernel. The module replaces the
// pointers between frames (never while a frame executes).
struct AirlightKernelTables {
  std::shared_ptr<const AirlightTables> legendre;  // h_legendre, j_legendre
  std::shared_ptr<const AirlightTables> exact;     // h_exact, j_exact for the current g (may be null)
};

// airlight-surface: albedo Lp,a, added onto SceneColor (alpha 0).
[[nodiscard]] rhi::CpuFragmentKernel airlight_surface_kernel(std::shared_ptr<const AirlightKernelTables> tables);
// airlight-resolve: T(d_vp) SceneColor + albedo La (the sky: a surface at infinite distance).
[[nodiscard]] rhi::CpuFragmentKernel airlight_resolve_kernel(std::shared_ptr<const AirlightKernelTables> tables);

}  // namespace brume::airlight

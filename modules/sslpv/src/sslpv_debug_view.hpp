// The grid debug views (sslpv.debug_view = cells | flux | sh_lobes): the sslpv-debug pass's block
// and its null-device twin of shaders/sslpv_debug.frag.
#pragma once

#include <glm/vec4.hpp>

#include "brume/rhi/cpu_raster.hpp"

namespace brume::sslpv {

inline constexpr float kDebugCells = 1.0f, kDebugFlux = 2.0f, kDebugShLobes = 3.0f;

// sslpv-debug (BRUME_UBO_PASS).
struct DebugBlock {
  glm::vec4 origin;  // xyz grid origin m, w cell width m
  glm::vec4 dims;    // nx, ny, nz; w kDebugCells, kDebugFlux or kDebugShLobes
};
static_assert(sizeof(DebugBlock) == 32, "DebugBlock must match std140 in sslpv_debug.frag");

[[nodiscard]] rhi::CpuFragmentKernel debug_kernel();

}  // namespace brume::sslpv

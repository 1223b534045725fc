// CPU twins of the core passes' shaders, so a Renderer frame on the null device has pixels.
//
// Each kernel mirrors its GLSL statement by statement in float (same formulas, same order where
// it matters), so images from the null device and from GL differ only by rounding and by the
// drivers' freedom in transcendental functions and unorm/half conversion.
#pragma once

#include "brume/rhi/cpu_raster.hpp"

namespace brume::render::core_cpu {

// gbuffer.vert + gbuffer.frag: world normal (facing the viewer), kd, ks/n, emission into 4 targets.
[[nodiscard]] rhi::CpuRasterStages gbuffer_stages();
// lighting.frag: Lambert + Phong of every light in the tile grid and every directional light, the
// sky ambient term, and the sky radiance where nothing was drawn.
[[nodiscard]] rhi::CpuFragmentKernel lighting_fragment();
// tonemap.frag: exposure, ACES fit or Reinhard, sRGB encoding.
[[nodiscard]] rhi::CpuFragmentKernel tonemap_fragment();

}  // namespace brume::render::core_cpu

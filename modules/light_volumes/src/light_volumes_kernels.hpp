// The CPU twins of light_volume.vert, light_volume.frag, light_volume_march.frag and light_volumes_compose.frag, for the null device.
//
// They read the bindings the shaders read (camera block, LightVolumeDrawBlock, the shadow-map depth
// array, the G-buffer) and do the shaders' float arithmetic; F comes from airlight_tabulated over
// the exact-HG H table in host memory (the array the module uploaded as t_h_exact), so a null
// frame is the module's float CPU path per pixel.
#pragma once

#include <memory>

#include "brume/airlight/h_table.hpp"
#include "brume/rhi/cpu_raster.hpp"

namespace brume::light_volumes {

// The exact-HG H table the module has on the GPU; replaced between frames when g changes.
struct LightVolumeKernelTable {
  std::shared_ptr<const airlight::HTable> h_exact;
};

[[nodiscard]] rhi::CpuVertexKernel light_volume_vertex_kernel();
[[nodiscard]] rhi::CpuFragmentKernel light_volume_fragment_kernel(std::shared_ptr<const LightVolumeKernelTable> table);
// light_volume_march.frag: the midpoint-rule march of one face over the pixel's ray (full screen).
[[nodiscard]] rhi::CpuFragmentKernel light_volume_march_kernel();
[[nodiscard]] rhi::CpuFragmentKernel light_volumes_compose_kernel();

}  // namespace brume::light_volumes

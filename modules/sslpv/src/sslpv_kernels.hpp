// The null device's twins of the SSLPV passes (sslpv_rsm.vert/.frag, sslpv_inject.comp,
// sslpv_propagate.comp, sslpv_resolve.comp, sslpv_render.frag), built on the module's CPU core.
#pragma once

#include "brume/rhi/cpu_kernel.hpp"
#include "brume/rhi/cpu_raster.hpp"

namespace brume::sslpv {

[[nodiscard]] rhi::CpuRasterStages rsm_stages();
[[nodiscard]] rhi::CpuKernel inject_kernel();
[[nodiscard]] rhi::CpuKernel propagate_kernel();
[[nodiscard]] rhi::CpuKernel resolve_kernel();
[[nodiscard]] rhi::CpuFragmentKernel render_kernel();

}  // namespace brume::sslpv

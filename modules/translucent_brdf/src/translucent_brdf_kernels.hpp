// CPU twins of the translucent-brdf fragment stages, so the null device draws the module's passes.
#pragma once

#include "brume/rhi/cpu_raster.hpp"

namespace brume::translucent_brdf {

[[nodiscard]] rhi::CpuFragmentKernel irradiance_kernel();  // translucent_brdf_irradiance.frag
[[nodiscard]] rhi::CpuFragmentKernel single_kernel();      // translucent_brdf_single.frag
[[nodiscard]] rhi::CpuFragmentKernel multiple_kernel();    // translucent_brdf_multiple.frag
[[nodiscard]] rhi::CpuFragmentKernel transmission_kernel();  // translucent_brdf_transmission.frag
[[nodiscard]] rhi::CpuFragmentKernel compose_kernel();     // translucent_brdf_compose.frag

}  // namespace brume::translucent_brdf

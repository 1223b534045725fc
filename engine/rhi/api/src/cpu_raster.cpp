// The CPU twin of the full-screen triangle's vertex stage.
#include "brume/rhi/cpu_raster.hpp"

namespace brume::rhi {

CpuVertexKernel fullscreen_vertex_kernel() {
  return [](const KernelBindings&, const VertexInput& in, VertexOutput& out) {
    // Same integer arithmetic as fullscreen.vert: p = ((id << 1) & 2, id & 2).
    const float px = static_cast<float>((in.vertex_id << 1) & 2u);
    const float py = static_cast<float>(in.vertex_id & 2u);
    out.varyings[0] = {px, py, 0.0f, 0.0f};
    out.position = {px * 2.0f - 1.0f, py * 2.0f - 1.0f, 0.0f, 1.0f};
  };
}

}  // namespace brume::rhi

// shadow_depth_stages: gl_Position = face view_proj * model * position, in float as the GLSL computes it.
#include "shadow_cpu_kernels.hpp"

#include <glm/vec4.hpp>

#include "brume/render/shader_bindings.h"

namespace brume::render {

rhi::CpuRasterStages shadow_depth_stages() {
  rhi::CpuRasterStages s;
  s.vertex = [](const rhi::KernelBindings& b, const rhi::VertexInput& in, rhi::VertexOutput& out) {
    const auto face = b.uniform<ShadowFaceBlock>(BRUME_UBO_PASS);
    const auto draw = b.uniform<ShadowDrawBlock>(BRUME_UBO_DRAW);
    const glm::vec4 p = face.view_proj * (draw.model * glm::vec4(in.attributes[0][0], in.attributes[0][1],
                                                                  in.attributes[0][2], 1.0f));
    out.position = {p.x, p.y, p.z, p.w};
  };
  s.varyings = 0;
  return s;
}

}  // namespace brume::render

// CPU twin of shaders/sslpv_debug.frag: the same float operations, in the same order.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"
#include "sslpv_debug_view.hpp"

namespace brume::sslpv {

rhi::CpuFragmentKernel debug_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const float u = in.varyings[0][0], v = in.varyings[0][1];
    out.colors[0] = rhi::sample(b, BRUME_TEX_SCENE_COLOR, u, v);
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto blk = b.uniform<DebugBlock>(BRUME_UBO_PASS);
    const rhi::Float4 n4 = rhi::sample(b, BRUME_TEX_GBUFFER_NORMAL, u, v);
    if (!(n4[3] > 0.5f)) return;
    const float depth = rhi::sample(b, BRUME_TEX_GBUFFER_DEPTH, u, v)[0];
    const glm::vec4 w = camera.inv_view_proj * glm::vec4(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
    const glm::vec3 p = glm::vec3(w) / w.w;
    const glm::vec3 n = glm::normalize(glm::vec3(n4[0], n4[1], n4[2]));
    const float cell = blk.origin.w;
    const glm::vec3 dims(blk.dims);
    const glm::vec3 gp = (p - glm::vec3(blk.origin)) / cell;
    if (!(gp.x >= 0.0f && gp.y >= 0.0f && gp.z >= 0.0f && gp.x <= dims.x && gp.y <= dims.y && gp.z <= dims.z)) return;
    const glm::vec3 q = gp - 0.5f * n;
    const float mode = blk.dims.w;
    if (mode < 1.5f || mode > 2.5f) {
      std::int32_t c[3];
      for (int a = 0; a < 3; ++a)
        c[a] = std::clamp(static_cast<std::int32_t>(std::floor(q[a])), 0, static_cast<std::int32_t>(dims[a]) - 1);
      const rhi::Float4 ar = rhi::texel_fetch(b.texture(BRUME_TEX_MODULE_FIRST), c[0], c[1], c[2]);
      const rhi::Float4 ag = rhi::texel_fetch(b.texture(BRUME_TEX_MODULE_FIRST + 1), c[0], c[1], c[2]);
      const rhi::Float4 ab = rhi::texel_fetch(b.texture(BRUME_TEX_MODULE_FIRST + 2), c[0], c[1], c[2]);
      if (mode < 1.5f) {
        std::uint32_t h = (static_cast<std::uint32_t>(c[0]) * 73856093u) ^ (static_cast<std::uint32_t>(c[1]) * 19349663u) ^
                          (static_cast<std::uint32_t>(c[2]) * 83492791u);
        h *= 2654435761u;
        const glm::vec3 rgb = glm::vec3(static_cast<float>((h >> 8) & 255u), static_cast<float>((h >> 16) & 255u),
                                        static_cast<float>((h >> 24) & 255u)) *
                                  (0.75f / 255.0f) +
                              0.25f;
        const bool lit = ar[0] != 0.0f || ag[0] != 0.0f || ab[0] != 0.0f;
        const glm::vec3 o = (lit ? 1.0f : 0.25f) * rgb;
        out.colors[0] = {o.x, o.y, o.z, 1.0f};
      } else {
        const float c0 = ar[0] + ag[0] + ab[0];
        const glm::vec3 vec(ar[3] + ag[3] + ab[3], ar[1] + ag[1] + ab[1], ar[2] + ag[2] + ab[2]);
        const float len = glm::length(vec);
        glm::vec3 rgb(0.0f);
        if (c0 > 0.0f) rgb = len > 0.0f ? 0.5f + (0.5f / len) * vec : glm::vec3(0.5f);
        out.colors[0] = {rgb.x, rgb.y, rgb.z, 1.0f};
      }
      return;
    }
    const glm::vec3 uvw = q / dims;
    const float k = 2.0f * 1.7724538509055159f / (cell * cell);
    out.colors[0] = {k * rhi::sample_3d(b, BRUME_TEX_MODULE_FIRST, uvw.x, uvw.y, uvw.z)[0],
                     k * rhi::sample_3d(b, BRUME_TEX_MODULE_FIRST + 1, uvw.x, uvw.y, uvw.z)[0],
                     k * rhi::sample_3d(b, BRUME_TEX_MODULE_FIRST + 2, uvw.x, uvw.y, uvw.z)[0], 1.0f};
  };
}

}  // namespace brume::sslpv

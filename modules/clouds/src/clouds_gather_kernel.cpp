// clouds-gather on the CPU: the view ray and the scene depth in float as the GLSL decodes them,
// the march in double through gather_ray, composed over SceneColor.
#include "clouds_gather_kernel.hpp"

#include <array>
#include <cmath>
#include <span>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brume/base/assert.hpp"
#include "brume/clouds/cloud_cube_field.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"

namespace brume::clouds {

namespace {

// brume_world_from_depth() of render_common.glsl.
glm::vec3 world_from_depth(const glm::mat4& inv_view_proj, float u, float v, float depth) {
  const glm::vec4 w = inv_view_proj * glm::vec4(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
  return glm::vec3(w) / w.w;
}

}  // namespace

GatherSettings gather_settings_of(const CloudsPassBlock& b) {
  GatherSettings s;
  s.single_scattering = b.terms.x > 0.5f;
  s.diffusion = b.terms.y > 0.5f;
  s.diffusion_first_moment = false;
  s.sky_background = false;
  s.substeps = static_cast<std::uint32_t>(b.size_substeps.w);
  s.low_density = b.low_density.x > 0.5f;
  s.low_density_below = static_cast<double>(b.low_density.y);
  s.low_density_blend = static_cast<double>(b.low_density.z);
  return s;
}

rhi::CpuFragmentKernel clouds_gather_kernel(std::shared_ptr<const CloudsKernelData> data) {
  return [data = std::move(data)](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    BRUME_ASSERT(data->bake != nullptr, "clouds-gather kernel: drawn without a bake");
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto block = b.uniform<CloudsPassBlock>(BRUME_UBO_PASS);
    const float u = in.varyings[0][0], v = in.varyings[0][1];
    const glm::vec3 eye(camera.camera_pos);
    const glm::vec3 dir = glm::normalize(world_from_depth(camera.inv_view_proj, u, v, 1.0f) - eye);
    // Where nothing was drawn the ray runs through the whole box (the sky is behind it).
    double t_max = 1e12;
    if (rhi::sample(b, BRUME_TEX_GBUFFER_NORMAL, u, v)[3] > 0.5f) {
      const float depth = rhi::sample(b, BRUME_TEX_GBUFFER_DEPTH, u, v)[0];
      t_max = glm::length(world_from_depth(camera.inv_view_proj, u, v, depth) - eye);
    }
    const GatherFields fields = data->bake->fields();
    const GatherSettings settings = gather_settings_of(block);
    std::array<SegmentSource, kMaxFrameSegments> sources{};
    std::size_t count = 0;
    if (settings.low_density) {
      for (const LowDensitySegment& seg : low_density_segments(*fields.medium, glm::dvec3(eye), glm::dvec3(dir), t_max, settings)) {
        if (count == kMaxFrameSegments) break;
        sources[count++] = field_segment_source(data->bake->cube_field, fields, seg, glm::dvec3(dir));
      }
    }
    const RayGather r = gather_ray(fields, glm::dvec3(eye), glm::dvec3(dir), t_max, settings,
                                   std::span<const SegmentSource>(sources.data(), count));
    const rhi::Float4 scene = rhi::sample(b, BRUME_TEX_SCENE_COLOR, u, v);
    for (std::size_t c = 0; c < 3; ++c) {
      const double fog = r.radiance[c] > 0.0 ? std::exp(-static_cast<double>(block.fog_kt[static_cast<int>(c)]) * r.entry_t) : 0.0;
      out.colors[0][c] = static_cast<float>(r.transmittance * scene[c] + fog * r.radiance[c]);
    }
    out.colors[0][3] = 1.0f;
  };
}

}  // namespace brume::clouds

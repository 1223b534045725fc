// airlight-resolve on the CPU: G-buffer decode and view ray in float as the GLSL does, the pixel by pixel_radiance_tabulated.
#include "airlight_resolve_kernel.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <algorithm>
#include <cmath>
#include <span>

#include "brume/airlight/airlight_pixel.hpp"
#include "brume/base/assert.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"

namespace brume::airlight {
namespace {

// brume_world_from_depth() of render_common.glsl.
glm::vec3 world_from_depth(const glm::mat4& inv_view_proj, float u, float v, float depth) {
  const glm::vec4 w = inv_view_proj * glm::vec4(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
  return glm::vec3(w) / w.w;
}

// The Legendre order the weights encode: w_k = (2k+1) g^k up to N, 0 above. For g = 0 every
// w_k above 0 vanishes and the order does not change the result.
int order_of(const AirlightPassBlock& b) {
  const float w[8] = {b.w_lo.x, b.w_lo.y, b.w_lo.z, b.w_lo.w, b.w_hi.x, b.w_hi.y, b.w_hi.z, b.w_hi.w};
  int order = 0;
  for (int k = 0; k < 8; ++k)
    if (w[k] != 0.0f) order = k;
  return order;
}

}  // namespace

rhi::CpuFragmentKernel airlight_resolve_kernel(std::shared_ptr<const AirlightKernelTables> tables) {
  return [tables = std::move(tables)](const rhi::KernelBindings& b, const rhi::FragmentInput& in,
                                      rhi::FragmentOutput& out) {
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto lights = b.uniform<render::PointLightsBlock>(BRUME_UBO_LIGHTS);
    const auto block = b.uniform<AirlightPassBlock>(BRUME_UBO_PASS);
    const float u = in.varyings[0][0], v = in.varyings[0][1];

    const rhi::Float4 n4 = rhi::sample(b, BRUME_TEX_GBUFFER_NORMAL, u, v);
    const bool hit = n4[3] > 0.5f;
    const glm::vec3 eye(camera.camera_pos);
    const glm::vec3 dir = glm::normalize(world_from_depth(camera.inv_view_proj, u, v, 1.0f) - eye);
    float d_vp = 0.0f;
    if (hit) {
      const float depth = rhi::sample(b, BRUME_TEX_GBUFFER_DEPTH, u, v)[0];
      d_vp = glm::length(world_from_depth(camera.inv_view_proj, u, v, depth) - eye);
    }
    const bool surface = hit && block.params.w < 0.5f;

    PixelInput px;
    px.eye = math::DVec3(eye);
    px.view_dir = math::DVec3(dir);
    px.hit = hit;
    px.depth = d_vp;
    if (hit) px.normal = math::DVec3(glm::normalize(glm::vec3(n4[0], n4[1], n4[2])));
    glm::vec3 emission(0.0f);
    if (surface) {
      // The debug view (La only) keeps the ray's end at the surface but drops the surface's light.
      const rhi::Float4 kd = rhi::sample(b, BRUME_TEX_GBUFFER_ALBEDO, u, v);
      const rhi::Float4 ks_n = rhi::sample(b, BRUME_TEX_GBUFFER_SPECULAR, u, v);
      const rhi::Float4 e = rhi::sample(b, BRUME_TEX_GBUFFER_EMISSION, u, v);
      px.kd = {kd[0], kd[1], kd[2]};
      px.ks = {ks_n[0], ks_n[1], ks_n[2]};
      px.phong_n = ks_n[3];
      emission = glm::vec3(e[0], e[1], e[2]);
    }

    Medium m;
    m.kt = {block.kt.x, block.kt.y, block.kt.z};
    m.albedo = {block.albedo.x, block.albedo.y, block.albedo.z};
    const bool exact = block.params.y > 0.5f;
    m.phase = {exact ? PhaseMode::kExact : PhaseMode::kLegendre, block.params.x, order_of(block)};
    const AirlightTables* t = exact ? tables->exact.get() : tables->legendre.get();
    BRUME_ASSERT(t != nullptr, "airlight-resolve kernel: no tables for the block's phase mode");

    std::array<PointLightSample, BRUME_MAX_POINT_LIGHTS> ls{};
    const auto count = static_cast<std::size_t>(std::clamp(lights.count.x, 0, BRUME_MAX_POINT_LIGHTS));
    for (std::size_t k = 0; k < count; ++k)
      ls[k] = {math::DVec3(glm::vec3(lights.position[k])),
               {lights.intensity[k].x, lights.intensity[k].y, lights.intensity[k].z}};
    const std::array<float, 3> radiance =
        pixel_radiance_tabulated(px, m, std::span<const PointLightSample>(ls.data(), count), *t);
    for (int c = 0; c < 3; ++c) {
      const float transmittance = surface ? std::exp(-block.kt[c] * d_vp) : 0.0f;
      out.colors[0][static_cast<std::size_t>(c)] = transmittance * emission[c] + radiance[static_cast<std::size_t>(c)];
    }
    out.colors[0][3] = 1.0f;
  };
}

}  // namespace brume::airlight

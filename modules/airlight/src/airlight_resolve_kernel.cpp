// airlight-surface and airlight-resolve on the CPU: G-buffer decode and view ray in float as the GLSL does,
// the pixel's contributions by pixel_surface_airlight_tabulated / pixel_inscatter_tabulated.
#include "airlight_resolve_kernel.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/inscatter_cull.hpp"
#include "brume/base/assert.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/light_records.hpp"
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

// What both passes decode from their bindings: the pixel, the medium, the lights, the tables.
struct KernelPixel {
  PixelInput px;
  Medium medium;
  std::vector<PointLightSample> lights;  // every point light of the light buffer
  const AirlightTables* tables = nullptr;
  float d_vp = 0.0f;
  bool la_only = false;
  [[nodiscard]] std::span<const PointLightSample> light_span() const { return lights; }
};

// Which point lights the pixel's contribution sums: every one of the frame (the surfaces stage), or
// (the media stage, `inscatter`) those of the pixel's tile list whose in-scatter cull radius the view
// ray segment comes within, as airlight_resolve.frag walks them (inscatter_cull.hpp).
KernelPixel decode(const AirlightKernelTables& tables, const rhi::KernelBindings& b, const rhi::FragmentInput& in,
                   bool inscatter) {
  KernelPixel k;
  const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
  const render::LightBufferView lights(b);
  const auto block = b.uniform<AirlightPassBlock>(BRUME_UBO_PASS);
  const float u = in.varyings[0][0], v = in.varyings[0][1];

  const rhi::Float4 n4 = rhi::sample(b, BRUME_TEX_GBUFFER_NORMAL, u, v);
  const bool hit = n4[3] > 0.5f;
  const glm::vec3 eye(camera.camera_pos);
  const glm::vec3 dir = glm::normalize(world_from_depth(camera.inv_view_proj, u, v, 1.0f) - eye);
  if (hit) {
    const float depth = rhi::sample(b, BRUME_TEX_GBUFFER_DEPTH, u, v)[0];
    k.d_vp = glm::length(world_from_depth(camera.inv_view_proj, u, v, depth) - eye);
  }
  k.la_only = block.params.w > 0.5f;
  k.px.eye = math::DVec3(eye);
  k.px.view_dir = math::DVec3(dir);
  k.px.hit = hit;
  k.px.depth = k.d_vp;
  if (hit) {
    k.px.normal = math::DVec3(glm::normalize(glm::vec3(n4[0], n4[1], n4[2])));
    const rhi::Float4 kd = rhi::sample(b, BRUME_TEX_GBUFFER_ALBEDO, u, v);
    const rhi::Float4 ks_n = rhi::sample(b, BRUME_TEX_GBUFFER_SPECULAR, u, v);
    k.px.kd = {kd[0], kd[1], kd[2]};
    k.px.ks = {ks_n[0], ks_n[1], ks_n[2]};
    k.px.phong_n = ks_n[3];
  }
  k.medium.kt = {block.kt.x, block.kt.y, block.kt.z};
  k.medium.albedo = {block.albedo.x, block.albedo.y, block.albedo.z};
  const bool exact = block.params.y > 0.5f;
  k.medium.phase = {exact ? PhaseMode::kExact : PhaseMode::kLegendre, block.params.x, order_of(block)};
  k.tables = exact ? tables.exact.get() : tables.legendre.get();
  BRUME_ASSERT(k.tables != nullptr, "airlight kernel: no tables for the block's phase mode");
  // Points are the first records (light_records.hpp); spots and directionals carry no airlight here.
  const bool skip_shadowed = block.albedo.w < 0.5f;
  const bool every_light = !inscatter || block.cull.x < 0.0f;
  const glm::vec3 kt(block.kt), albedo(block.albedo);
  const float d_vp = hit ? k.d_vp : -1.0f;
  auto consider = [&](int i) {
    if (i >= lights.points()) return;  // a spot light: no analytic airlight
    const render::LightRecord r = lights.light(i);
    if (skip_shadowed && r.intensity_shadow.w >= 0.0f) return;  // a shadowed light: another module's
    const glm::vec3 s = glm::vec3(r.position_range) - eye;
    const glm::vec3 intensity(r.intensity_shadow);
    if (!every_light &&
        ray_segment_distance_m(s, dir, d_vp) > inscatter_cull_radius_m(intensity, glm::length(s), kt, albedo, block.cull.x))
      return;
    k.lights.push_back({math::DVec3(glm::vec3(r.position_range)), {intensity.x, intensity.y, intensity.z}});
  };
  if (every_light) {
    for (int i = 0; i < lights.points(); ++i) consider(i);
  } else {
    const render::LightGridView grid(b);
    const std::uint32_t tile = grid.tile(in.x, in.y);
    for (std::uint32_t j = 0; j < grid.count(tile); ++j) consider(grid.light(tile, j));
  }
  return k;
}

}  // namespace

rhi::CpuFragmentKernel airlight_surface_kernel(std::shared_ptr<const AirlightKernelTables> tables) {
  return [tables = std::move(tables)](const rhi::KernelBindings& b, const rhi::FragmentInput& in,
                                      rhi::FragmentOutput& out) {
    const KernelPixel k = decode(*tables, b, in, false);
    std::array<float, 3> add{};
    if (k.px.hit && !k.la_only) add = pixel_surface_airlight_tabulated(k.px, k.medium, k.light_span(), *k.tables);
    for (std::size_t c = 0; c < 3; ++c) out.colors[0][c] = add[c];
    out.colors[0][3] = 0.0f;  // added onto SceneColor: its alpha stays
  };
}

rhi::CpuFragmentKernel airlight_resolve_kernel(std::shared_ptr<const AirlightKernelTables> tables) {
  return [tables = std::move(tables)](const rhi::KernelBindings& b, const rhi::FragmentInput& in,
                                      rhi::FragmentOutput& out) {
    const KernelPixel k = decode(*tables, b, in, true);
    const float u = in.varyings[0][0], v = in.varyings[0][1];
    const rhi::Float4 scene = rhi::sample(b, BRUME_TEX_SCENE_COLOR, u, v);
    const std::array<float, 3> la = pixel_inscatter_tabulated(k.px, k.medium, k.light_span(), *k.tables);
    for (std::size_t c = 0; c < 3; ++c) {
      const auto kt = static_cast<float>(k.medium.kt[c]);
      // The sky is a surface at infinite distance: T = 0 where kt > 0.
      const float transmittance = k.px.hit ? std::exp(-kt * k.d_vp) : (kt == 0.0f ? 1.0f : 0.0f);
      out.colors[0][c] = (k.la_only ? 0.0f : transmittance * scene[c]) + la[c];
    }
    out.colors[0][3] = 1.0f;
  };
}

}  // namespace brume::airlight

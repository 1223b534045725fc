// Cull radii from the cutoffs, the light records of a frame, and the per-tile sphere test.
#include "brume/render/light_cull.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

#include "brume/base/assert.hpp"
#include "brume/render/render_error.hpp"
#include "brume/render/shadow_constants.h"

namespace brume::render {
namespace {

float max_channel(glm::vec3 v) { return std::max(v.x, std::max(v.y, v.z)); }

// Every plane and depth test is widened by this fraction of the distances involved (float rounding
// of the same formulas on GL and on the CPU stays far below it).
constexpr float kSlack = 1e-4f;

}  // namespace

Status validate(const LightCullDesc& d) {
  if (!(d.irradiance_cutoff_w_per_m2 > 0.0f) || !std::isfinite(d.irradiance_cutoff_w_per_m2))
    return make_error(RenderErrc::invalid_desc, "LightCullDesc.irradiance_cutoff_w_per_m2 = {}: must be finite and > 0",
                      d.irradiance_cutoff_w_per_m2);
  if (!(d.radiance_cutoff_w_per_m2_sr > 0.0f) || !std::isfinite(d.radiance_cutoff_w_per_m2_sr))
    return make_error(RenderErrc::invalid_desc, "LightCullDesc.radiance_cutoff_w_per_m2_sr = {}: must be finite and > 0",
                      d.radiance_cutoff_w_per_m2_sr);
  return {};
}

float surface_cull_radius_m(glm::vec3 intensity_w_per_sr, float range_m, float irradiance_cutoff) {
  const float r = std::sqrt(max_channel(intensity_w_per_sr) / irradiance_cutoff);
  return range_m > 0.0f ? std::min(r, range_m) : r;
}

float medium_cull_radius_m(glm::vec3 intensity_w_per_sr, float distance_to_eye_m, const scene::ParticipatingMedium& medium,
                           float radiance_cutoff) {
  const float g = std::abs(medium.g);
  const float p_max = (1.0f + g) / (4.0f * std::numbers::pi_v<float> * (1.0f - g) * (1.0f - g));
  float h = 0.0f;
  for (int c = 0; c < 3; ++c) {
    const float kt = medium.extinction_per_m[c];
    const float sigma_s = medium.albedo[c] * kt;
    const float bound_times_h =
        sigma_s * p_max * intensity_w_per_sr[c] * std::numbers::pi_v<float> * std::exp(-kt * distance_to_eye_m);
    h = std::max(h, bound_times_h / radiance_cutoff);
  }
  return h;
}

LightBufferData build_light_records(const FrameView& view, const LightRecordsDesc& desc) {
  LightBufferData out;
  const auto& pl = view.point_lights;
  const auto& sl = view.spot_lights;
  const auto& dl = view.directional_lights;
  out.records.reserve(pl.size() + sl.size() + dl.size());
  const float no_shadow = static_cast<float>(BRUME_LIGHT_NO_SHADOW);
  const auto surface_radius = [&](glm::vec3 intensity, float range) {
    return surface_cull_radius_m(intensity, range, desc.cutoffs.irradiance_cutoff_w_per_m2);
  };
  const auto cull_radius = [&](glm::vec3 position, glm::vec3 intensity, float range) {
    float r = surface_radius(intensity, range);
    if (desc.medium_glow) {
      const float dist = glm::length(position - desc.eye_m);
      r = std::max(r, medium_cull_radius_m(intensity, dist, desc.medium, desc.cutoffs.radiance_cutoff_w_per_m2_sr));
    }
    return r;
  };
  for (std::size_t i = 0; i < pl.size(); ++i) {
    LightRecord r{};
    r.position_range = glm::vec4(pl.position_m[i], pl.range_m[i]);
    r.direction_type = glm::vec4(0.0f, 0.0f, 0.0f, static_cast<float>(BRUME_LIGHT_POINT));
    r.intensity_shadow = glm::vec4(pl.intensity_w_per_sr[i], no_shadow);
    r.cone_cull = glm::vec4(-1.0f, -1.0f, surface_radius(pl.intensity_w_per_sr[i], pl.range_m[i]),
                            cull_radius(pl.position_m[i], pl.intensity_w_per_sr[i], pl.range_m[i]));
    out.records.push_back(r);
  }
  for (std::size_t i = 0; i < sl.size(); ++i) {
    LightRecord r{};
    r.position_range = glm::vec4(sl.position_m[i], sl.range_m[i]);
    r.direction_type = glm::vec4(sl.direction[i], static_cast<float>(BRUME_LIGHT_SPOT));
    r.intensity_shadow = glm::vec4(sl.intensity_w_per_sr[i], no_shadow);
    r.cone_cull = glm::vec4(sl.cos_outer[i], sl.cos_inner[i], surface_radius(sl.intensity_w_per_sr[i], sl.range_m[i]),
                            cull_radius(sl.position_m[i], sl.intensity_w_per_sr[i], sl.range_m[i]));
    out.records.push_back(r);
  }
  for (std::size_t i = 0; i < dl.size(); ++i) {
    LightRecord r{};
    r.position_range = glm::vec4(0.0f);
    r.direction_type = glm::vec4(dl.direction[i], static_cast<float>(BRUME_LIGHT_DIRECTIONAL));
    r.intensity_shadow = glm::vec4(dl.irradiance_w_per_m2[i], no_shadow);
    r.cone_cull = glm::vec4(0.0f, 0.0f, dl.angular_radius_rad[i], 0.0f);
    out.records.push_back(r);
  }
  const std::size_t first[3] = {0, pl.size(), pl.size() + sl.size()};
  const std::size_t count[3] = {pl.size(), sl.size(), dl.size()};
  for (std::size_t k = 0; k < desc.shadow_owners.size(); ++k) {
    const glm::ivec2 owner = desc.shadow_owners[k];
    const bool known = owner.x >= BRUME_SHADOW_POINT && owner.x <= BRUME_SHADOW_DIRECTIONAL && owner.y >= 0 &&
                       static_cast<std::size_t>(owner.y) < count[owner.x];
    BRUME_ASSERT(known, "LightRecordsDesc.shadow_owners names no light of the view");
    if (!known) continue;
    out.records[first[owner.x] + static_cast<std::size_t>(owner.y)].intensity_shadow.a = static_cast<float>(k);
  }
  out.header.counts = glm::ivec4(static_cast<int>(out.records.size()), static_cast<int>(pl.size()),
                                 static_cast<int>(sl.size()), static_cast<int>(dl.size()));
  return out;
}

LightCullBlock light_cull_block(const CameraView& camera, std::uint32_t local_lights, bool medium_glow) {
  LightCullBlock b{};
  b.view = camera.view;
  b.proj = glm::vec4(camera.proj[0][0], camera.proj[1][1], camera.near_m, camera.far_m);
  b.grid = glm::uvec4(light_tiles(camera.width), light_tiles(camera.height), BRUME_LIGHT_TILE_SIZE_PX, local_lights);
  b.viewport = glm::uvec4(camera.width, camera.height, medium_glow ? 1u : 0u, 0u);
  return b;
}

LightCullBlock surface_light_cull_block(const LightCullBlock& medium_block) {
  LightCullBlock b = medium_block;
  b.viewport.z = 0u;
  b.viewport.w = 1u;
  return b;
}

float view_depth_from_window(float window_depth, float near_m, float far_m) {
  const float z_ndc = 2.0f * window_depth - 1.0f;
  return 2.0f * far_m * near_m / ((far_m + near_m) - z_ndc * (far_m - near_m));
}

bool light_touches_tile(const LightCullBlock& block, const LightRecord& light, std::uint32_t tx, std::uint32_t ty,
                        float d_lo, float d_hi) {
  const glm::vec3 c = glm::vec3(block.view * glm::vec4(glm::vec3(light.position_range), 1.0f));
  const float radius = block.viewport.w != 0u ? light.cone_cull.z : light.cone_cull.w;
  const float r = radius + kSlack * (radius + glm::length(c));
  const float depth = -c.z;
  if (depth + r < d_lo * (1.0f - kSlack) || depth - r > d_hi * (1.0f + kSlack)) return false;
  const float w = static_cast<float>(block.viewport.x), h = static_cast<float>(block.viewport.y);
  const float t = static_cast<float>(block.grid.z);
  const float x0 = 2.0f * (static_cast<float>(tx) * t) / w - 1.0f;
  const float x1 = 2.0f * std::min(static_cast<float>(tx + 1u) * t, w) / w - 1.0f;
  const float y0 = 2.0f * (static_cast<float>(ty) * t) / h - 1.0f;
  const float y1 = 2.0f * std::min(static_cast<float>(ty + 1u) * t, h) / h - 1.0f;
  const float px = block.proj.x, py = block.proj.y;
  // Side planes through the eye: ndc_x >= x0 <=> P00 X + x0 Z >= 0 (Z < 0 in front), and so on;
  // a sphere meets a half-space when its centre is no further than r outside the plane.
  if (px * c.x + x0 * c.z < -r * std::sqrt(px * px + x0 * x0)) return false;
  if (-px * c.x - x1 * c.z < -r * std::sqrt(px * px + x1 * x1)) return false;
  if (py * c.y + y0 * c.z < -r * std::sqrt(py * py + y0 * y0)) return false;
  if (-py * c.y - y1 * c.z < -r * std::sqrt(py * py + y1 * y1)) return false;
  return true;
}

TileDepthRange tile_depth_range(const LightCullBlock& block, const rhi::KernelImage& depth, std::uint32_t tx,
                                std::uint32_t ty) {
  const std::uint32_t t = block.grid.z;
  const std::uint32_t x_end = std::min((tx + 1u) * t, block.viewport.x);
  const std::uint32_t y_end = std::min((ty + 1u) * t, block.viewport.y);
  float z_min = 1.0f, z_max = 0.0f;
  bool sky = false, drawn = false;
  for (std::uint32_t y = ty * t; y < y_end; ++y) {
    for (std::uint32_t x = tx * t; x < x_end; ++x) {
      const float z = depth.read<float>(x, y);
      if (z >= 1.0f) {
        sky = true;
        continue;
      }
      drawn = true;
      z_min = std::min(z_min, z);
      z_max = std::max(z_max, z);
    }
  }
  TileDepthRange r;
  const float n = block.proj.z, f = block.proj.w;
  if (block.viewport.z != 0u) {
    r.empty = false;
    r.d_lo = 0.0f;
    r.d_hi = sky ? f : view_depth_from_window(z_max, n, f);
  } else if (drawn) {
    r.empty = false;
    r.d_lo = view_depth_from_window(z_min, n, f);
    r.d_hi = view_depth_from_window(z_max, n, f);
  }
  return r;
}

std::uint32_t cull_tile(const LightCullBlock& block, std::span<const LightRecord> local_lights, std::uint32_t tx,
                        std::uint32_t ty, const TileDepthRange& range, std::span<std::uint32_t> out) {
  if (range.empty) return 0;
  std::uint32_t n = 0;
  for (std::size_t i = 0; i < local_lights.size(); ++i)
    if (light_touches_tile(block, local_lights[i], tx, ty, range.d_lo, range.d_hi)) out[n++] = static_cast<std::uint32_t>(i);
  return n;
}

}  // namespace brume::render

// Light culling per screen tile: the cutoffs, each light's cull radius, the GPU records, and the tile test.
//
// A point or spot light is listed for a tile when a sphere of its cull radius around it meets the
// tile's view frustum between the tile's nearest and farthest depth (clear air), or between the
// eye and the farthest depth (in a medium, where the light's glow lies along the whole view ray).
// The radius follows from a stated cutoff, so the light a tile leaves out is bounded:
//   surfaces: a light adds at most (I / d^2) (kd + ks) to a surface at distance d (cone, range
//     window, shadow and attenuation factors are all <= 1); listed wherever I / d^2 >=
//     irradiance_cutoff, so a pixel loses at most irradiance_cutoff * (kd + ks) per light left out.
//     range_m, when set, bounds the radius too (the range window is 0 beyond it).
//   media: see medium_cull_radius_m.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <span>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/light_records.hpp"
#include "brume/rhi/types.hpp"

namespace brume::render {

struct LightCullDesc {
  // W/m^2: below this irradiance a light is not listed for a surface. The default is a 30th of
  // the 8-bit sRGB step near black at exposure 1 (1 / (255 * 12.92) ~ 3e-4, before the tone
  // curve, which darkens further), so with kd + ks <= 1 a pixel needs 30 lights left out at the
  // cutoff before one output code can change.
  float irradiance_cutoff_w_per_m2 = 1e-5f;
  // W/(m^2 sr): below this bound on a light's in-scattered radiance along a view ray the light is
  // not listed for media (the same reasoning, radiance instead of irradiance).
  float radiance_cutoff_w_per_m2_sr = 1e-5f;
};

// Both cutoffs finite and > 0; the message names the field.
[[nodiscard]] Status validate(const LightCullDesc& d);

// sqrt(max channel of I / cutoff), then min(range) when range_m > 0.
[[nodiscard]] float surface_cull_radius_m(glm::vec3 intensity_w_per_sr, float range_m, float irradiance_cutoff);

// The in-scattered radiance of a view ray from a point light of intensity I in a homogeneous
// medium (scattering sigma_s = albedo * kt, phase p <= p_max, extinction kt), for a ray passing
// at distance h from the light, D the light's distance to the eye:
//   L = int sigma_s p I e^(-kt (s + r(s))) / r(s)^2 ds, r(s) >= h, s + r(s) >= D (triangle
//   inequality: eye -> ray point -> light is no shorter than eye -> light), so
//   L <= sigma_s p_max I e^(-kt D) int ds / (h^2 + s^2) = sigma_s p_max I pi e^(-kt D) / h
// over the infinite line, a bound for every segment of it. h_cut is that bound = radiance_cutoff,
// per channel, the largest over channels. p_max = (1 + |g|) / (4 pi (1 - |g|)^2) is the
// Henyey-Greenstein maximum and also bounds its truncated Legendre series (sum of (2k + 1)|g|^k / 4pi).
[[nodiscard]] float medium_cull_radius_m(glm::vec3 intensity_w_per_sr, float distance_to_eye_m,
                                         const scene::ParticipatingMedium& medium, float radiance_cutoff);

struct LightRecordsDesc {
  LightCullDesc cutoffs;
  glm::vec3 eye_m{0.0f};
  // Cull radii also cover the medium's glow (view.medium present and a media module runs).
  bool medium_glow = false;
  scene::ParticipatingMedium medium;
  // Per shadow index k, the light that owns map k: (BRUME_SHADOW_* type, index in its FrameView
  // column), as ShadowMaps::records_host[k].info.yx holds it (shadow_maps.hpp). Every other light
  // gets BRUME_LIGHT_NO_SHADOW, so a light whose map was not drawn is lit unshadowed.
  std::span<const glm::ivec2> shadow_owners;
};

// The light buffer's content: header then records (points, spots, directionals).
struct LightBufferData {
  LightBufferHeader header{};
  std::vector<LightRecord> records;
  [[nodiscard]] std::size_t local_lights() const {
    return static_cast<std::size_t>(header.counts.y) + static_cast<std::size_t>(header.counts.z);
  }
};
[[nodiscard]] LightBufferData build_light_records(const FrameView& view, const LightRecordsDesc& desc);

// The compute pipeline of `scene-light-cull` (light_cull.comp with light_cull_kernel()).
struct LightCullPipeline {
  rhi::ShaderHandle shader;
  rhi::PipelineHandle pipeline;
};

// std140 block of `scene-light-cull` (light_cull.comp).
struct LightCullBlock {
  glm::mat4 view;        // world -> view (the camera looks down -Z)
  glm::vec4 proj;        // x = P[0][0], y = P[1][1], z = near, w = far (metres)
  glm::uvec4 grid;       // tiles_x, tiles_y, tile_size_px, max_per_tile
  // width, height (pixels); z = 1: depth range starts at the eye (medium); w = 1: cull with the
  // surface radius (cone_cull.z) instead of the combined one (cone_cull.w).
  glm::uvec4 viewport;
};
static_assert(sizeof(LightCullBlock) == 112, "LightCullBlock must match std140 in light_cull.comp");

[[nodiscard]] LightCullBlock light_cull_block(const CameraView& camera, std::uint32_t local_lights, bool medium_glow);

// The block of the surfaces' list in a medium (`scene-light-cull-surfaces`): the surface radii
// against the tile's drawn depth range, as in clear air. Surfaces only need the light that reaches
// them, and attenuation in the medium only lowers it, so the surface cutoff still bounds what is dropped.
[[nodiscard]] LightCullBlock surface_light_cull_block(const LightCullBlock& medium_block);

// View depth (metres along -Z) of a window depth in [0, 1] under glm::perspective (GL's depth range).
[[nodiscard]] float view_depth_from_window(float window_depth, float near_m, float far_m);

// Does the light's cull sphere meet tile (tx, ty) between view depths d_lo and d_hi? Conservative:
// every sphere that meets the tile's frustum segment passes (plane tests, each widened by a
// relative 1e-4 so rounding on GL and CPU never drops a light the exact test keeps).
[[nodiscard]] bool light_touches_tile(const LightCullBlock& block, const LightRecord& light, std::uint32_t tx,
                                      std::uint32_t ty, float d_lo, float d_hi);

// The tile's depth range from the scene depth (window depth, rows from the bottom): clear air
// uses the drawn pixels' [min, max]; a medium [0, max] with sky pixels at the far plane. `empty`
// when clear air and the tile shows only sky.
struct TileDepthRange {
  float d_lo = 0.0f, d_hi = 0.0f;
  bool empty = true;
};
[[nodiscard]] TileDepthRange tile_depth_range(const LightCullBlock& block, const rhi::KernelImage& depth,
                                              std::uint32_t tx, std::uint32_t ty);

// One tile's list: ascending indices of the local lights (records [0, points + spots)) that touch it.
// Returns the count written to `out` (out.size() >= number of local lights).
std::uint32_t cull_tile(const LightCullBlock& block, std::span<const LightRecord> local_lights, std::uint32_t tx,
                        std::uint32_t ty, const TileDepthRange& range, std::span<std::uint32_t> out);

// light_cull.comp's CPU twin: one invocation per pixel of a 16 x 16 group, the group's first
// invocation culls its tile, so each tile's list has one writer (bit-identical for any thread count).
[[nodiscard]] rhi::CpuKernel light_cull_kernel();

}  // namespace brume::render

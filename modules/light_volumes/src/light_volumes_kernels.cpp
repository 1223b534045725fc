// The light-volume passes on the CPU: the vertex-id mesh, ±F per fragment and the compose, in the shaders' float arithmetic.
#include "light_volumes_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "brume/airlight/airlight_ray.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/base/assert.hpp"
#include "brume/light_volumes/light_volume_draw.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/uniform_blocks.hpp"
#include "brume/rhi/cpu_sampling.hpp"

namespace brume::light_volumes {
namespace {

glm::vec3 world_from_depth(const glm::mat4& inv_view_proj, float u, float v, float depth) {
  const glm::vec4 w = inv_view_proj * glm::vec4(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
  return glm::vec3(w) / w.w;
}

// lv_directional() of light_volume.frag.
float directional_f(const LightVolumeDrawBlock& blk, glm::vec3 eye, glm::vec3 dir, float t, float kt, float e0,
                    float phase) {
  const glm::vec3 travel(blk.light);
  const float s0 = glm::dot(eye - glm::vec3(blk.entry), travel);
  const float k = kt * (1.0f + glm::dot(dir, travel));
  const float kx = k * t;
  const float len = kx < 1e-2f ? t * (1.0f - kx * (0.5f - kx * (1.0f / 6.0f - kx * (1.0f / 24.0f))))
                               : (1.0f - std::exp(-kx)) / k;
  return kt * phase * e0 * std::exp(-kt * s0) * len;
}

float hg(float g, float mu) {
  const float d = 1.0f + g * g - 2.0f * g * mu;
  return (1.0f - g * g) * 0.0795774715459477f / (d * std::sqrt(d));
}

// lv_f() of light_volume.frag: F(t) along the ray, times albedo.
glm::vec3 inscatter_f(const LightVolumeKernelTable& table, const LightVolumeDrawBlock& blk, glm::vec3 eye, glm::vec3 dir,
                      float t) {
  const bool grey = blk.albedo.w > 0.5f;
  const int channels = grey ? 1 : 3;
  glm::vec3 f(0.0f);
  const float g = blk.kt.w;
  if (blk.light.w > 0.5f) {
    const float phase = hg(g, -glm::dot(glm::vec3(blk.light), dir));
    for (int c = 0; c < channels; ++c) f[c] = directional_f(blk, eye, dir, t, blk.kt[c], grey ? 1.0f : blk.intensity[c], phase);
  } else {
    BRUME_ASSERT(table.h_exact != nullptr, "light-volume kernel: no exact-HG table");
    const glm::vec3 s = glm::vec3(blk.light) - eye;
    const float dsv = std::max(glm::length(s), static_cast<float>(BRUME_AIRLIGHT_MIN_DISTANCE));
    const float gamma = std::acos(std::clamp(glm::dot(dir, s / dsv), -1.0f, 1.0f));
    const airlight::AirlightPhase phase{airlight::PhaseMode::kExact, g, 0};
    for (int c = 0; c < channels; ++c) {
      const airlight::AirlightRay ray{dsv, gamma, blk.kt[c], t, grey ? 1.0 : static_cast<double>(blk.intensity[c])};
      f[c] = t == 0.0f ? 0.0f : airlight::airlight_tabulated(ray, phase, *table.h_exact);
    }
  }
  return (grey ? f.x * glm::vec3(blk.intensity) : f) * glm::vec3(blk.albedo);
}

// lv_lit() of light_volume_march.frag: face_lit(face, p, ShadowReading::kMesh) in float.
bool march_lit(const LightVolumeDrawBlock& blk, const rhi::KernelImage& map, glm::vec3 p) {
  const glm::vec4 c = blk.view_proj * glm::vec4(p, 1.0f);
  const bool ortho = blk.grid.w != 0;
  if (!ortho && !(c.w > 0.0f)) return false;
  const auto r = static_cast<float>(blk.grid.x);
  const float z = c.z / c.w * 0.5f + 0.5f;
  if (ortho && z < 0.0f) return false;
  const float u = (c.x / c.w * 0.5f + 0.5f) * r - 0.5f, v = (c.y / c.w * 0.5f + 0.5f) * r - 0.5f;
  if (!(u >= 0.0f && u <= r - 1.0f && v >= 0.0f && v <= r - 1.0f)) return false;
  const int i = static_cast<int>(std::min(std::floor(u), r - 2.0f)), j = static_cast<int>(std::min(std::floor(v), r - 2.0f));
  const float fu = u - static_cast<float>(i), fv = v - static_cast<float>(j);
  const auto at = [&](int x, int y) { return rhi::texel_fetch(map, blk.tile.x + x, blk.tile.y + y, blk.tile.z)[0]; };
  const float d00 = at(i, j), d10 = at(i + 1, j), d01 = at(i, j + 1), d11 = at(i + 1, j + 1);
  const float surface = fu >= fv ? d00 + fu * (d10 - d00) + fv * (d11 - d10) : d00 + fv * (d01 - d00) + fu * (d11 - d01);
  return z <= surface;
}

}  // namespace

rhi::CpuVertexKernel light_volume_vertex_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::VertexInput& in, rhi::VertexOutput& out) {
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto blk = b.uniform<LightVolumeDrawBlock>(BRUME_UBO_PASS);
    if (blk.grid.z == 0) {
      // The face's eye or scene term: fullscreen.vert's triangle at window depth 0 (clamped), which
      // the depth test keeps everywhere.
      const float qx = static_cast<float>((in.vertex_id << 1) & 2u), qy = static_cast<float>(in.vertex_id & 2u);
      out.position = {qx * 2.0f - 1.0f, qy * 2.0f - 1.0f, -1.0f, 1.0f};
      out.varyings[0] = {camera.camera_pos.x, camera.camera_pos.y, camera.camera_pos.z, 1.0f};
      return;
    }
    const int id = static_cast<int>(in.vertex_id);
    const LightVolumeCorner c = blk.march.z > 0.5f ? light_volume_corner(id, blk.grid.z, blk.grid.w != 0, blk.intensity.w > 0.5f)
                                                   : light_volume_node(id, blk.grid.z, blk.grid.w != 0);
    glm::vec4 w;
    if (c.kind == CornerKind::apex) {
      w = blk.inv_view_proj * glm::vec4(0.0f, 0.0f, 1.0f, 0.0f);
    } else {
      const int tx = node_texel(c.i, blk.grid.x, blk.grid.y), ty = node_texel(c.j, blk.grid.x, blk.grid.y);
      float depth = 0.0f;
      if (c.kind == CornerKind::surface) {
        const rhi::KernelImage& map = b.texture(BRUME_TEX_MODULE_FIRST + 1);
        depth = rhi::texel_fetch(map, blk.tile.x + tx, blk.tile.y + ty, blk.tile.z)[0];
      }
      const float r = static_cast<float>(blk.grid.x);
      const float u = (static_cast<float>(tx) + 0.5f) / r, v = (static_cast<float>(ty) + 0.5f) / r;
      w = blk.inv_view_proj * glm::vec4(u * 2.0f - 1.0f, v * 2.0f - 1.0f, depth * 2.0f - 1.0f, 1.0f);
    }
    const glm::vec3 world = glm::vec3(w) / w.w;
    const glm::vec4 clip = camera.view_proj * glm::vec4(world, 1.0f);
    out.position = {clip.x, clip.y, pushed_clip_z(camera.view_proj, glm::vec3(camera.camera_pos), world), clip.w};
    out.varyings[0] = {world.x, world.y, world.z, 1.0f};
  };
}

rhi::CpuFragmentKernel light_volume_fragment_kernel(std::shared_ptr<const LightVolumeKernelTable> table) {
  return [table = std::move(table)](const rhi::KernelBindings& b, const rhi::FragmentInput& in,
                                    rhi::FragmentOutput& out) {
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto blk = b.uniform<LightVolumeDrawBlock>(BRUME_UBO_PASS);
    const auto px = static_cast<std::int32_t>(in.x), py = static_cast<std::int32_t>(in.y);
    const float u = in.x / camera.viewport.x, v = in.y / camera.viewport.y;
    const glm::vec3 eye(camera.camera_pos);
    const glm::vec3 dir = glm::normalize(world_from_depth(camera.inv_view_proj, u, v, 1.0f) - eye);
    const glm::vec3 world(in.varyings[0][0], in.varyings[0][1], in.varyings[0][2]);
    const bool eye_term = blk.grid.z == 0;
    const bool cone_term = eye_term && blk.grid.x == 0;
    const bool scene_term = eye_term && !cone_term && blk.march.w > 0.5f;
    const bool surface = rhi::texel_fetch(b.texture(BRUME_TEX_GBUFFER_NORMAL), px, py)[3] > 0.5f;
    float t = cone_term || scene_term ? std::numeric_limits<float>::infinity() : glm::length(world - eye);
    if (surface) {
      const float depth = rhi::texel_fetch(b.texture(BRUME_TEX_GBUFFER_DEPTH), px, py)[0];
      t = std::min(t, glm::length(world_from_depth(camera.inv_view_proj, u, v, depth) - eye));
    }
    float lo = 0.0f, hi = std::numeric_limits<float>::infinity();
    bool lit = true;
    if (blk.cone.w >= -1.0f) lit = spot_cone_interval(eye, dir, glm::vec3(blk.light), glm::vec3(blk.cone), blk.cone.w, lo, hi);
    if (blk.slab.y > 0.0f) {
      const float df = glm::dot(dir, glm::vec3(blk.forward));
      lit = df > 0.0f;
      lo = blk.slab.x / df;
      hi = blk.slab.y / df;
    }
    if (eye_term && !cone_term) {
      const rhi::KernelImage& map = b.texture(BRUME_TEX_MODULE_FIRST + 1);
      const auto fetch = [&](int x, int y) { return rhi::texel_fetch(map, blk.tile.x + x, blk.tile.y + y, blk.tile.z)[0]; };
      if (scene_term) {
        // Sky pixels cull no face: their rays leave every closed volume.
        lit = lit && surface &&
              point_inside_face(blk,
                                face_coordinates(blk.view_proj, blk.grid.x, blk.grid.w != 0,
                                                 eye + (t * (1.0f + kDepthTestPush)) * dir),
                                fetch);
      } else {
        lit = lit && eye_inside_face(blk, fetch);
        t = lo;
      }
    }
    t = std::clamp(t, lo, hi);
    glm::vec3 la(0.0f);
    if (lit) {
      la = inscatter_f(*table, blk, eye, dir, t);
      if (cone_term) la -= inscatter_f(*table, blk, eye, dir, lo);
    }
    if ((in.front_facing || eye_term) && !cone_term && !scene_term) la = -la;
    out.colors[0] = {la.x, la.y, la.z, 0.0f};
  };
}

rhi::CpuFragmentKernel light_volume_march_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto camera = b.uniform<render::CameraBlock>(BRUME_UBO_CAMERA);
    const auto blk = b.uniform<LightVolumeDrawBlock>(BRUME_UBO_PASS);
    const auto px = static_cast<std::int32_t>(in.x), py = static_cast<std::int32_t>(in.y);
    const float u = in.x / camera.viewport.x, v = in.y / camera.viewport.y;
    const glm::vec3 eye(camera.camera_pos);
    const glm::vec3 dir = glm::normalize(world_from_depth(camera.inv_view_proj, u, v, 1.0f) - eye);
    float t = blk.march.y;
    if (rhi::texel_fetch(b.texture(BRUME_TEX_GBUFFER_NORMAL), px, py)[3] > 0.5f) {
      const float depth = rhi::texel_fetch(b.texture(BRUME_TEX_GBUFFER_DEPTH), px, py)[0];
      t = std::min(t, glm::length(world_from_depth(camera.inv_view_proj, u, v, depth) - eye));
    }
    float lo = 0.0f, hi = blk.march.y;
    bool lit = true;
    if (blk.cone.w >= -1.0f) lit = spot_cone_interval(eye, dir, glm::vec3(blk.light), glm::vec3(blk.cone), blk.cone.w, lo, hi);
    if (blk.slab.y > 0.0f) {
      const float df = glm::dot(dir, glm::vec3(blk.forward));
      lit = df > 0.0f;
      lo = blk.slab.x / df;
      hi = blk.slab.y / df;
    }
    const float end = std::min(t, hi);
    const bool grey = blk.albedo.w > 0.5f;
    const int channels = grey ? 1 : 3;
    const bool directional = blk.light.w > 0.5f;
    const int n = static_cast<int>(blk.march.x);
    const glm::vec3 light(blk.light);
    glm::vec3 sum(0.0f);
    if (lit && end > lo) {
      const rhi::KernelImage& map = b.texture(BRUME_TEX_MODULE_FIRST + 1);
      const float dx = (end - lo) / static_cast<float>(n), g = blk.kt.w;
      for (int k = 0; k < n; ++k) {
        const float x = lo + (static_cast<float>(k) + 0.5f) * dx;
        const glm::vec3 p = eye + x * dir;
        if (!march_lit(blk, map, p)) continue;
        float mu = 0.0f, path = 0.0f, w = 1.0f;
        if (directional) {
          const float s = glm::dot(p - glm::vec3(blk.entry), light);
          if (s < 0.0f) continue;
          mu = -glm::dot(dir, light);
          path = s + x;
        } else {
          const glm::vec3 lp = p - light;
          const float d = glm::length(lp);
          mu = -glm::dot(lp, dir) / d;
          path = d + x;
          w = 1.0f / (d * d);
        }
        const float phase = hg(g, mu);
        for (int c = 0; c < channels; ++c) sum[c] += blk.kt[c] * phase * w * std::exp(-blk.kt[c] * path);
      }
      sum *= dx;
    }
    const glm::vec3 la = (grey ? sum.x * glm::vec3(blk.intensity) : sum * glm::vec3(blk.intensity)) * glm::vec3(blk.albedo);
    out.colors[0] = {la.x, la.y, la.z, 0.0f};
  };
}

rhi::CpuFragmentKernel light_volumes_compose_kernel() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const rhi::Float4 s = rhi::texel_fetch(b.texture(BRUME_TEX_MODULE_FIRST + 0), static_cast<std::int32_t>(in.x),
                                           static_cast<std::int32_t>(in.y));
    out.colors[0] = {s[0], s[1], s[2], 0.0f};
  };
}

}  // namespace brume::light_volumes

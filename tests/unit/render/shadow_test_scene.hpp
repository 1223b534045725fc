// Shadow test scene: a ground with floating and standing boxes, receivers on them, and the ray-cast agreement rule of the shadow tests.
#pragma once

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <vector>

#include "brume/graph/frame_graph.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shadow_maps.hpp"
#include "brume/render/shadow_passes.hpp"
#include "brume/scene/scene_data.hpp"
#include "shadow_frame_kit.hpp"
#include "shadow_sampling.hpp"

namespace brume::shadow_test {

// A unit cube [-0.5, 0.5]^3 with outward face normals (mesh 1) and a 24 m square ground at y = 0
// (mesh 0).
inline scene::Primitive ground_primitive() {
  scene::Primitive p;
  p.positions = {{-12, 0, -12}, {12, 0, -12}, {12, 0, 12}, {-12, 0, 12}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  return p;
}

inline scene::Primitive cube_primitive() {
  scene::Primitive p;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (const float s : {1.0f, -1.0f}) {
      const glm::vec3 n = axes[a] * s;
      const glm::vec3 u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
      const auto base = static_cast<std::uint32_t>(p.positions.size());
      for (const auto& [du, dv] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
        p.positions.push_back(0.5f * n + 0.5f * static_cast<float>(du) * u + 0.5f * static_cast<float>(dv) * v);
        p.normals.push_back(n);
      }
      if (s > 0)
        p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      else
        p.indices.insert(p.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
    }
  return p;
}

// Meshes: 0 the ground, 1 the cube, 2 the cube with an emissive material (a lamp's glowing body).
inline scene::SceneData scene_data() {
  scene::SceneData s;
  s.name = "shadow-test";
  s.meshes.push_back({"ground", {ground_primitive()}});
  s.meshes.push_back({"cube", {cube_primitive()}});
  scene::Material glow;
  glow.name = "glow";
  glow.emissive_factor = glm::vec3(2.0f, 1.5f, 1.0f);
  s.materials.push_back(glow);
  scene::Primitive lamp = cube_primitive();
  lamp.material = 0;
  s.meshes.push_back({"lamp", {lamp}});
  return s;
}

struct Box {
  glm::vec3 centre, size;
};
// A floating box (its shadow is detached: peter-panning shows as a wrong gap), a pillar standing
// on the ground (contact shadow), a low wide slab.
inline const std::vector<Box>& boxes() {
  static const std::vector<Box> b = {{{0.0f, 1.6f, 0.0f}, {2.0f, 1.0f, 2.0f}},
                                     {{3.5f, 1.25f, -2.5f}, {0.8f, 2.5f, 0.8f}},
                                     {{-3.5f, 0.3f, 2.0f}, {2.5f, 0.6f, 1.2f}}};
  return b;
}

inline render::CameraView camera(glm::vec3 eye, glm::vec3 target, std::uint32_t w = 160, std::uint32_t h = 90) {
  render::CameraView c;
  c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  c.vertical_fov_rad = 1.0f;
  c.width = w;
  c.height = h;
  c.near_m = 0.1f;
  c.far_m = 60.0f;
  c.proj = glm::perspective(c.vertical_fov_rad, static_cast<float>(w) / static_cast<float>(h), c.near_m, c.far_m);
  c.view_proj = c.proj * c.view;
  c.inv_view_proj = glm::inverse(c.view_proj);
  c.position_m = eye;
  return c;
}

// The scene's draws and a camera looking at it; no lights.
inline render::FrameView frame_view() {
  render::FrameView v;
  v.camera = camera({-6.0f, 7.0f, 11.0f}, {0.0f, 0.5f, 0.0f});
  v.draws.mesh.push_back(0);
  v.draws.world.push_back(glm::mat4(1.0f));
  for (const Box& b : boxes()) {
    v.draws.mesh.push_back(1);
    v.draws.world.push_back(glm::scale(glm::translate(glm::mat4(1.0f), b.centre), b.size));
  }
  return v;
}

inline scene::LightShadow shadow_on(std::uint32_t res) { return {true, res}; }

inline void add_point(render::FrameView& v, glm::vec3 p, std::uint32_t res, float range = 0.0f) {
  v.point_lights.position_m.push_back(p);
  v.point_lights.intensity_w_per_sr.push_back(glm::vec3(10.0f));
  v.point_lights.range_m.push_back(range);
  v.point_lights.shadow.push_back(shadow_on(res));
}

inline void add_spot(render::FrameView& v, glm::vec3 p, glm::vec3 dir, float outer_rad, std::uint32_t res) {
  v.spot_lights.position_m.push_back(p);
  v.spot_lights.direction.push_back(glm::normalize(dir));
  v.spot_lights.intensity_w_per_sr.push_back(glm::vec3(10.0f));
  v.spot_lights.range_m.push_back(0.0f);
  v.spot_lights.cos_inner.push_back(std::cos(0.5f * outer_rad));
  v.spot_lights.cos_outer.push_back(std::cos(outer_rad));
  v.spot_lights.shadow.push_back(shadow_on(res));
}

inline void add_directional(render::FrameView& v, glm::vec3 dir, std::uint32_t res) {
  v.directional_lights.direction.push_back(glm::normalize(dir));
  v.directional_lights.irradiance_w_per_m2.push_back(glm::vec3(3.0f));
  v.directional_lights.angular_radius_rad.push_back(0.0f);
  v.directional_lights.shadow.push_back(shadow_on(res));
}

// try_render_shadows for tests: a failure ends the test case with the error's message.
inline ShadowFrame render_shadows(rhi::Device& device, jobs::JobSystem* jobs, const render::GpuScene& gpu,
                                  const render::FrameView& view, bool read = true, render::ShadowBias bias = {}) {
  auto f = try_render_shadows(device, jobs, gpu, view, read, bias);
  INFO((f.ok() ? std::string() : f.error().message));
  REQUIRE(f.ok());
  return std::move(*f);
}

// Receivers: points on the ground and on the boxes' tops and sides, with their normals.
struct Receiver {
  glm::vec3 p, n;
};
inline std::vector<Receiver> receivers(float step = 0.125f, float half = 7.0f) {
  std::vector<Receiver> out;
  for (float z = -half; z <= half; z += step)
    for (float x = -half; x <= half; x += step) {
      bool inside = false;
      for (const Box& b : boxes())
        inside |= std::abs(x - b.centre.x) <= 0.5f * b.size.x + 1e-3f && std::abs(z - b.centre.z) <= 0.5f * b.size.z + 1e-3f &&
                  b.centre.y - 0.5f * b.size.y < 1e-3f;
      if (!inside) out.push_back({{x, 0.0f, z}, {0, 1, 0}});
    }
  for (const Box& b : boxes()) {
    const glm::vec3 h = 0.5f * b.size;
    for (float u = -h.x + 0.05f; u < h.x; u += step)
      for (float w = -h.z + 0.05f; w < h.z; w += step) out.push_back({b.centre + glm::vec3(u, h.y, w), {0, 1, 0}});
    for (float u = -h.x + 0.05f; u < h.x; u += step)
      for (float y = -h.y + 0.05f; y < h.y; y += step) {
        out.push_back({b.centre + glm::vec3(u, y, h.z), {0, 0, 1}});
        out.push_back({b.centre + glm::vec3(u, y, -h.z), {0, 0, -1}});
      }
  }
  return out;
}

// The receivers a light's map must get right: facing the light (not grazing), beyond the near
// plane, and for a single-map spot light inside its cone (outside it the light is zero).
inline bool eligible(const render::ShadowRecord& r, const Receiver& x) {
  const glm::vec3 to_light = r.info.y == BRUME_SHADOW_DIRECTIONAL ? glm::vec3(r.light) : glm::normalize(glm::vec3(r.light) - x.p);
  if (glm::dot(to_light, x.n) <= 0.05f) return false;
  if (r.info.y != BRUME_SHADOW_DIRECTIONAL && glm::length(glm::vec3(r.light) - x.p) < 1.5f * r.bias.z) return false;
  if (r.info.y == BRUME_SHADOW_SPOT && r.info.z == 1) {
    const glm::vec4 c = r.view_proj[0] * glm::vec4(x.p, 1.0f);
    if (c.w <= 0.0f || std::abs(c.x) > c.w || std::abs(c.y) > c.w) return false;
  }
  return true;
}

// render::shadow_visibility (the C++ twin of the GLSL lookup) at every receiver.
inline std::vector<float> cpu_visibility(ShadowFrame& f, int shadow_index, const std::vector<Receiver>& rs) {
  const rhi::KernelImage img = image_of(f);
  const rhi::SamplerDesc s = compare_sampler();
  std::vector<float> out;
  for (const Receiver& x : rs)
    out.push_back(render::shadow_visibility(std::span<const render::ShadowRecord>(f.records), img, s, shadow_index, x.p, x.n));
  return out;
}

// Map visibility (> 1/2 counts as lit) against the ray cast at every eligible receiver. A
// mismatch is excused only within `band_texels` texels of a shadow edge: where the ray cast
// changes within that distance (in the map's texels at the receiver) on the receiver's surface.
struct Agreement {
  std::size_t samples = 0, mismatches = 0, outside_band = 0, shadowed = 0;
};
inline Agreement agreement(const ShadowFrame& f, const RayCaster& rc, int shadow_index, const std::vector<Receiver>& rs,
                           const std::vector<float>& visibility, float band_texels) {
  Agreement a;
  const render::ShadowRecord& r = f.records[static_cast<std::size_t>(shadow_index)];
  for (std::size_t i = 0; i < rs.size(); ++i) {
    const Receiver& x = rs[i];
    if (!eligible(r, x)) continue;
    const bool truth = rc.lit(r, glm::dvec3(x.p) + 1e-4 * glm::dvec3(x.n));
    ++a.samples;
    a.shadowed += truth ? 0 : 1;
    if ((visibility[i] > 0.5f) == truth) continue;
    ++a.mismatches;
    // World size of one texel at x (the finest cascade holding it for directional lights).
    float texel = r.texel_m.x;
    if (r.info.y == BRUME_SHADOW_DIRECTIONAL) {
      for (int c = r.info.z - 1; c >= 0; --c) {
        const glm::vec4 clip = r.view_proj[c] * glm::vec4(x.p, 1.0f);
        if (std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w) texel = r.texel_m[c];
      }
    } else {
      const int face = r.info.z == BRUME_SHADOW_CUBE_FACES ? render::shadow_cube_face(x.p - glm::vec3(r.light)) : 0;
      texel *= (r.view_proj[face] * glm::vec4(x.p, 1.0f)).w;
    }
    const float rho = band_texels * texel;
    const glm::vec3 t = glm::normalize(glm::cross(x.n, std::abs(x.n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
    const glm::vec3 b = glm::cross(x.n, t);
    bool edge = false;
    for (int k = 0; k < 16 && !edge; ++k) {
      const float ang = 6.2831853f * static_cast<float>(k) / 16.0f;
      for (const float frac : {0.5f, 1.0f}) {
        const glm::vec3 q = x.p + frac * rho * (std::cos(ang) * t + std::sin(ang) * b);
        edge |= rc.lit(r, glm::dvec3(q) + 1e-4 * glm::dvec3(x.n)) != truth;
      }
    }
    if (!edge) ++a.outside_band;
  }
  return a;
}

}  // namespace brume::shadow_test

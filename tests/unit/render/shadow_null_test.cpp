// Shadow passes on the null device: maps rasterised on the CPU against ray casting the same meshes, culling, determinism.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <string_view>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "shadow_test_scene.hpp"

using namespace brume;
using namespace brume::shadow_test;

namespace {

struct NullRig {
  jobs::JobSystem jobs;
  std::unique_ptr<rhi::Device> device;
  scene::SceneData data = scene_data();
  render::GpuScene gpu;
  explicit NullRig(std::uint32_t workers) : jobs({.worker_threads = workers}) {
    device = rhi::create_null_device({.jobs = workers == 0 ? nullptr : &jobs, .record_trace = false});
    REQUIRE(gpu.upload(*device, data).ok());
  }
  ~NullRig() { gpu.release(*device); }
};

bool ran(const ShadowFrame& f, std::string_view name) {
  return std::find(f.passes_run.begin(), f.passes_run.end(), name) != f.passes_run.end();
}

}  // namespace

TEST_CASE("a frame without shadowed lights adds no shadow pass and publishes no ShadowMaps", "[null][shadow]") {
  NullRig rig(0);
  render::FrameView v = frame_view();
  add_point(v, {0, 5, 0}, 256);
  v.point_lights.shadow[0].enabled = false;  // a light, but casting nothing
  const ShadowFrame f = render_shadows(*rig.device, nullptr, rig.gpu, v);
  CHECK_FALSE(f.published);
  CHECK(f.passes_run.empty());
  CHECK(render::shadow_indices(v) == std::vector<int>{-1});
}

TEST_CASE("shadow passes whose maps nobody reads are culled", "[null][shadow]") {
  NullRig rig(0);
  render::FrameView v = frame_view();
  add_point(v, {0, 5, 0}, 128);
  add_directional(v, {0.3f, -1.0f, 0.2f}, 128);
  const ShadowFrame unread = render_shadows(*rig.device, nullptr, rig.gpu, v, false);
  CHECK(unread.published);
  CHECK(unread.passes_run.empty());
  const ShadowFrame read = render_shadows(*rig.device, nullptr, rig.gpu, v, true);
  CHECK(ran(read, "scene-shadow-point"));
  CHECK(ran(read, "scene-shadow-directional"));
  CHECK_FALSE(ran(read, "scene-shadow-spot"));  // no shadowed spot light: no pass
}

TEST_CASE("shadow indices follow FrameView order (points, spots, directionals) over the lights that cast",
          "[null][shadow]") {
  render::FrameView v = frame_view();
  add_point(v, {0, 5, 0}, 128);
  add_point(v, {2, 5, 0}, 128);
  v.point_lights.shadow[0].enabled = false;
  add_spot(v, {0, 6, 0}, {0, -1, 0}, 0.6f, 256);
  add_directional(v, {0, -1, 0}, 512);
  CHECK(render::shadow_indices(v) == std::vector<int>{-1, 0, 1, 2});
  const render::ShadowLayout l = render::layout_shadows(v, render::WorldBounds{}, {});
  REQUIRE(l.records.size() == 3);
  // Layers of 512 texels (the largest map): the 512 cascades take one layer each (0-3), the 256
  // spot face one tile of a 2x2 layer (4), the six 128 point faces tiles 0-5 of a 4x4 layer (5).
  CHECK(l.size == 512);
  CHECK(l.layers == BRUME_SHADOW_CASCADES + 2);
  CHECK(l.records[0].info == glm::ivec4(1, BRUME_SHADOW_POINT, 6, 0));  // light 1 of its column, tiles 0-5
  CHECK(l.records[1].info == glm::ivec4(0, BRUME_SHADOW_SPOT, 1, 0));
  CHECK(l.records[2].info == glm::ivec4(0, BRUME_SHADOW_DIRECTIONAL, BRUME_SHADOW_CASCADES, 0));
  CHECK(l.records[0].extent == glm::vec4(128.0f, 0.25f, 1.0f / 512.0f, 5.0f));
  CHECK(l.records[1].extent == glm::vec4(256.0f, 0.5f, 1.0f / 512.0f, 4.0f));
  CHECK(l.records[2].extent == glm::vec4(512.0f, 1.0f, 1.0f / 512.0f, 0.0f));
  // Point face 5 is the second tile of the 4x4 grid's second row: texels (128, 128) of layer 5.
  const render::ShadowTile t = render::shadow_tile(l.records[0], 5);
  CHECK(t.layer == 5);
  CHECK(t.origin_texel == glm::uvec2(128, 128));
  CHECK(t.origin_uv == glm::vec2(0.25f, 0.25f));
  CHECK(render::shadow_tile(l.records[2], 3).layer == 3);
  CHECK(render::shadow_tile(l.records[2], 3).origin_texel == glm::uvec2(0, 0));
}

TEST_CASE("null-device shadow maps agree with ray casting the same meshes, except near shadow edges", "[null][shadow]") {
  // Per light type: the map's visibility (PCF through the C++ twin of the GLSL lookup) at ground
  // and box receivers against a ray cast to the light. Mismatches are allowed only within 3
  // texels of a shadow edge (PCF reaches 1.5 texels, the receiver offsets about 1.5 more); elsewhere there are none.
  NullRig rig(2);
  const RayCaster rc(rig.data, frame_view());
  struct Case {
    const char* name;
    render::FrameView view;
  };
  std::vector<Case> cases;
  cases.push_back({"point", frame_view()});
  add_point(cases.back().view, {1.0f, 5.0f, 1.5f}, 512);
  cases.push_back({"spot", frame_view()});
  add_spot(cases.back().view, {-2.0f, 6.0f, 3.0f}, {0.25f, -1.0f, -0.4f}, 0.8f, 512);
  cases.push_back({"wide spot (cube)", frame_view()});
  add_spot(cases.back().view, {0.5f, 4.0f, -0.5f}, {0.0f, -1.0f, 0.0f}, 1.3f, 256);
  cases.push_back({"directional", frame_view()});
  add_directional(cases.back().view, {0.45f, -1.0f, -0.3f}, 1024);
  for (Case& c : cases) {
    ShadowFrame f = render_shadows(*rig.device, &rig.jobs, rig.gpu, c.view);
    REQUIRE(f.records.size() == 1);
    const std::vector<Receiver> rs = receivers();
    const Agreement a = agreement(f, rc, 0, rs, cpu_visibility(f, 0, rs), 3.0f);
    INFO(c.name << ": " << a.samples << " receivers, " << a.shadowed << " in shadow by ray cast, " << a.mismatches
                << " mismatches (" << 100.0 * static_cast<double>(a.mismatches) / static_cast<double>(a.samples)
                << "%), " << a.outside_band << " outside the edge band");
    CHECK(a.samples > 5000);
    CHECK(a.shadowed > 200);  // the boxes do cast shadows onto the receivers
    CHECK(a.outside_band == 0);
    CHECK(static_cast<double>(a.mismatches) < 0.03 * static_cast<double>(a.samples));
    WARN(c.name << ": " << a.mismatches << " of " << a.samples << " receivers differ from the ray cast, all within 3 texels of an edge");
  }
}

TEST_CASE("null-device shadow maps are bit-identical on every run and for 0, 1, 2 and 4 worker threads", "[null][shadow]") {
  render::FrameView v = frame_view();
  add_point(v, {1.0f, 5.0f, 1.5f}, 128);
  add_spot(v, {-2.0f, 6.0f, 3.0f}, {0.25f, -1.0f, -0.4f}, 0.8f, 256);
  add_directional(v, {0.45f, -1.0f, -0.3f}, 256);
  std::vector<float> serial;
  {
    NullRig rig(0);
    serial = render_shadows(*rig.device, nullptr, rig.gpu, v).depth;
    CHECK(render_shadows(*rig.device, nullptr, rig.gpu, v).depth == serial);
  }
  REQUIRE(!serial.empty());
  for (const std::uint32_t workers : {1u, 2u, 4u}) {
    NullRig rig(workers);
    const ShadowFrame f = render_shadows(*rig.device, &rig.jobs, rig.gpu, v);
    INFO("workers " << workers);
    CHECK(std::memcmp(f.depth.data(), serial.data(), serial.size() * sizeof(float)) == 0);
  }
}

TEST_CASE("a map texel holds the window depth of the nearest caster along its light ray", "[null][shadow]") {
  // Directional light straight down: the ortho depth of each texel is linear in height. Texels
  // over open ground hold the ground's depth, texels over the floating box its top face's.
  NullRig rig(0);
  render::FrameView v = frame_view();
  add_directional(v, {0.0f, -1.0f, 0.0f}, 256);
  ShadowFrame f = render_shadows(*rig.device, nullptr, rig.gpu, v);
  REQUIRE(f.records.size() == 1);
  const render::ShadowRecord& r = f.records[0];
  const auto depth_at = [&](glm::vec3 p, int cascade) {
    const glm::vec4 c = r.view_proj[cascade] * glm::vec4(p, 1.0f);
    const render::ShadowTile tile = render::shadow_tile(r, cascade);
    const glm::vec2 uv = tile.origin_uv + (glm::vec2(c) / c.w * 0.5f + 0.5f) * r.extent.y;
    const auto x = static_cast<std::uint32_t>(uv.x * static_cast<float>(f.size));
    const auto y = static_cast<std::uint32_t>(uv.y * static_cast<float>(f.size));
    const std::uint32_t layer = tile.layer;
    return std::pair{f.depth[(std::size_t{layer} * f.size + y) * f.size + x], c.z / c.w * 0.5f + 0.5f};
  };
  for (int cascade = 0; cascade < r.info.z; ++cascade) {
    for (const glm::vec3 p : {glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.5f, 0.0f, 4.5f)}) {  // open ground
      const glm::vec4 c = r.view_proj[cascade] * glm::vec4(p, 1.0f);
      if (std::abs(c.x) > 0.9f * c.w || std::abs(c.y) > 0.9f * c.w) continue;
      const auto [stored, expected] = depth_at(p, cascade);
      CAPTURE(cascade, p.x, p.z);
      CHECK(stored == Approx(expected).margin(1e-5));
    }
    const glm::vec3 top(0.1f, boxes()[0].centre.y + 0.5f * boxes()[0].size.y, 0.1f);
    const glm::vec4 c = r.view_proj[cascade] * glm::vec4(top, 1.0f);
    if (std::abs(c.x) > 0.9f * c.w || std::abs(c.y) > 0.9f * c.w) continue;
    const auto [stored, expected] = depth_at({0.1f, 0.0f, 0.1f}, cascade);  // the texel over the box
    CAPTURE(cascade);
    CHECK(stored == Approx(c.z / c.w * 0.5f + 0.5f).margin(1e-5));
    CHECK(stored < expected);  // nearer the light than the ground below
  }
}

TEST_CASE("more shadow layers than the device allows is an error naming the counts", "[null][shadow]") {
  rhi::Capabilities caps;
  caps.max_array_layers = 8;
  auto device = rhi::create_null_device({.capabilities = caps, .record_trace = false});
  scene::SceneData data = scene_data();
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, data).ok());
  render::FrameView v = frame_view();
  add_point(v, {0, 5, 0}, 128);
  add_point(v, {2, 5, 0}, 128);  // 12 layers
  auto f = try_render_shadows(*device, nullptr, gpu, v);
  REQUIRE_FALSE(f.ok());
  CHECK(f.error().message.find("2 shadowed lights need 12 array layers, the device allows 8") != std::string::npos);
  gpu.release(*device);
}

TEST_CASE("a frame with shadowed lights and nothing to draw: maps at the far plane, every receiver lit", "[null][shadow]") {
  NullRig rig(0);
  render::FrameView v = frame_view();
  v.draws.mesh.clear();
  v.draws.world.clear();
  add_point(v, {0, 5, 0}, 64);
  add_spot(v, {0, 5, 0}, {0, -1, 0}, 1.5707963f, 64);  // a hemisphere: the cube path
  add_directional(v, {0, -1, 0}, 64);
  ShadowFrame f = render_shadows(*rig.device, nullptr, rig.gpu, v);
  REQUIRE(f.records.size() == 3);
  CHECK(f.records[1].info.z == BRUME_SHADOW_CUBE_FACES);
  CHECK(std::all_of(f.depth.begin(), f.depth.end(), [](float d) { return d == 1.0f; }));
  for (int k = 0; k < 3; ++k)
    for (const Receiver& x : receivers(1.0f))
      CHECK(render::shadow_visibility(std::span<const render::ShadowRecord>(f.records), image_of(f), compare_sampler(), k,
                                      x.p, x.n) == 1.0f);
  // And a shadow index of -1 is always lit.
  CHECK(render::shadow_visibility(std::span<const render::ShadowRecord>(f.records), image_of(f), compare_sampler(), -1,
                                  {0, 0, 0}, {0, 1, 0}) == 1.0f);
}

TEST_CASE("maps of different resolutions share the array as tiles and each still agrees with ray casting",
          "[null][shadow]") {
  // One frame, four lights at four resolutions: the 1024 cascades fill layers, the 512 spot face,
  // the six 256 point faces and the six 128 wide-spot faces are tiles of shared layers. Each map
  // must agree with the ray cast as when it is alone (same band, same bound).
  NullRig rig(2);
  const RayCaster rc(rig.data, frame_view());
  render::FrameView v = frame_view();
  add_point(v, {1.0f, 5.0f, 1.5f}, 256);
  add_spot(v, {-2.0f, 6.0f, 3.0f}, {0.25f, -1.0f, -0.4f}, 0.8f, 512);
  add_spot(v, {0.5f, 4.0f, -0.5f}, {0.0f, -1.0f, 0.0f}, 1.3f, 128);
  add_directional(v, {0.45f, -1.0f, -0.3f}, 1024);
  ShadowFrame f = render_shadows(*rig.device, &rig.jobs, rig.gpu, v);
  REQUIRE(f.records.size() == 4);
  CHECK(f.size == 1024);
  CHECK(f.layers == BRUME_SHADOW_CASCADES + 3);  // 4 cascade layers, then one layer each for 512, 256, 128
  const std::vector<Receiver> rs = receivers();
  for (int k = 0; k < 4; ++k) {
    const Agreement a = agreement(f, rc, k, rs, cpu_visibility(f, k, rs), 3.0f);
    INFO("shadow " << k << ": " << a.samples << " receivers, " << a.mismatches << " mismatches, " << a.outside_band
                   << " outside the edge band");
    CHECK(a.samples > 5000);
    CHECK(a.shadowed > 200);
    CHECK(a.outside_band == 0);
    CHECK(static_cast<double>(a.mismatches) < 0.03 * static_cast<double>(a.samples));
  }
}

TEST_CASE("every covered texel's depth rebuilds a point on a caster's surface along the texel's light ray",
          "[null][shadow]") {
  // What light volumes read: texel + depth + the face's matrix give a world point; for every
  // texel a caster covered, that point lies on the ground (y = 0) or on a box's surface, and on
  // the ray from the light through the texel centre (perspective) or along the light (ortho).
  NullRig rig(0);
  render::FrameView v = frame_view();
  add_point(v, {1.0f, 5.0f, 1.5f}, 128);
  add_directional(v, {0.45f, -1.0f, -0.3f}, 256);
  ShadowFrame f = render_shadows(*rig.device, nullptr, rig.gpu, v);
  REQUIRE(f.records.size() == 2);
  const auto on_surface = [](glm::vec3 p, float tol) {
    if (std::abs(p.y) <= tol && std::abs(p.x) <= 12.0f + tol && std::abs(p.z) <= 12.0f + tol) return true;
    for (const Box& b : boxes()) {
      const glm::vec3 d = glm::abs(p - b.centre) - 0.5f * b.size;
      if (std::max({d.x, d.y, d.z}) <= tol && std::max({d.x, d.y, d.z}) >= -tol) return true;
    }
    return false;
  };
  std::size_t covered = 0, off = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < f.records.size(); ++k) {
    const render::ShadowRecord& r = f.records[k];
    const auto res = static_cast<std::uint32_t>(r.extent.x);
    for (int face = 0; face < r.info.z; ++face) {
      const render::ShadowTile tile = render::shadow_tile(r, face);
      for (std::uint32_t y = 0; y < res; y += 3)
        for (std::uint32_t x = 0; x < res; x += 3) {
          const std::size_t i = (std::size_t{tile.layer} * f.size + tile.origin_texel.y + y) * f.size + tile.origin_texel.x + x;
          const float d = f.depth[i];
          if (d >= 1.0f) continue;
          ++covered;
          const glm::vec3 p = render::shadow_texel_world(r, face, {x, y}, d);
          // A texel spans a little of the surface: tolerance a texel's world size at p.
          const float texel = r.info.y == BRUME_SHADOW_DIRECTIONAL ? r.texel_m[face] : r.texel_m.x * glm::length(p - glm::vec3(r.light));
          if (!on_surface(p, 2.0f * texel)) ++off;
          // Back through the matrix: the same texel centre.
          const glm::vec4 c = r.view_proj[face] * glm::vec4(p, 1.0f);
          const glm::vec2 t = (glm::vec2(c) / c.w * 0.5f + 0.5f) * static_cast<float>(res) - 0.5f;
          worst = std::max(worst, static_cast<double>(glm::length(t - glm::vec2(x, y))));
        }
    }
  }
  INFO(covered << " covered texels sampled, " << off << " off every surface, worst texel round trip " << worst);
  CHECK(covered > 2000);
  CHECK(off == 0);
  CHECK(worst < 1e-2);
}

TEST_CASE("a resolution cap lowers every larger map to it and rejects values that are no shadow resolution",
          "[null][shadow]") {
  render::FrameView v = frame_view();
  add_point(v, {0, 5, 0}, 2048);
  add_directional(v, {0, -1, 0}, 256);
  const render::ShadowLayout l = render::layout_shadows(v, render::WorldBounds{}, {}, 512);
  CHECK(l.size == 512);
  CHECK(l.records[0].extent.x == 512.0f);
  CHECK(l.records[1].extent.x == 256.0f);  // below the cap: unchanged
  NullRig rig(0);
  auto passes = render::ShadowPasses::create(*rig.device, rig.gpu);
  REQUIRE(passes.ok());
  CHECK((*passes)->set_max_resolution(1024).ok());
  CHECK((*passes)->max_resolution() == 1024);
  for (const std::uint32_t bad : {0u, 32u, 1000u, 8192u}) {
    const Status s = (*passes)->set_max_resolution(bad);
    CAPTURE(bad);
    REQUIRE_FALSE(s.ok());
    CHECK(s.error().message.find("ShadowPasses::set_max_resolution.shadow.resolution") != std::string::npos);
  }
  CHECK((*passes)->max_resolution() == 1024);  // unchanged by a rejected value
}

TEST_CASE("an emissive body around a point light casts no shadow of that light; the boxes still do", "[null][shadow]") {
  // A lamp: the light at the centre of a 0.3 m emissive cube (mesh 2). Were the cube a caster,
  // every receiver would be in its shadow; as the light's own body it is not drawn into the map.
  NullRig rig(0);
  render::FrameView v = frame_view();
  const glm::vec3 lamp(1.0f, 5.0f, 1.5f);
  v.draws.mesh.push_back(2);
  v.draws.world.push_back(glm::scale(glm::translate(glm::mat4(1.0f), lamp), glm::vec3(0.3f)));
  add_point(v, lamp, 256);
  ShadowFrame f = render_shadows(*rig.device, nullptr, rig.gpu, v);
  const RayCaster rc(rig.data, v);  // shadow rays skip emitters, as the passes do
  const std::vector<Receiver> rs = receivers();
  const Agreement a = agreement(f, rc, 0, rs, cpu_visibility(f, 0, rs), 3.0f);
  INFO(a.samples << " receivers, " << a.shadowed << " shadowed, " << a.mismatches << " mismatches");
  CHECK(a.samples > 5000);
  CHECK(a.shadowed > 200);                                            // the boxes' shadows
  CHECK(static_cast<double>(a.shadowed) < 0.5 * static_cast<double>(a.samples));  // not the lamp's
  CHECK(a.outside_band == 0);
}

TEST_CASE("shadow culling follows a mesh replaced between frames (an animated surface's new bounds)", "[null][shadow]") {
  // The cube mesh's draws sit inside the ground's 7 m half-extent; the replacement moves every
  // cube vertex 50 m up, so the scene's bounds must reach y = 50 + the tallest box's top.
  NullRig rig(0);
  auto passes = render::ShadowPasses::create(*rig.device, rig.gpu);
  REQUIRE(passes.ok());
  const render::FrameView v = frame_view();
  const render::WorldBounds before = (*passes)->scene_bounds(v);
  REQUIRE_FALSE(before.empty());
  CHECK(before.max.y < 20.0f);

  scene::MeshData lifted = rig.data.meshes[1];
  for (glm::vec3& p : lifted.primitives[0].positions) p.y += 50.0f;
  REQUIRE(rig.gpu.replace_mesh(*rig.device, 1, lifted).ok());
  const render::WorldBounds after = (*passes)->scene_bounds(v);
  // Each box draw scales the cube by its size: its top is centre + size * (the cube's top + 50).
  float expected_top = before.max.y;
  for (const Box& b : boxes()) expected_top = std::max(expected_top, b.centre.y + b.size.y * (0.5f + 50.0f));
  CHECK(after.max.y == Approx(expected_top).epsilon(1e-5));
  CHECK(after.min.y == Approx(before.min.y));  // the ground still bounds it below
}

// The renderer on the null device: which passes a frame has, and that its command trace does not
// depend on the thread count (the null backend's determinism, through the whole frame graph).
#include <catch2/catch.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume;

namespace {

struct NullFrame {
  std::vector<std::string> passes;
  std::uint64_t trace_hash = 0;
};

NullFrame render_pavilion(std::uint32_t threads, bool fog, bool airlight_enabled) {
  jobs::JobSystem jobs({.worker_threads = threads});
  auto device = rhi::create_null_device({.jobs = &jobs});
  scene::SceneData s = scene::build_pavilion(1);
  if (!fog) s.media.clear();
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  // Small tables: this test is about the frame's structure, not the tables' accuracy.
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = 96, .height = 54});
  REQUIRE(renderer.ok());
  REQUIRE((*renderer)->add_module(std::make_unique<airlight::AirlightModule>(
                                      airlight::AirlightModuleDesc{.h_size_a = 16, .h_size_b = 16, .j_size_a = 8,
                                                                   .j_size_b = 8, .j_layers = 3}))
              .ok());
  (*renderer)->set_module_enabled("airlight", airlight_enabled);
  render::FrameView view;
  NullFrame out;
  device->clear_trace();
  for (std::uint64_t f = 0; f < 3; ++f) {
    REQUIRE(render::update_world_transforms(registry).ok());
    REQUIRE(render::extract_frame(registry, {inst->camera, 96, 54, f, 0.0}, view).ok());
    REQUIRE((*renderer)->render(registry, view).ok());
  }
  for (std::uint32_t i : (*renderer)->graph().execution_order())
    out.passes.emplace_back((*renderer)->graph().pass(i).name);
  out.trace_hash = device->trace_hash();
  (void)gpu;
  return out;
}

}  // namespace

TEST_CASE("A fogged frame composes the core lighting, airlight's surface and media passes, tone map; clear air lights the G-buffer only", "[null]") {
  // The pavilion's lantern casts a shadow: its cube map is drawn after the G-buffer in both cases.
  CHECK(render_pavilion(1, true, true).passes ==
        std::vector<std::string>{"scene-gbuffer", "scene-shadow-point", "scene-light-upload", "scene-light-cull",
                                 "scene-light-cull-surfaces", "scene-lighting", "airlight-surface", "airlight-resolve",
                                 "scene-tonemap"});
  const std::vector<std::string> clear_air{"scene-gbuffer", "scene-shadow-point", "scene-light-upload", "scene-light-cull",
                                           "scene-lighting", "scene-tonemap"};
  CHECK(render_pavilion(1, false, true).passes == clear_air);
  CHECK(render_pavilion(1, true, false).passes == clear_air);
}

TEST_CASE("Three frames of the pavilion give the same null trace for 0, 1 and 2 worker threads", "[null]") {
  const auto serial = render_pavilion(0, true, true).trace_hash;
  CHECK(render_pavilion(1, true, true).trace_hash == serial);
  CHECK(render_pavilion(2, true, true).trace_hash == serial);
  // The trace sees the scene: without fog the frame records other passes and another hash.
  CHECK(render_pavilion(2, false, true).trace_hash != serial);
}

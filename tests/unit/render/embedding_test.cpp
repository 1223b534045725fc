// What a host engine relies on beyond one renderer on Brume's own threads: two renderers in one
// process share no state (each one's frames equal the same frames rendered alone), a host
// scheduler's threads give the image Brume's own threads give, and Brume's log reaches the host's sink.
#include <catch2/catch.hpp>

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/base/log.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/cathedral.hpp"
#include "brume/scene/pavilion.hpp"
#include "toy_host.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 64, kH = 36;

// One embedded renderer: its scene, registry and GPU copy, on a device and job system it borrows.
struct Embedded {
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  render::FrameView view;
  std::uint64_t frame = 0;

  Embedded(rhi::Device& device, jobs::JobSystem& jobs, scene::SceneData s) : scene(std::move(s)) {
    REQUIRE(gpu.upload(device, scene).ok());
    auto i = render::spawn_scene(scene, registry);
    REQUIRE(i.ok());
    inst = *i;
    auto r = render::Renderer::create(device, jobs, gpu, {.width = kW, .height = kH, .max_shadow_resolution = 64});
    REQUIRE(r.ok());
    renderer = std::move(*r);
    // Small tables: these tests are about isolation, not the tables' accuracy.
    REQUIRE(renderer
                ->add_module(std::make_unique<airlight::AirlightModule>(airlight::AirlightModuleDesc{
                    .h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3}))
                .ok());
  }

  std::vector<std::uint8_t> render_frame() {
    REQUIRE(render::update_world_transforms(registry).ok());
    REQUIRE(render::extract_frame(registry, {inst.camera, kW, kH, frame, 0.1 * static_cast<double>(frame)}, view).ok());
    const Status st = renderer->render(registry, view);
    INFO((st.ok() ? std::string() : st.error().message));
    REQUIRE(st.ok());
    ++frame;
    auto px = renderer->read_output_rgba8();
    REQUIRE(px.ok());
    return *px;
  }
};

std::vector<std::vector<std::uint8_t>> frames_alone(scene::SceneData s, int n) {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = nullptr, .record_trace = false});
  Embedded e(*device, jobs, std::move(s));
  std::vector<std::vector<std::uint8_t>> out;
  for (int i = 0; i < n; ++i) out.push_back(e.render_frame());
  return out;
}

}  // namespace

TEST_CASE("two renderers on one device and job system, frames interleaved, each give the frames they give alone", "[null]") {
  const auto pavilion_alone = frames_alone(scene::build_pavilion(1), 3);
  const auto cathedral_alone = frames_alone(scene::build_cathedral(1), 3);
  REQUIRE(pavilion_alone[0] != cathedral_alone[0]);  // the comparison can tell the two apart

  jobs::JobSystem jobs({.worker_threads = 2});
  auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
  Embedded pavilion(*device, jobs, scene::build_pavilion(1));
  Embedded cathedral(*device, jobs, scene::build_cathedral(1));
  for (std::size_t i = 0; i < 3; ++i) {
    INFO("frame " << i);
    CHECK(cathedral.render_frame() == cathedral_alone[i]);
    CHECK(pavilion.render_frame() == pavilion_alone[i]);
  }
  // One renderer turning a module off leaves the other's frames alone.
  pavilion.renderer->set_module_enabled("airlight", false);
  CHECK(pavilion.render_frame() != pavilion_alone[2]);
  CHECK(cathedral.renderer->module_enabled("airlight"));
}

TEST_CASE("a host scheduler with 1 and 4 threads renders the fogged pavilion bit-identically to Brume's own threads", "[null]") {
  const auto own = frames_alone(scene::build_pavilion(1), 2);
  for (const std::uint32_t threads : {1u, 4u}) {
    INFO("host threads " << threads);
    test::ToyHost host(threads);
    jobs::JobSystem jobs(host);
    auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
    Embedded e(*device, jobs, scene::build_pavilion(1));
    CHECK(e.render_frame() == own[0]);
    CHECK(e.render_frame() == own[1]);
    // With one host thread the waiting caller runs every chunk itself (parallel_for lends work to
    // thread_count() - 1 helpers); with more, the frame's jobs go through the host's queue.
    if (threads > 1) CHECK(host.scheduled.load() > 0);
  }
}

TEST_CASE("Brume's log goes to the host's sink while it is installed, and back to the previous one after", "[null]") {
  std::mutex m;
  std::vector<std::string> lines;
  LogSink previous = set_log_sink([&](LogLevel, std::string_view msg) {
    std::lock_guard lk(m);
    lines.emplace_back(msg);
  });
  const LogLevel level = log_level();
  set_log_level(LogLevel::info);
  {
    jobs::JobSystem jobs({.worker_threads = 1});
    auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
    Embedded e(*device, jobs, scene::build_pavilion(1));  // the airlight module logs its table build
    (void)e.render_frame();
  }
  set_log_level(level);
  const LogSink mine = set_log_sink(previous);
  CHECK(static_cast<bool>(mine));
  bool tables = false;
  for (const std::string& l : lines) tables = tables || l.find("airlight") != std::string::npos;
  CHECK(tables);
}

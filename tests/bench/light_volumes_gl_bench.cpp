// light_volumes/gl/...: the whole cathedral frame on GL (llvmpipe here) at 320x180 with and without the light volumes.
//
// The cathedral (its sun, four cascades, and its spot light, each shadowed) through the Renderer
// with the airlight and LightVolumesModule, exact HG at g = 0.5. `light_volumes/gl/cathedral/320x180/step:S`
// times the frame with the module at mesh step S; `light_volumes/gl/cathedral_off/320x180` the same
// frame with the module disabled (the baseline in the same process): the difference is the
// module's marginal cost. Counter `lv_gpu_ms`: the two light-volume passes' own timer-query time
// (read two frames late), averaged over the iterations.
#include <benchmark/benchmark.h>

#include <memory>

#include "brume/airlight/airlight_module.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/light_volumes/light_volumes_module.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/scene/cathedral.hpp"
#include "brume/scene/participating_medium.hpp"
#include "gl_bench_device.hpp"

namespace {

using namespace brume;

struct CathedralWorld {
  bench::GlBenchDevice gl;
  std::unique_ptr<jobs::JobSystem> jobs;
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  light_volumes::LightVolumesModule* lv = nullptr;
  render::FrameView view;
  std::uint64_t frame = 0;
  std::string error;

  static CathedralWorld* get() {
    static CathedralWorld* w = nullptr;
    if (w == nullptr) {
      w = new CathedralWorld();  // lives for the process: a GL context must outlive every benchmark
      w->init();
    }
    return w;
  }

  void init() {
    jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    auto g = bench::create_gl_bench_device();
    if (!g) {
      error = g.error().message;
      return;
    }
    gl = std::move(g).value();
    scene = scene::build_cathedral(1);
    if (auto s = gpu.upload(*gl.device, scene); !s) {
      error = s.error().message;
      return;
    }
    auto i = render::spawn_scene(scene, registry);
    if (!i) {
      error = i.error().message;
      return;
    }
    inst = *i;
    for (const ecs::Entity e : inst.media) {
      auto& m = registry.get<scene::ParticipatingMedium>(e);
      m.phase_mode = scene::PhaseMode::exact;
      m.g = 0.5f;
    }
    auto r = render::Renderer::create(*gl.device, *jobs, gpu, {.width = 320, .height = 180});
    if (!r) {
      error = r.error().message;
      return;
    }
    renderer = std::move(*r);
    if (auto s = renderer->add_module(std::make_unique<airlight::AirlightModule>()); !s) error = s.error().message;
    auto m = std::make_unique<light_volumes::LightVolumesModule>();
    lv = m.get();
    if (auto s = renderer->add_module(std::move(m)); !s) error = s.error().message;
    (void)render::update_world_transforms(registry);
  }

  void render_once() {
    (void)render::extract_frame(registry, {inst.camera, 320, 180, frame++, 0.0}, view);
    if (auto s = renderer->render(registry, view); !s) error = s.error().message;
    gl.device->finish();
  }
};

void run(benchmark::State& state, bool enabled) {
  CathedralWorld* w = CathedralWorld::get();
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  (void)w->lv->set_parameter("light-volumes.enabled", enabled ? "true" : "false");
  (void)w->lv->set_parameter("light-volumes.mesh_step", std::to_string(enabled ? state.range(0) : 0));
  for (int i = 0; i < 3; ++i) w->render_once();  // tables, shader compile, timer latency
  double sum = 0.0;
  int n = 0;
  for (auto _ : state) {
    w->render_once();
    if (const auto ms = bench::prefixed_gpu_ms(*w->renderer, "light-volumes", 2)) {
      sum += *ms;
      ++n;
    }
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  state.counters["lv_gpu_ms"] = n ? sum / n : -1.0;
}

void gl_on(benchmark::State& s) { run(s, true); }
void gl_off(benchmark::State& s) { run(s, false); }

}  // namespace

BENCHMARK(gl_off)->Name("light_volumes/gl/cathedral_off/320x180")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(gl_on)->Name("light_volumes/gl/cathedral/320x180")->ArgName("step")->Arg(1)->Arg(4)->Arg(8)
    ->Unit(benchmark::kMillisecond)->Iterations(3);

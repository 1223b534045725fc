// airlight/gl/...: the analytic airlight pass against the ray-marching reference on GL (llvmpipe
// here), 320x180, the pavilion's 4 lanterns, same process and same view, so the ratio is fair.
// 1024 samples is the count whose error matches the analytic path's (airlight/cpu/raymarch: mean
// 5.4e-6 against the analytic 1.3e-5; modules/airlight/README.md); 64 is shown for scale.
//
// Each iteration renders one frame and waits for the GPU (finish); the reported counter
// `airlight_gpu_ms` is the pass's own timer-query time, averaged over the iterations.
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>
#include <memory>

#include "brume/airlight/airlight_module.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/pavilion.hpp"
#include "gl_bench_device.hpp"

namespace {

using namespace brume;

struct GlWorld {
  bench::GlBenchDevice gl;
  rhi::Device* device = nullptr;
  std::unique_ptr<jobs::JobSystem> jobs;
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  airlight::AirlightModule* airlight = nullptr;
  render::FrameView view;
  std::uint64_t frame = 0;
  std::string error;

  static GlWorld* get() {
    static GlWorld* w = [] {
      auto* g = new GlWorld();  // lives for the process: the GL context must outlive every benchmark
      g->init();
      return g;
    }();
    return w;
  }

  void init() {
    auto g = bench::create_gl_bench_device();
    if (!g) {
      error = g.error().message;
      return;
    }
    gl = std::move(g).value();
    device = gl.device.get();
    jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    scene = scene::build_pavilion(1);
    if (auto s = gpu.upload(*device, scene); !s) error = s.error().message;
    auto i = render::spawn_scene(scene, registry);
    inst = *i;
    auto r = render::Renderer::create(*device, *jobs, gpu, {.width = 320, .height = 180, .exposure = 8.0f});
    renderer = std::move(r).value();
    auto m = std::make_unique<airlight::AirlightModule>();
    airlight = m.get();
    if (auto s = renderer->add_module(std::move(m)); !s) error = s.error().message;
    // A view inside the pavilion with all four lanterns in front of the camera.
    const scene::CameraPath path = scene::pavilion_camera_path();
    const auto sample = scene::CameraPathSampler(path).sample(path.start_time_s());
    auto& tr = registry.get<scene::Transform>(inst.camera);
    tr.translation_m = glm::vec3(sample.position_m);
    tr.rotation = glm::quat(sample.orientation);
  }

  // Renders one frame and waits for it; returns the GPU ms of the airlight passes of an earlier frame
  // (airlight-surface and airlight-resolve or airlight-raymarch: the module's whole cost).
  double render_once() {
    (void)render::update_world_transforms(registry);
    (void)render::extract_frame(registry, {inst.camera, 320, 180, frame, 0.0}, view);
    if (auto s = renderer->render(registry, view); !s) error = s.error().message;
    device->finish();
    ++frame;
    return bench::prefixed_gpu_ms(*renderer, "airlight-", 2).value_or(-1.0);
  }
};

void run(benchmark::State& state, airlight::AirlightMethod method) {
  GlWorld* w = GlWorld::get();
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  w->airlight->set_method(method, static_cast<int>(state.range(0)));
  w->airlight->set_airlight_only(state.range(1) != 0);
  for (int i = 0; i < 3; ++i) w->render_once();  // pipeline switch, shader compile, timer latency
  double gpu_sum = 0.0;
  int gpu_n = 0;
  for (auto _ : state) {
    const double g = w->render_once();
    if (g >= 0.0) {
      gpu_sum += g;
      ++gpu_n;
    }
  }
  state.counters["airlight_gpu_ms"] = gpu_n ? gpu_sum / gpu_n : -1.0;
}

void analytic(benchmark::State& s) { run(s, airlight::AirlightMethod::analytic); }
void raymarch(benchmark::State& s) { run(s, airlight::AirlightMethod::raymarch); }

}  // namespace

// Args: {ray-march samples, airlight only}. Airlight only (1) drops the surface term, which both
// passes compute the same way, so that variant compares La alone.
BENCHMARK(analytic)->Name("airlight/gl/analytic/320x180/4lights")->ArgNames({"samples", "la_only"})
    ->Args({0, 0})->Args({0, 1})->Unit(benchmark::kMillisecond)->Iterations(8)->UseRealTime();
BENCHMARK(raymarch)->Name("airlight/gl/raymarch/320x180/4lights")->ArgNames({"samples", "la_only"})
    ->Args({64, 0})->Args({1024, 0})->Args({1024, 1})->Unit(benchmark::kMillisecond)->Iterations(4)->UseRealTime();

// sslpv/gl/...: the SSLPV module on GL (llvmpipe here) in the translucent scene's first frame at
// 320x180, with a 32^3 grid and 32 propagation steps (the paper's GTX 580 figure for that grid:
// 2.88 ms). The baseline in the same process is the same frame with sslpv.enabled off
// (`sslpv/gl/frame/off`), so the ratio of the frame times says what the module adds. Counters:
// sslpv_gpu_ms (all sslpv-* passes' timer queries), propagate_gpu_ms (sslpv-propagate alone: 32
// gather dispatches plus the copy into the 3-D textures), averaged over the iterations.
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <string>

#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/translucent_scene.hpp"
#include "brume/sslpv/sslpv_module.hpp"
#include "gl_bench_device.hpp"

namespace {

using namespace brume;

struct SslpvGlWorld {
  bench::GlBenchDevice gl;
  std::unique_ptr<jobs::JobSystem> jobs;
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  sslpv::SslpvModule* module = nullptr;
  render::FrameView view;
  std::uint64_t frame = 0;
  std::string error;

  static SslpvGlWorld* get() {
    static SslpvGlWorld* w = [] {
      auto* g = new SslpvGlWorld();  // lives for the process: the GL context must outlive every benchmark
      g->init();
      return g;
    }();
    return w;
  }

  void init() {
    auto d = bench::create_gl_bench_device();
    if (!d) {
      error = d.error().message;
      return;
    }
    gl = std::move(d).value();
    jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    scene = scene::build_translucent();
    if (auto s = gpu.upload(*gl.device, scene); !s) error = s.error().message;
    auto inst_r = render::spawn_scene(scene, registry);
    if (!inst_r) {
      error = inst_r.error().message;
      return;
    }
    inst = *inst_r;
    auto r = render::Renderer::create(*gl.device, *jobs, gpu, {.width = 320, .height = 180});
    if (!r) {
      error = r.error().message;
      return;
    }
    renderer = std::move(r).value();
    auto m = std::make_unique<sslpv::SslpvModule>();
    module = m.get();
    for (const char* p : {"sslpv.steps=32", "sslpv.resolution=32"}) {
      const std::string kv(p);
      const auto eq = kv.find('=');
      if (auto s = module->set_parameter(kv.substr(0, eq), kv.substr(eq + 1)); !s) error = s.error().message;
    }
    if (auto s = renderer->add_module(std::move(m)); !s) error = s.error().message;
    const scene::CameraPath path = scene::translucent_camera_path();
    const auto sample = scene::CameraPathSampler(path).sample(path.start_time_s());
    auto& tr = registry.get<scene::Transform>(inst.camera);
    tr.translation_m = glm::vec3(sample.position_m);
    tr.rotation = glm::quat(sample.orientation);
  }

  void render_once() {
    (void)render::update_world_transforms(registry);
    (void)render::extract_frame(registry, {inst.camera, 320, 180, frame, 0.0}, view);
    if (auto s = renderer->render(registry, view); !s) error = s.error().message;
    gl.device->finish();
    ++frame;
  }
};

void run(benchmark::State& state, bool on) {
  SslpvGlWorld* w = SslpvGlWorld::get();
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  (void)w->module->set_parameter("sslpv.enabled", on ? "true" : "false");
  for (int i = 0; i < 3; ++i) w->render_once();  // the switch, timer latency
  double all = 0.0, prop = 0.0;
  int n = 0;
  for (auto _ : state) {
    w->render_once();
    const auto a = bench::prefixed_gpu_ms(*w->renderer, "sslpv-", 4);
    const auto p = bench::prefixed_gpu_ms(*w->renderer, "sslpv-propagate", 1);
    if (a && p) {
      all += *a;
      prop += *p;
      ++n;
    }
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  if (on && n > 0) {
    state.counters["sslpv_gpu_ms"] = all / n;
    state.counters["propagate_gpu_ms"] = prop / n;
  }
}

void BM_sslpv_gl_frame_off(benchmark::State& state) { run(state, false); }
void BM_sslpv_gl_frame_on(benchmark::State& state) { run(state, true); }

}  // namespace

BENCHMARK(BM_sslpv_gl_frame_off)->Name("sslpv/gl/frame/off")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_sslpv_gl_frame_on)->Name("sslpv/gl/frame/32^3/32steps")->Unit(benchmark::kMillisecond)->MinTime(2.0);

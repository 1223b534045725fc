// light_volumes/gl/...: the whole cathedral frame on GL (llvmpipe here) with the light volumes, with the ray march, and without either.
//
// The cathedral (its sun, four cascades, and its spot light, each shadowed) through the Renderer
// with the airlight and LightVolumesModule, exact HG at g = 0.5. Each timed frame is one
// Renderer::render + finish; every configuration has its baseline in the same process, the same
// frame with the module disabled (`..._off/...`): the difference is the module's marginal cost.
//   light_volumes/gl/cathedral/WxH/step:S           the light volumes at mesh step S (0: auto)
//   light_volumes/gl/shadow_res/R/step:S            the same at 320x180 with every shadow map capped at R^2
//   light_volumes/gl/indexed/cathedral/320x180/step:S/indexed:I  the mesh through its index buffer (1) or
//       one vertex per triangle corner (0), interleaved, auto step twice
//   light_volumes/gl/depth_test/cathedral/320x180/step:S/depth_test:D  the faces depth-tested with one
//       scene term each (1) or every face fragment shaded (0), interleaved, auto step twice
//   light_volumes/gl/raymarch/cathedral/320x180/samples:N   light-volumes-raymarch, N samples per face
//   light_volumes/gl/raymarch_matched/cathedral/320x180[/step:1]  the march at the smallest N whose mean
//       relative error against a 4096-sample double march is at most that of the light volumes at the
//       auto mesh step [at step 1] (found by brume-light-volumes-match, below)
// Counters: `lv_gpu_ms`, the module's two passes' timer-query time (read two frames late), and
// `draw_gpu_ms`, the accumulate / raymarch pass alone, averaged over the iterations; `lv_draws`, the
// pass's draws in the last frame (faces left after culling, eye terms, unshadowed spot cones).
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <string>
#include <tuple>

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

// `matched_samples` of docs/light_volumes/matched_samples_step0.json and _step1.json, the output of
// `brume-light-volumes-match --mesh-step S` (the cathedral at 320x180, g = 0.5): the light volumes'
// mean error against the 4096-sample double march is 8.3e-2 at the auto step (the 2048^2 sun
// cascades at step 16, the 1024^2 spot at step 8: the coarse mesh's error) and 3.8e-4 at step 1.
constexpr int kMatchedSamplesAuto = 17;
constexpr int kMatchedSamplesStep1 = 2048;

struct Gl {
  bench::GlBenchDevice gl;
  std::unique_ptr<jobs::JobSystem> jobs;
  std::string error;

  static Gl* get() {
    static Gl* g = nullptr;
    if (g == nullptr) {
      g = new Gl();  // lives for the process: a GL context must outlive every benchmark
      g->jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
      auto d = bench::create_gl_bench_device();
      if (d) g->gl = std::move(d).value();
      else g->error = d.error().message;
    }
    return g;
  }
};

struct CathedralWorld {
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  light_volumes::LightVolumesModule* lv = nullptr;
  render::FrameView view;
  std::uint32_t width = 0, height = 0;
  std::uint64_t frame = 0;
  std::string error;

  // One world per frame size, shadow-map cap and draw kind (indexed or not), for the process.
  static CathedralWorld* get(std::uint32_t width, std::uint32_t height, std::uint32_t max_shadow, bool indexed,
                             bool depth_test) {
    static std::map<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, bool, bool>, std::unique_ptr<CathedralWorld>>
        worlds;
    auto& w = worlds[{width, height, max_shadow, indexed, depth_test}];
    if (w == nullptr) {
      w = std::make_unique<CathedralWorld>();
      w->init(width, height, max_shadow, indexed, depth_test);
    }
    return w.get();
  }

  void init(std::uint32_t w, std::uint32_t h, std::uint32_t max_shadow, bool indexed, bool depth_test) {
    width = w;
    height = h;
    Gl* g = Gl::get();
    if (!g->error.empty()) {
      error = g->error;
      return;
    }
    scene = scene::build_cathedral(1);
    if (auto s = gpu.upload(*g->gl.device, scene); !s) {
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
    auto r = render::Renderer::create(*g->gl.device, *g->jobs, gpu,
                                      {.width = w, .height = h, .max_shadow_resolution = max_shadow});
    if (!r) {
      error = r.error().message;
      return;
    }
    renderer = std::move(*r);
    if (auto s = renderer->add_module(std::make_unique<airlight::AirlightModule>()); !s) error = s.error().message;
    light_volumes::LightVolumesModuleDesc desc;
    desc.indexed_draw = indexed;
    desc.depth_test = depth_test;
    auto m = std::make_unique<light_volumes::LightVolumesModule>(desc);
    lv = m.get();
    if (auto s = renderer->add_module(std::move(m)); !s) error = s.error().message;
    (void)render::update_world_transforms(registry);
  }

  void render_once() {
    (void)render::extract_frame(registry, {inst.camera, width, height, frame++, 0.0}, view);
    if (auto s = renderer->render(registry, view); !s) error = s.error().message;
    Gl::get()->gl.device->finish();
  }
};

struct Config {
  std::uint32_t width = 320, height = 180, max_shadow = 4096;
  bool enabled = true;
  const char* method = "light_volumes";
  int mesh_step = 0;
  int samples = 64;
  bool indexed = true;
  bool depth_test = true;
};

void run(benchmark::State& state, const Config& c) {
  CathedralWorld* w = CathedralWorld::get(c.width, c.height, c.max_shadow, c.indexed, c.depth_test);
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  for (const auto& [name, value] :
       {std::pair<const char*, std::string>{"light-volumes.enabled", c.enabled ? "true" : "false"},
        {"light-volumes.method", c.method},
        {"light-volumes.mesh_step", std::to_string(c.mesh_step)},
        {"light-volumes.march_samples", std::to_string(c.samples)}})
    if (auto s = w->lv->set_parameter(name, value); !s) {
      state.SkipWithError(s.error().message.c_str());
      return;
    }
  for (int i = 0; i < 3; ++i) w->render_once();  // tables, shader compile, timer latency
  double sum = 0.0, draw = 0.0;
  int n = 0, draws = 0;
  const std::string draw_pass =
      std::string(c.method) == "raymarch" ? "light-volumes-raymarch" : "light-volumes-accumulate";
  for (auto _ : state) {
    w->render_once();
    const auto ms = bench::prefixed_gpu_ms(*w->renderer, "light-volumes", 2);
    const auto dms = bench::prefixed_gpu_ms(*w->renderer, draw_pass, 1);
    const auto* lv = w->renderer->graph().blackboard().find<light_volumes::LightVolumesInscatter>();
    draws = lv != nullptr ? lv->faces : 0;
    if (ms && dms) {
      sum += *ms;
      draw += *dms;
      ++n;
    }
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  state.counters["lv_gpu_ms"] = n ? sum / n : -1.0;
  state.counters["draw_gpu_ms"] = n ? draw / n : -1.0;
  state.counters["lv_draws"] = draws;
}

void off(benchmark::State& s) {
  run(s, {.width = static_cast<std::uint32_t>(s.range(0)), .height = static_cast<std::uint32_t>(s.range(1)), .enabled = false});
}
void on(benchmark::State& s) {
  run(s, {.width = static_cast<std::uint32_t>(s.range(0)), .height = static_cast<std::uint32_t>(s.range(1)),
          .mesh_step = static_cast<int>(s.range(2))});
}
void shadow_off(benchmark::State& s) { run(s, {.max_shadow = static_cast<std::uint32_t>(s.range(0)), .enabled = false}); }
void shadow_on(benchmark::State& s) {
  run(s, {.max_shadow = static_cast<std::uint32_t>(s.range(0)), .mesh_step = static_cast<int>(s.range(1))});
}
void march(benchmark::State& s) { run(s, {.method = "raymarch", .samples = static_cast<int>(s.range(0))}); }
void march_matched(benchmark::State& s) {
  run(s, {.method = "raymarch", .samples = s.range(0) == 1 ? kMatchedSamplesStep1 : kMatchedSamplesAuto});
}
void light_volumes_320(benchmark::State& s) { run(s, {.mesh_step = static_cast<int>(s.range(0))}); }
void off_320(benchmark::State& s) { run(s, {.enabled = false}); }
// The same frame, the same triangles, drawn through the index buffer (1) or one vertex per triangle corner (0).
// The same frame with the faces depth-tested against the scene depth plus one scene term per face (1), or every face fragment shaded (0).
void depth_test_320(benchmark::State& s) {
  run(s, {.mesh_step = static_cast<int>(s.range(0)), .depth_test = s.range(1) != 0});
}
void indexed_320(benchmark::State& s) {
  run(s, {.mesh_step = static_cast<int>(s.range(0)), .indexed = s.range(1) != 0});
}

}  // namespace

BENCHMARK(indexed_320)->Name("light_volumes/gl/indexed/cathedral/320x180")->ArgNames({"step", "indexed"})
    ->Args({0, 0})->Args({0, 1})->Args({2, 0})->Args({2, 1})->Args({0, 0})->Args({0, 1})->Unit(benchmark::kMillisecond)
    ->Iterations(2);
BENCHMARK(depth_test_320)->Name("light_volumes/gl/depth_test/cathedral/320x180")->ArgNames({"step", "depth_test"})
    ->Args({0, 0})->Args({0, 1})->Args({2, 0})->Args({2, 1})->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(off_320)->Name("light_volumes/gl/cathedral_off/320x180")->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(light_volumes_320)->Name("light_volumes/gl/cathedral/320x180")->ArgName("step")->Arg(0)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(march_matched)->Name("light_volumes/gl/raymarch_matched/cathedral/320x180")->ArgName("step")->Arg(0)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(march_matched)->Name("light_volumes/gl/raymarch_matched/cathedral/320x180")->ArgName("step")->Arg(1)
    ->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(light_volumes_320)->Name("light_volumes/gl/cathedral/320x180")->ArgName("step")->Arg(1)->Arg(4)->Arg(8)
    ->Arg(16)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(march)->Name("light_volumes/gl/raymarch/cathedral/320x180")->ArgName("samples")->Arg(16)->Arg(64)->Arg(256)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
// The march matched to the light volumes at mesh step 2 (docs/light_volumes/matched_samples_step2.json: N = 173),
// interleaved with the depth-tested light volumes at that step.
void lv_step2(benchmark::State& s) { run(s, {.mesh_step = 2}); }
BENCHMARK(lv_step2)->Name("light_volumes/gl/matched_step2/light_volumes")->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(march)->Name("light_volumes/gl/matched_step2/raymarch")->ArgName("samples")->Arg(173)
    ->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(lv_step2)->Name("light_volumes/gl/matched_step2/light_volumes")->Unit(benchmark::kMillisecond)->Iterations(2);
// The split between per-fragment and per-vertex cost: the same meshes over 4x fewer and 4x more pixels.
BENCHMARK(off)->Name("light_volumes/gl/cathedral_off")->ArgNames({"w", "h"})->Args({160, 90})->Args({640, 360})
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(on)->Name("light_volumes/gl/cathedral")->ArgNames({"w", "h", "step"})->Args({160, 90, 0})->Args({640, 360, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(3);
// Mesh build + raster against the shadow-map size (every map capped at R^2): one vertex per texel and auto.
BENCHMARK(shadow_off)->Name("light_volumes/gl/shadow_res_off")->ArgName("R")->Arg(256)->Arg(512)->Arg(1024)->Arg(2048)
    ->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(shadow_on)->Name("light_volumes/gl/shadow_res")->ArgNames({"R", "step"})->Args({256, 1})->Args({256, 0})
    ->Args({512, 1})->Args({512, 0})->Args({1024, 1})->Args({1024, 0})->Args({2048, 1})->Args({2048, 0})
    ->Unit(benchmark::kMillisecond)->Iterations(2);

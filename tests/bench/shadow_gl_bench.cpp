// shadow/...: the shadow-map depth passes per light type and resolution, on GL (llvmpipe here) and on the null device's CPU rasteriser.
//
// The cathedral's draws (7872 triangles) seen from its camera, with one shadowed light of the
// benchmarked type in the middle of the nave: a point light (six faces), a spot light (one map,
// 45-degree cone) or a directional light (four cascades). Each iteration builds, compiles and
// executes a graph of the shadow passes and one reader (so none is culled) and waits for the
// device. GL: the counter `shadow_gpu_ms` is the pass's own timer-query time, averaged over the
// iterations (times read two frames late). Null: wall time per frame of the CPU rasteriser (one
// worker thread), the second series.
#include <benchmark/benchmark.h>

#include <memory>

#include "brume/ecs/registry.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/render/shadow_passes.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/cathedral.hpp"
#include "gl_bench_device.hpp"

namespace {

using namespace brume;

enum class LightType { point, spot, directional };

struct ShadowWorld {
  bench::GlBenchDevice gl;  // GL only
  std::unique_ptr<jobs::JobSystem> jobs;
  std::unique_ptr<rhi::Device> null_device;
  rhi::Device* device = nullptr;
  scene::SceneData scene;
  render::GpuScene gpu;
  render::FrameView base;
  std::unique_ptr<render::RhiFrameBackend> backend;
  std::unique_ptr<graph::FrameGraph> graph;
  std::unique_ptr<render::FramebufferCache> framebuffers;
  std::unique_ptr<render::ShadowPasses> passes;
  std::string error;

  static ShadowWorld* get(bool use_gl) {
    static ShadowWorld* worlds[2] = {nullptr, nullptr};
    ShadowWorld*& w = worlds[use_gl ? 1 : 0];
    if (w == nullptr) {
      w = new ShadowWorld();  // lives for the process: a GL context must outlive every benchmark
      w->init(use_gl);
    }
    return w;
  }

  void init(bool use_gl) {
    jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    if (use_gl) {
      auto g = bench::create_gl_bench_device();
      if (!g) {
        error = g.error().message;
        return;
      }
      gl = std::move(g).value();
      device = gl.device.get();
    } else {
      null_device = rhi::create_null_device({.jobs = jobs.get(), .record_trace = false});
      device = null_device.get();
    }
    scene = scene::build_cathedral(1);
    if (auto s = gpu.upload(*device, scene); !s) {
      error = s.error().message;
      return;
    }
    ecs::Registry registry;
    auto inst = render::spawn_scene(scene, registry);
    if (!inst) {
      error = inst.error().message;
      return;
    }
    (void)render::update_world_transforms(registry);
    if (auto s = render::extract_frame(registry, {inst->camera, 320, 180, 0, 0.0}, base); !s) error = s.error().message;
    backend = std::make_unique<render::RhiFrameBackend>(*device);
    graph = std::make_unique<graph::FrameGraph>(*backend);
    framebuffers = std::make_unique<render::FramebufferCache>(*device);
    auto p = render::ShadowPasses::create(*device, gpu);
    if (!p) {
      error = p.error().message;
      return;
    }
    passes = std::move(*p);
  }

  [[nodiscard]] render::FrameView view_with(LightType type, std::uint32_t res) const {
    render::FrameView v = base;
    v.point_lights.clear();
    v.spot_lights.clear();
    v.directional_lights.clear();
    const render::WorldBounds b = passes->scene_bounds(v);
    const glm::vec3 centre = 0.5f * (b.min + b.max) + glm::vec3(0.0f, 0.25f * (b.max.y - b.min.y), 0.0f);
    const scene::LightShadow on{true, res};
    if (type == LightType::point) {
      v.point_lights.position_m.push_back(centre);
      v.point_lights.intensity_w_per_sr.push_back(glm::vec3(10.0f));
      v.point_lights.range_m.push_back(0.0f);
      v.point_lights.shadow.push_back(on);
    } else if (type == LightType::spot) {
      v.spot_lights.position_m.push_back(centre);
      v.spot_lights.direction.push_back(glm::vec3(0.0f, -1.0f, 0.0f));
      v.spot_lights.intensity_w_per_sr.push_back(glm::vec3(10.0f));
      v.spot_lights.range_m.push_back(0.0f);
      v.spot_lights.cos_inner.push_back(0.9f);
      v.spot_lights.cos_outer.push_back(0.7071f);
      v.spot_lights.shadow.push_back(on);
    } else {
      v.directional_lights.direction.push_back(glm::normalize(glm::vec3(0.3f, -1.0f, 0.4f)));
      v.directional_lights.irradiance_w_per_m2.push_back(glm::vec3(3.0f));
      v.directional_lights.angular_radius_rad.push_back(0.0f);
      v.directional_lights.shadow.push_back(on);
    }
    return v;
  }

  // One frame of shadow passes; returns the named pass's GPU ms of an earlier frame (-1: none yet).
  double render_once(const render::FrameView& v, std::string_view pass) {
    graph->reset();
    framebuffers->new_frame();
    if (auto s = passes->add(*graph, v, *framebuffers); !s) error = s.error().message;
    const render::ShadowMaps* maps = graph->blackboard().find<render::ShadowMaps>();
    if (maps == nullptr) {
      error = "no ShadowMaps published";
      return -1.0;
    }
    struct ReadData {};
    const render::ShadowMaps m = *maps;
    graph->add_pass<ReadData>(
        "bench-shadow-reader",
        [&](graph::PassBuilder& b, ReadData&) {
          (void)b.read(m.depth, graph::TextureUsage::sampled);
          b.side_effect();
        },
        [](const ReadData&, const graph::PassResources&, graph::ExecuteContext&) {});
    if (auto s = graph->compile(); !s) error = s.error().message;
    if (auto s = framebuffers->realize(*graph, graph->frame()); !s) error = s.error().message;
    backend->begin_frame(graph->frame(), static_cast<std::uint32_t>(graph->execution_order().size()));
    graph->execute({.jobs = nullptr, .sink = backend.get(), .gpu_timer = backend.get()});
    if (auto s = backend->take_submit_status(); !s) error = s.error().message;
    device->finish();
    const graph::FrameTimings* t = graph->timings(graph->frame() - 2);
    if (t == nullptr) return -1.0;
    for (const auto& p : t->passes)
      if (p.name == pass && p.gpu_ms) return *p.gpu_ms;
    return -1.0;
  }
};

const char* pass_of(LightType t) {
  return t == LightType::point ? "scene-shadow-point" : t == LightType::spot ? "scene-shadow-spot" : "scene-shadow-directional";
}

void run(benchmark::State& state, LightType type, bool gl) {
  ShadowWorld* w = ShadowWorld::get(gl);
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  const render::FrameView v = w->view_with(type, static_cast<std::uint32_t>(state.range(0)));
  for (int i = 0; i < (gl ? 3 : 1); ++i) w->render_once(v, pass_of(type));  // resources, shader compile, timer latency
  double gpu_sum = 0.0;
  int gpu_n = 0;
  for (auto _ : state) {
    const double g = w->render_once(v, pass_of(type));
    if (g >= 0.0) {
      gpu_sum += g;
      ++gpu_n;
    }
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  if (gl) state.counters["shadow_gpu_ms"] = gpu_n ? gpu_sum / gpu_n : -1.0;
}

void gl_point(benchmark::State& s) { run(s, LightType::point, true); }
void gl_spot(benchmark::State& s) { run(s, LightType::spot, true); }
void gl_directional(benchmark::State& s) { run(s, LightType::directional, true); }
void null_point(benchmark::State& s) { run(s, LightType::point, false); }
void null_spot(benchmark::State& s) { run(s, LightType::spot, false); }
void null_directional(benchmark::State& s) { run(s, LightType::directional, false); }

}  // namespace

// Arg: the map's resolution (texels per side, per face / cascade).
BENCHMARK(gl_point)->Name("shadow/gl/point")->ArgName("res")->RangeMultiplier(2)->Range(256, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(4)->UseRealTime();
BENCHMARK(gl_spot)->Name("shadow/gl/spot")->ArgName("res")->RangeMultiplier(2)->Range(256, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(4)->UseRealTime();
BENCHMARK(gl_directional)->Name("shadow/gl/directional")->ArgName("res")->RangeMultiplier(2)->Range(256, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(4)->UseRealTime();
BENCHMARK(null_point)->Name("shadow/null/point")->ArgName("res")->RangeMultiplier(2)->Range(256, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(null_spot)->Name("shadow/null/spot")->ArgName("res")->RangeMultiplier(2)->Range(256, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(null_directional)->Name("shadow/null/directional")->ArgName("res")->RangeMultiplier(2)->Range(256, 2048)
    ->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

// clouds/gl/...: the per-frame final gather (clouds-gather) on GL (llvmpipe here) over the
// cloudscape's 100 x 80 x 60 cloud, from the camera path's first keyframe on the ground, at
// 480x360 and 1280x720. The baseline in the same process is the same frame with the clouds module
// switched off (`clouds/gl/no-clouds/...`: G-buffer, shadows, lighting, tone map), so the ratio of
// the frame times says what the cloud adds; `clouds/gl/gather/480x360/no-low-density` is the same
// frame without the low-density segments (clouds.low_density off), what the segments add.
//
// The bake (one, before the first benchmark: ~10-30 s on 2 cores) is not timed here: it runs when
// the cloud or the sun change (tests/bench/clouds_bench.cpp times it). Each iteration renders one
// frame and waits for the GPU; the counter `clouds_gpu_ms` is the pass's own timer-query time,
// averaged over the iterations. `steps_empty_per_px` and `steps_cloud_per_px` count, per pixel,
// the voxels the view ray walks through (the pass's exact walk, on the CPU over the same camera)
// that are empty and that hold cloud: an empty step costs the shader one texel fetch, a cloud
// step `substeps` pieces of five trilinear fetches, which bounds what skipping empty space over a
// mipmapped density could save.
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <string>

#include "brume/clouds/clouds_module.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/cloudscape.hpp"

namespace {

using namespace brume;

struct CloudWorld {
  std::unique_ptr<gl::HeadlessContext> ctx;
  std::unique_ptr<rhi::Device> device;
  std::unique_ptr<jobs::JobSystem> jobs;
  scene::SceneData scene;
  render::GpuScene gpu;
  std::string error;
  struct View {
    std::uint32_t w = 0, h = 0;
    ecs::Registry registry;
    render::SceneInstance inst;
    std::unique_ptr<render::Renderer> renderer;
    clouds::CloudsModule* module = nullptr;
    render::FrameView view;
    std::uint64_t frame = 0;
    double steps_empty = 0.0, steps_cloud = 0.0;  // per pixel
  };
  std::unique_ptr<View> views[3];

  static CloudWorld* get() {
    static CloudWorld* w = [] {
      auto* g = new CloudWorld();  // lives for the process: the GL context must outlive every benchmark
      g->init();
      return g;
    }();
    return w;
  }

  void init() {
    auto c = gl::HeadlessContext::create({.debug = false});
    if (!c) {
      error = c.error().message;
      return;
    }
    ctx = std::move(c).value();
    auto d = rhi::create_gl_device({});
    if (!d) {
      error = d.error().message;
      return;
    }
    device = std::move(d).value();
    jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    scene = scene::build_cloudscape(1);
    if (auto s = gpu.upload(*device, scene); !s) error = s.error().message;
    // The third view is the first without the low-density segments (its own module and bake).
    const std::uint32_t sizes[3][2] = {{480, 360}, {1280, 720}, {480, 360}};
    for (int i = 0; i < 3; ++i) {
      auto v = std::make_unique<View>();
      v->w = sizes[i][0];
      v->h = sizes[i][1];
      auto inst = render::spawn_scene(scene, v->registry);
      if (!inst) {
        error = inst.error().message;
        return;
      }
      v->inst = *inst;
      auto r = render::Renderer::create(*device, *jobs, gpu, {.width = v->w, .height = v->h, .exposure = 0.01f});
      if (!r) {
        error = r.error().message;
        return;
      }
      v->renderer = std::move(r).value();
      clouds::CloudsModuleDesc desc;
      desc.low_density = i != 2;
      const scene::SceneData* sd = &scene;
      desc.density_grids = [sd](std::int32_t g) -> const scene::DensityGrid* {
        return g >= 0 && static_cast<std::size_t>(g) < sd->grids.size() ? &sd->grids[static_cast<std::size_t>(g)] : nullptr;
      };
      auto m = std::make_unique<clouds::CloudsModule>(std::move(desc));
      v->module = m.get();
      if (auto s = v->renderer->add_module(std::move(m)); !s) error = s.error().message;
      const scene::CameraPath path = scene::cloudscape_camera_path();
      const auto sample = scene::CameraPathSampler(path).sample(path.start_time_s());
      auto& tr = v->registry.get<scene::Transform>(v->inst.camera);
      tr.translation_m = glm::vec3(sample.position_m);
      tr.rotation = glm::quat(sample.orientation);
      views[i] = std::move(v);
      (void)render_once(*views[i]);
      views[i]->module->wait_for_bake();
      if (!views[i]->module->bake_state().last_error.empty()) error = views[i]->module->bake_state().last_error;
      count_steps(*views[i]);
    }
  }

  static void count_steps(View& v) {
    const auto bake = v.module->current_bake();
    if (!bake) return;
    const clouds::CloudMedium& m = bake->medium;
    const render::CameraView& c = v.view.camera;
    const glm::dvec3 eye(c.position_m);
    std::uint64_t empty = 0, cloud = 0;
    for (std::uint32_t y = 0; y < v.h; ++y)
      for (std::uint32_t x = 0; x < v.w; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(v.w);
        const float t = (static_cast<float>(y) + 0.5f) / static_cast<float>(v.h);
        const glm::vec4 far = c.inv_view_proj * glm::vec4(u * 2.0f - 1.0f, t * 2.0f - 1.0f, 1.0f, 1.0f);
        const glm::dvec3 dir = glm::normalize(glm::dvec3(glm::vec3(far) / far.w) - eye);
        clouds::traverse_grid(m, eye, dir, 1e12, [&](std::size_t i, double, double) {
          (m.extinction[i] > 0.0f ? cloud : empty) += 1;
          return true;
        });
      }
    const double px = static_cast<double>(v.w) * v.h;
    v.steps_empty = static_cast<double>(empty) / px;
    v.steps_cloud = static_cast<double>(cloud) / px;
  }

  // Renders one frame and waits for it; the GPU ms of clouds-gather two frames back (-1: none).
  double render_once(View& v) {
    (void)render::update_world_transforms(v.registry);
    (void)render::extract_frame(v.registry, {v.inst.camera, v.w, v.h, v.frame, 0.0}, v.view);
    if (auto s = v.renderer->render(v.registry, v.view); !s) error = s.error().message;
    device->finish();
    ++v.frame;
    const graph::FrameTimings* t = v.renderer->timings(v.renderer->graph().frame() - 2);
    if (t == nullptr) return -1.0;
    for (const auto& p : t->passes)
      if (p.name == "clouds-gather" && p.gpu_ms) return *p.gpu_ms;
    return -1.0;
  }
};

void run(benchmark::State& state, int view, bool clouds_on) {
  CloudWorld* w = CloudWorld::get();
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  CloudWorld::View& v = *w->views[view];
  v.renderer->set_module_enabled("clouds", clouds_on);
  for (int i = 0; i < 2; ++i) (void)w->render_once(v);  // the module switch, timer latency
  double gpu_sum = 0.0;
  int gpu_n = 0;
  for (auto _ : state) {
    const double g = w->render_once(v);
    if (g >= 0.0) {
      gpu_sum += g;
      ++gpu_n;
    }
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  state.counters["clouds_gpu_ms"] = gpu_n ? gpu_sum / gpu_n : -1.0;
  if (clouds_on) {
    state.counters["steps_empty_per_px"] = v.steps_empty;
    state.counters["steps_cloud_per_px"] = v.steps_cloud;
  }
  v.renderer->set_module_enabled("clouds", true);
}

}  // namespace

BENCHMARK_CAPTURE(run, gather_480x360, 0, true)->Name("clouds/gl/gather/480x360")->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(run, gather_480x360_dense_only, 2, true)->Name("clouds/gl/gather/480x360/no-low-density")
    ->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(run, none_480x360, 0, false)->Name("clouds/gl/no-clouds/480x360")->Unit(benchmark::kMillisecond)
    ->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(run, gather_1280x720, 1, true)->Name("clouds/gl/gather/1280x720")->Unit(benchmark::kMillisecond)
    ->Iterations(2)->UseRealTime();
BENCHMARK_CAPTURE(run, none_1280x720, 1, false)->Name("clouds/gl/no-clouds/1280x720")->Unit(benchmark::kMillisecond)
    ->Iterations(2)->UseRealTime();

// The sandbox's frame loop: camera path -> ECS -> extract -> frame graph -> device; capture and timing report.
#include "sandbox_app.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "brume/base/log.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/camera_path_json.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/scene_summary.hpp"
#include "canvas.hpp"
#include "module_setup.hpp"
#include "progress_bar.hpp"
#include "scene_catalog.hpp"
#include "timing_log.hpp"

namespace brume::sandbox {
namespace {

using Clock = std::chrono::steady_clock;

struct DeviceBundle {
  std::unique_ptr<gl::HeadlessContext> headless;
  std::unique_ptr<rhi::Device> device;
  rhi::NullDevice* null_device = nullptr;  // when the backend is null
  std::string renderer_name;
};

Result<DeviceBundle> make_device(const CliOptions& o, jobs::JobSystem& jobs) {
  DeviceBundle b;
  if (o.backend == BackendKind::null) {
    auto d = rhi::create_null_device({.jobs = &jobs});
    b.null_device = d.get();
    b.device = std::move(d);
    b.renderer_name = "null";
    return b;
  }
  auto ctx = gl::HeadlessContext::create();
  if (!ctx) return ctx.error().with_context("OpenGL 4.5 core (headless EGL)");
  b.headless = std::move(ctx).value();
  auto dev = rhi::create_gl_device({});
  if (!dev) return dev.error();
  b.device = std::move(dev).value();
  b.renderer_name = b.headless->renderer();
  return b;
}

std::string hex64(std::uint64_t v) { return fmt::format("{:016x}", v); }

}  // namespace

Status run_sandbox(const CliOptions& o) {
  auto scene_data = load_scene(o.scene, 1);
  BRUME_TRY(scene_data);
  if (o.info) {
    std::printf("%s\n", scene::scene_summary_json(*scene_data).c_str());
    return {};
  }
  Result<scene::CameraPath> path = o.camera_path.empty() ? default_camera_path(o.scene, *scene_data)
                                                         : scene::load_camera_path(o.camera_path);
  BRUME_TRY(path);
  const scene::CameraPathSampler sampler(*path);
  const double duration = path->end_time_s() - path->start_time_s();
  const std::uint32_t frames =
      o.frames ? *o.frames : static_cast<std::uint32_t>(std::floor(duration / o.dt)) + 1;

  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) return make_error("--out {}: cannot create the directory: {}", o.out_dir, ec.message());
  }

  jobs::JobSystem jobs({.worker_threads = o.threads});
  auto dev = make_device(o, jobs);
  BRUME_TRY(dev);
  rhi::Device& device = *dev->device;

  render::GpuScene gpu;
  BRUME_TRY(gpu.upload(device, *scene_data));
  ecs::Registry registry;
  auto inst = render::spawn_scene(*scene_data, registry);
  BRUME_TRY(inst);
  auto renderer = render::Renderer::create(device, jobs, gpu, {.width = o.width, .height = o.height});
  BRUME_TRY(renderer);
  BRUME_TRY(add_sandbox_modules(**renderer));

  std::vector<FrameTiming> timing_frames;
  // The graph keeps kTimingFrames frames of timings and fills GPU times a frame or two late:
  // refresh the recent frames' pass times after every frame.
  auto refresh_pass_times = [&](std::uint64_t first_graph_frame, std::uint32_t upto) {
    const std::uint32_t from = upto >= graph::FrameGraph::kTimingFrames ? upto - graph::FrameGraph::kTimingFrames + 1 : 0;
    for (std::uint32_t j = from; j <= upto && j < timing_frames.size(); ++j) {
      if (const graph::FrameTimings* gt = (*renderer)->timings(first_graph_frame + j)) {
        timing_frames[j].passes.clear();
        for (const auto& p : gt->passes) timing_frames[j].passes.push_back({p.name, p.cpu_ms, p.gpu_ms});
      }
    }
  };
  CaptureInfo info{o.scene, o.backend == BackendKind::null ? "null" : "gl", dev->renderer_name, o.width, o.height, o.dt};
  ProgressBar progress(frames);
  render::FrameView view;
  const ecs::Entity camera = inst->camera;
  std::uint64_t first_graph_frame = 0;
  for (std::uint32_t i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    const double t = path->start_time_s() + o.dt * i;  // from the integer step, never accumulated
    const scene::CameraSample s = sampler.sample(t);
    auto& tr = registry.get<scene::Transform>(camera);
    tr.translation_m = glm::vec3(s.position_m);
    tr.rotation = glm::quat(s.orientation);
    registry.get<scene::Camera>(camera).vertical_fov_rad = static_cast<float>(s.vertical_fov_rad);
    BRUME_TRY(render::update_world_transforms(registry));
    BRUME_TRY(render::extract_frame(registry, {camera, o.width, o.height, i, t}, view));
    BRUME_TRY((*renderer)->render(registry, view));
    if (i == 0) first_graph_frame = (*renderer)->graph().frame();

    FrameTiming ft;
    ft.index = i;
    ft.time_s = t;
    if (dev->null_device != nullptr) {
      ft.trace_hash = hex64(dev->null_device->trace_hash());
      dev->null_device->clear_trace();
    } else if (!o.out_dir.empty()) {
      auto pixels = (*renderer)->read_output_rgba8();
      BRUME_TRY(pixels);
      const std::string file = fmt::format("{}/frame_{:04d}.png", o.out_dir, i);
      BRUME_TRY(write_png_rgba8(file, static_cast<int>(o.width), static_cast<int>(o.height), pixels->data()));
    }
    ft.frame_cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    timing_frames.push_back(std::move(ft));
    refresh_pass_times(first_graph_frame, i);
    progress.update(i + 1);
  }
  progress.finish();
  device.finish();

  TimingLog final_log;
  for (auto& f : timing_frames) final_log.add(f);
  if (!o.out_dir.empty()) {
    BRUME_TRY(final_log.write_report(o.out_dir + "/report.json", info));
    BRUME_TRY(final_log.write_plot(o.out_dir + "/frame_times.png", info));
    std::printf("brume-sandbox: %u frames of '%s' (%s, %ux%u) written to %s/ (frame_*.png%s, report.json, frame_times.png)\n",
                frames, o.scene.c_str(), dev->renderer_name.c_str(), o.width, o.height, o.out_dir.c_str(),
                dev->null_device ? " skipped on null" : "");
  }
  gpu.release(device);
  return {};
}

}  // namespace brume::sandbox

// The capture loop: frame i at path time start + i·dt (from the integer step, never accumulated).
#include "headless_capture.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "canvas.hpp"
#include "progress_bar.hpp"
#include "timing_log.hpp"

namespace brume::sandbox {

Status run_capture(const CliOptions& o, SandboxSession& session, rhi::NullDevice* null_device,
                   const std::string& renderer_name) {
  using Clock = std::chrono::steady_clock;
  const std::uint32_t frames =
      o.frames ? *o.frames : static_cast<std::uint32_t>(std::floor(session.path_duration_s() / o.dt)) + 1;
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) return make_error("--out {}: cannot create the directory: {}", o.out_dir, ec.message());
  }
  render::Renderer& renderer = session.renderer();
  std::vector<FrameTiming> timing_frames;
  std::uint64_t first_graph_frame = 0;
  // The graph keeps kTimingFrames frames of timings and fills GPU times a frame or two late:
  // refresh the recent frames' pass times after every frame.
  auto refresh_pass_times = [&](std::uint32_t upto) {
    const std::uint32_t from = upto >= graph::FrameGraph::kTimingFrames ? upto - graph::FrameGraph::kTimingFrames + 1 : 0;
    for (std::uint32_t j = from; j <= upto; ++j) {
      if (const graph::FrameTimings* gt = renderer.timings(first_graph_frame + j)) {
        timing_frames[j].passes.clear();
        for (const auto& p : gt->passes) timing_frames[j].passes.push_back({p.name, p.cpu_ms, p.gpu_ms});
      }
    }
  };

  ProgressBar progress(frames);
  const double start = session.path().path().start_time_s();
  for (std::uint32_t i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    const double t = start + o.dt * i;
    BRUME_TRY(session.render_frame(i, t));
    if (i == 0) first_graph_frame = renderer.graph().frame();
    FrameTiming ft;
    ft.index = i;
    ft.time_s = t;
    if (null_device != nullptr) {
      ft.trace_hash = fmt::format("{:016x}", null_device->trace_hash());
      null_device->clear_trace();
    } else if (!o.out_dir.empty()) {
      auto pixels = renderer.read_output_rgba8();
      BRUME_TRY(pixels);
      BRUME_TRY(write_png_rgba8(fmt::format("{}/frame_{:04d}.png", o.out_dir, i), static_cast<int>(o.width),
                                static_cast<int>(o.height), pixels->data()));
    }
    ft.frame_cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    timing_frames.push_back(std::move(ft));
    refresh_pass_times(i);
    progress.update(i + 1);
  }
  progress.finish();

  if (o.out_dir.empty()) return {};
  TimingLog log;
  for (auto& f : timing_frames) log.add(f);
  const CaptureInfo info{o.scene, null_device ? "null" : "gl", renderer_name, o.width, o.height, o.dt};
  BRUME_TRY(log.write_report(o.out_dir + "/report.json", info));
  BRUME_TRY(log.write_plot(o.out_dir + "/frame_times.png", info));
  {
    // The last frame's compiled graph, for `dot -Tpng frame_graph.dot` (culled passes dashed).
    std::ofstream dot(o.out_dir + "/frame_graph.dot");
    dot << renderer.graph().to_dot();
    if (!dot) return make_error("{}/frame_graph.dot: write failed", o.out_dir);
  }
  std::printf("brume-sandbox: %u frames of '%s' on %s at %ux%u -> %s/ (%sreport.json, frame_times.png, frame_graph.dot)\n", frames,
              o.scene.c_str(), renderer_name.c_str(), o.width, o.height, o.out_dir.c_str(),
              null_device ? "" : "frame_NNNN.png, ");
  for (const auto& m : log.mean_per_pass(2))
    std::printf("  %-22s cpu %7.3f ms   gpu %s\n", m.name.c_str(), m.cpu_ms,
                m.gpu_ms ? fmt::format("{:8.3f} ms", *m.gpu_ms).c_str() : "     n/a");
  return {};
}

}  // namespace brume::sandbox

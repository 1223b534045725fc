// The capture loop: render, read back or hash, and hand each frame's timings on once final.
#include "headless_capture.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "brume/clouds/clouds_module.hpp"
#include "canvas.hpp"
#include "frame_checks.hpp"
#include "progress_bar.hpp"
#include "sandbox_error.hpp"

namespace brume::sandbox {

namespace {

clouds::CloudsModule* clouds_module(render::Renderer& renderer) {
  return dynamic_cast<clouds::CloudsModule*>(renderer.module("clouds"));
}

// True when a bake was running (and has now finished). The terminal shows its progress meanwhile.
bool wait_for_cloud_bake(render::Renderer& renderer) {
  auto* clouds = clouds_module(renderer);
  if (clouds == nullptr || !clouds->bake_state().baking) return false;
  ProgressBar bar(100, "% of the cloud bake");
  for (clouds::CloudsBakeState st = clouds->bake_state(); st.baking && !st.finished; st = clouds->bake_state()) {
    bar.update(static_cast<std::uint32_t>(std::lround(100.0 * std::clamp(st.fraction, 0.0, 1.0))));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  bar.update(100);
  bar.finish();
  clouds->wait_for_bake();
  return true;
}

BakeTiming bake_timing(const clouds::CloudsBakeRecord& r) {
  BakeTiming b;
  b.module = "clouds";
  b.started_frame = r.started_frame;
  b.shown_frame = r.shown_frame;
  b.trigger = r.trigger;
  b.grid.assign(r.report.size.begin(), r.report.size.end());
  b.total_ms = r.bake_ms + r.upload_ms;
  b.stages = {{"incident", r.report.incident_ms},   {"assemble", r.report.assemble_ms}, {"solve", r.report.solve_ms},
              {"clear_air", r.report.clear_air_ms}, {"cube_field", r.cube_field_ms},      {"upload", r.upload_ms}};
  b.clear_air_iterations = r.report.clear_air_iterations;
  b.border_voxels = r.report.border_voxels;
  if (r.error.empty())
    for (std::uint32_t c = 0; c < 3; ++c)
      b.solves.push_back({c, r.report.cycles[c], r.report.residual_history[c], r.report.clear_air_cycles[c]});
  b.error = r.error;
  return b;
}

}  // namespace

Result<std::unique_ptr<Capture>> Capture::start(const CliOptions& o, SandboxSession& session,
                                                rhi::NullDevice* null_device, std::string renderer_name) {
  auto c = std::unique_ptr<Capture>(new Capture(o, session));
  c->null_device_ = null_device;
  c->frames_ = o.frames ? *o.frames : static_cast<std::uint32_t>(std::floor(session.path_duration_s() / o.dt)) + 1;
  c->info_ = CaptureInfo{o.scene, null_device ? "null" : "gl", std::move(renderer_name), o.width, o.height, o.dt};
  if (!o.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) return make_error(SandboxErrc::io, "--out {}: cannot create the directory: {}", o.out_dir, ec.message());
    BRUME_TRY(c->log_.open_report(o.out_dir + "/report.json", c->info_));
  }
  return c;
}

// The graph keeps kTimingFrames frames of timings and fills GPU times a frame or two late.
void Capture::refresh_pending() {
  render::Renderer& renderer = session_.renderer();
  for (FrameTiming& ft : pending_) {
    if (const graph::FrameTimings* gt = renderer.timings(first_graph_frame_ + ft.index)) {
      ft.passes.clear();
      for (const auto& p : gt->passes) ft.passes.push_back({p.name, p.cpu_ms, p.gpu_ms});
    }
  }
}

Status Capture::frame(std::uint32_t i) {
  using Clock = std::chrono::steady_clock;
  render::Renderer& renderer = session_.renderer();
  const auto t0 = Clock::now();
  // Past the path's end the capture starts the path again, as the window does.
  const double d = session_.path_duration_s();
  double offset = options_.dt * i;
  if (d > 0.0 && offset > d) offset = std::fmod(offset, d);
  const double t = session_.path().path().start_time_s() + offset;
  BRUME_TRY(session_.render_frame(i, t));
  // A capture is a record of the scene, so its first frame waits for the cloud bake that frame
  // started and is drawn again with the cloud (a window shows the cloud when it is ready instead).
  if (i == 0 && wait_for_cloud_bake(renderer)) BRUME_TRY(session_.render_frame(i, t));
  if (i == 0) first_graph_frame_ = renderer.graph().frame();
  BRUME_TRY(check_frame(i, renderer, session_.device(), null_device_ == nullptr));
  FrameTiming ft;
  ft.index = i;
  ft.time_s = t;
  if (null_device_ != nullptr) {
    ft.trace_hash = fmt::format("{:016x}", null_device_->trace_hash());
    null_device_->clear_trace();
  } else if (!options_.out_dir.empty()) {
    auto pixels = renderer.read_output_rgba8();
    BRUME_TRY(pixels);
    BRUME_TRY(write_png_rgba8(fmt::format("{}/frame_{:04d}.png", options_.out_dir, i), static_cast<int>(options_.width),
                              static_cast<int>(options_.height), pixels->data()));
  }
  ft.frame_cpu_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  pending_.push_back(std::move(ft));
  refresh_pending();
  // The oldest record is final once the graph no longer keeps its frame's timings.
  while (pending_.size() >= graph::FrameGraph::kTimingFrames) {
    BRUME_TRY(log_.add(pending_.front()));
    pending_.pop_front();
  }
  return {};
}

Status Capture::finish() {
  refresh_pending();
  for (const FrameTiming& ft : pending_) BRUME_TRY(log_.add(ft));
  pending_.clear();
  if (const auto* clouds = clouds_module(session_.renderer()))
    for (const clouds::CloudsBakeRecord& r : clouds->bake_records()) log_.add_bake(bake_timing(r));
  const CliOptions& o = options_;
  if (o.out_dir.empty()) return {};
  BRUME_TRY(log_.close_report());
  BRUME_TRY(log_.write_plot(o.out_dir + "/frame_times.png", info_));
  {
    // The last frame's compiled graph, for `dot -Tpng frame_graph.dot` (culled passes dashed).
    std::ofstream dot(o.out_dir + "/frame_graph.dot");
    dot << session_.renderer().graph().to_dot();
    if (!dot) return make_error(SandboxErrc::io, "{}/frame_graph.dot: write failed", o.out_dir);
  }
  std::printf("brume-sandbox: %zu frames of '%s' on %s at %ux%u -> %s/ (%sreport.json, frame_times.png, frame_graph.dot)\n",
              log_.frames_added(), o.scene.c_str(), info_.renderer.c_str(), o.width, o.height, o.out_dir.c_str(),
              null_device_ ? "" : "frame_NNNN.png, ");
  for (const auto& m : log_.mean_per_pass())
    std::printf("  %-22s cpu %7.3f ms   gpu %s\n", m.name.c_str(), m.cpu_ms,
                m.gpu_ms ? fmt::format("{:8.3f} ms", *m.gpu_ms).c_str() : "     n/a");
  return {};
}

Status run_capture(const CliOptions& o, SandboxSession& session, rhi::NullDevice* null_device,
                   const std::string& renderer_name) {
  auto capture = Capture::start(o, session, null_device, renderer_name);
  BRUME_TRY(capture);
  ProgressBar progress((*capture)->frame_count());
  for (std::uint32_t i = 0; i < (*capture)->frame_count(); ++i) {
    BRUME_TRY((*capture)->frame(i));
    progress.update(i + 1);
  }
  progress.finish();
  return (*capture)->finish();
}

}  // namespace brume::sandbox

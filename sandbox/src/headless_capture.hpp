// Headless capture: fixed steps along the camera path; PNG frames, report.json, frame_times.png.
#pragma once

#include <deque>
#include <memory>
#include <string>

#include "brume/base/error.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "cli_options.hpp"
#include "sandbox_session.hpp"
#include "timing_log.hpp"

namespace brume::sandbox {

// One capture, frame by frame (run_capture drives it; tests step it themselves). A frame's
// record waits until the graph has its GPU times, then goes to the TimingLog, which streams it
// to report.json; nothing grows with the number of frames.
class Capture {
 public:
  // `null_device` is set when the backend is null: each frame's trace hash goes into the report.
  static Result<std::unique_ptr<Capture>> start(const CliOptions& options, SandboxSession& session,
                                                rhi::NullDevice* null_device, std::string renderer_name);

  // Frames in order 0, 1, ...; frame i is at path time start + i·dt (from the integer step,
  // never accumulated), wrapped to the path's length once past its end.
  Status frame(std::uint32_t index);
  // Flushes the waiting records; writes the report, the plot and the last frame's graph.
  Status finish();

  // Frames the options ask for (--frames, or the path's duration over dt).
  [[nodiscard]] std::uint32_t frame_count() const { return frames_; }
  [[nodiscard]] const TimingLog& log() const { return log_; }
  // Records waiting for GPU times: at most FrameGraph::kTimingFrames.
  [[nodiscard]] std::size_t pending_frames() const { return pending_.size(); }

 private:
  Capture(const CliOptions& options, SandboxSession& session) : options_(options), session_(session) {}
  void refresh_pending();

  const CliOptions& options_;
  SandboxSession& session_;
  rhi::NullDevice* null_device_ = nullptr;
  CaptureInfo info_;
  std::uint32_t frames_ = 0;
  std::uint64_t first_graph_frame_ = 0;
  std::deque<FrameTiming> pending_;
  TimingLog log_;
};

Status run_capture(const CliOptions& options, SandboxSession& session, rhi::NullDevice* null_device,
                   const std::string& renderer_name);

}  // namespace brume::sandbox

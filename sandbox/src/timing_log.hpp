// TimingLog: per-frame, per-pass CPU and GPU times of a capture, written as report.json and plotted.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::sandbox {

struct PassTiming {
  std::string name;
  double cpu_ms = 0.0;
  std::optional<double> gpu_ms;  // absent where the backend has no timer queries (null device)
};

struct FrameTiming {
  std::uint32_t index = 0;
  double time_s = 0.0;        // camera-path time of the frame
  double frame_cpu_ms = 0.0;  // whole frame on the CPU, wall clock
  std::vector<PassTiming> passes;
  std::optional<std::string> trace_hash;  // null backend: hash of the frame's command trace
};

struct CaptureInfo {
  std::string scene;
  std::string backend;
  std::string renderer;  // GL_RENDERER, or "null"
  std::uint32_t width = 0, height = 0;
  double dt = 0.0;
};

class TimingLog {
 public:
  void add(FrameTiming frame) { frames_.push_back(std::move(frame)); }
  [[nodiscard]] const std::vector<FrameTiming>& frames() const { return frames_; }

  // Mean per pass over the frames after `skip_first` (the first frames pay for shader compiles).
  [[nodiscard]] std::vector<PassTiming> mean_per_pass(std::size_t skip_first) const;

  [[nodiscard]] Status write_report(const std::string& path, const CaptureInfo& info) const;
  // A stacked area plot of GPU time per pass (CPU time where there is no GPU time) along the path.
  [[nodiscard]] Status write_plot(const std::string& path, const CaptureInfo& info) const;

 private:
  std::vector<FrameTiming> frames_;
};

}  // namespace brume::sandbox

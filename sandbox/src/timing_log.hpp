// TimingLog: per-frame, per-pass CPU and GPU times of a capture, streamed to report.json as each
// frame becomes final, summarised as means per pass and plotted. What it keeps in memory is
// bounded whatever the capture's length: running sums, the first frames, and a plot series
// thinned to at most `max_plot_frames` evenly spaced frames.
#pragma once

#include <cstdint>
#include <fstream>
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

// One bake of a module's precomputation (the clouds' lighting), as report.json's "bakes" lists it.
// The stages are disjoint parts of the bake: their sum is at most total_ms.
struct BakeStageTiming {
  std::string name;
  double ms = 0.0;
};
struct BakeSolveTiming {
  std::uint32_t channel = 0;
  std::uint32_t cycles = 0;
  std::vector<double> residual_history;         // relative residual before and after every cycle
  std::vector<std::uint32_t> clear_air_cycles;  // cycles of each clear-air re-solve
};
struct BakeTiming {
  std::string module;
  std::uint64_t started_frame = 0;
  std::optional<std::uint64_t> shown_frame;  // absent when another bake replaced it before a frame drew it
  std::string trigger;                       // what changed
  std::vector<std::uint32_t> grid;           // voxels per axis
  double total_ms = 0.0;
  std::vector<BakeStageTiming> stages;
  std::uint32_t clear_air_iterations = 0;
  std::size_t border_voxels = 0;
  std::vector<BakeSolveTiming> solves;
  std::string error;                         // empty when it succeeded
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
  // Means leave out the first `skip_first` frames (they pay for shader compiles and uploads).
  explicit TimingLog(std::size_t skip_first = 2, std::size_t max_plot_frames = 1024);
  // A report never closed (a failed capture) is removed rather than left half-written.
  ~TimingLog();
  TimingLog(const TimingLog&) = delete;
  TimingLog& operator=(const TimingLog&) = delete;

  // Starts report.json at `path` (written as path.tmp, moved into place by close_report()).
  [[nodiscard]] Status open_report(const std::string& path, const CaptureInfo& info);
  // A final frame (its GPU times in): into the report, the sums and the plot series. Frames
  // come in index order, 0, 1, 2, ...
  [[nodiscard]] Status add(const FrameTiming& frame);
  // A finished bake, written with the summary (bakes are few; they are kept until then).
  void add_bake(BakeTiming bake) { bakes_.push_back(std::move(bake)); }
  [[nodiscard]] const std::vector<BakeTiming>& bakes() const { return bakes_; }
  // Writes the summary and the bakes and moves the report into place.
  [[nodiscard]] Status close_report();

  // Per pass, in order of first appearance: the mean over the frames after `skip_first` (over
  // the last frame alone when there are no more).
  [[nodiscard]] std::vector<PassTiming> mean_per_pass() const;
  [[nodiscard]] std::size_t frames_added() const { return frames_added_; }
  // Frames held in memory (first frames + plot series): at most skip_first + max_plot_frames.
  [[nodiscard]] std::size_t retained_frames() const { return early_.size() + plot_.size(); }

  // A stacked area plot of GPU time per pass (CPU time where there is no GPU time) along the path.
  [[nodiscard]] Status write_plot(const std::string& path, const CaptureInfo& info) const;

 private:
  struct PassSums {
    std::string name;
    double cpu_ms = 0.0, gpu_ms = 0.0;
    std::size_t n = 0, n_gpu = 0;
  };
  struct PlotFrame {
    std::uint32_t index = 0;
    std::vector<PassTiming> passes;
    double total_ms = 0.0;
  };

  std::size_t skip_first_;
  std::size_t max_plot_frames_;
  std::size_t frames_added_ = 0;
  std::vector<PassSums> sums_;           // every pass name seen, in order
  std::vector<FrameTiming> early_;       // frames before skip_first (the means' fallback)
  std::vector<PlotFrame> plot_;          // frames whose index is a multiple of plot_stride_ (capacity fixed)
  std::uint32_t plot_stride_ = 1;
  double max_total_all_ms_ = 0.0;        // over every frame
  double max_total_steady_ms_ = 0.0;     // over frames after skip_first

  std::vector<BakeTiming> bakes_;

  std::string report_path_;
  std::ofstream report_;
  bool first_report_frame_ = true;
};

}  // namespace brume::sandbox

// FrameTimings: per-pass CPU recording time and (when the backend reports it) GPU time, for one frame.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace brume::graph {

struct PassTiming {
  std::string name;
  double cpu_ms = 0.0;            // wall time of the pass's execute lambda on its worker
  std::optional<double> gpu_ms;  // from the GpuTimer, arriving a frame or more later
};

struct FrameTimings {
  std::uint64_t frame = 0;
  std::vector<PassTiming> passes;  // in execution order
  bool gpu_complete = false;       // every gpu_ms is filled
};

}  // namespace brume::graph

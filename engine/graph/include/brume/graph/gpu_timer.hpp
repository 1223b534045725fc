// GpuTimer: the hook through which the RHI's timer queries feed per-pass GPU times into FrameTimings.
#pragma once

#include <cstdint>
#include <span>

namespace brume::graph {

// The graph calls begin_pass/end_pass around each pass's submission (on the thread that
// called execute(), in pass order). Query results arrive later: after each execute() the
// graph asks read_results() for every retained frame whose GPU times are still missing.
class GpuTimer {
 public:
  virtual ~GpuTimer() = default;

  virtual void begin_pass(std::uint64_t frame, std::uint32_t position) = 0;
  virtual void end_pass(std::uint64_t frame, std::uint32_t position) = 0;

  // When every query of `frame` is ready, writes milliseconds per pass position into
  // gpu_ms (size = passes executed in that frame) and returns true; returns false while
  // any is pending. Must not block on the GPU.
  virtual bool read_results(std::uint64_t frame, std::span<double> gpu_ms) = 0;
};

}  // namespace brume::graph

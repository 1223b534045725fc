// TimerPool: GPU milliseconds per (frame, pass position) from reused device timers -- what a frame graph's GpuTimer needs.
//
// begin()/end() mark around a pass's submit (Device::begin_timer/end_timer); read() never blocks:
// it returns false while any timer of the frame is pending, and once all are ready it writes
// the durations and recycles the frame's timers. Device-thread only.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "brume/rhi/device.hpp"

namespace brume::rhi {

class TimerPool {
 public:
  explicit TimerPool(Device& device) : device_(device) {}
  ~TimerPool();
  TimerPool(const TimerPool&) = delete;
  TimerPool& operator=(const TimerPool&) = delete;

  Status begin(std::uint64_t frame, std::uint32_t position);
  Status end(std::uint64_t frame, std::uint32_t position);
  // true: ms[p] holds pass p's GPU time (ms.size() must be the frame's pass count; positions
  // never begun read 0). false: still pending. Error: unknown frame or a position never ended.
  Result<bool> read(std::uint64_t frame, std::span<double> ms);

  [[nodiscard]] std::size_t timers_created() const { return created_; }
  [[nodiscard]] std::size_t frames_pending() const { return frames_.size(); }

 private:
  Device& device_;
  std::map<std::uint64_t, std::vector<TimerHandle>> frames_;
  std::vector<TimerHandle> free_;
  std::size_t created_ = 0;
};

}  // namespace brume::rhi

// RhiFrameBackend: the frame graph's allocator, command sink and GPU timer, implemented over an rhi::Device.
//
// Graph resource ids are rhi handle bits (generation << 32 | index); passes turn them back with
// texture_of()/buffer_of(). Each pass records into its own rhi::CommandList, bracketed by a timer
// query when the device has them and by the memory barriers the graph derived (before the
// pass's first command, after its last); lists are submitted in pass order on the device's thread.
// Transients are created with exactly the RHI usages their graph usages map to.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

#include "brume/graph/command_sink.hpp"
#include "brume/graph/gpu_timer.hpp"
#include "brume/graph/resource_allocator.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

[[nodiscard]] inline std::uint64_t id_of(rhi::TextureHandle h) { return h.bits(); }
[[nodiscard]] inline std::uint64_t id_of(rhi::BufferHandle h) { return h.bits(); }
[[nodiscard]] inline rhi::TextureHandle texture_of(std::uint64_t id) {
  return {static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(id >> 32)};
}
[[nodiscard]] inline rhi::BufferHandle buffer_of(std::uint64_t id) {
  return {static_cast<std::uint32_t>(id), static_cast<std::uint32_t>(id >> 32)};
}

[[nodiscard]] Result<rhi::Format> to_rhi_format(graph::TextureFormat f);

// Graph usages as RHI creation usages: sampled; storage_read/write -> storage; color/depth
// target -> render_target. Copies need no RHI usage; a set of copies only maps to none, which
// the allocator widens to the cheapest creatable one (sampled; storage for buffers).
[[nodiscard]] rhi::TextureUsage to_rhi_usage(graph::TextureUsage u);
[[nodiscard]] rhi::BufferUsage to_rhi_usage(graph::BufferUsage u);
[[nodiscard]] rhi::BarrierFlags to_rhi_barriers(graph::BarrierFlags f);

class RhiFrameBackend final : public graph::ResourceAllocator, public graph::CommandSink, public graph::GpuTimer {
 public:
  explicit RhiFrameBackend(rhi::Device& device);
  ~RhiFrameBackend() override;

  // Before FrameGraph::execute(): makes sure `pass_count` timers exist for `frame`.
  void begin_frame(std::uint64_t frame, std::uint32_t pass_count);
  // The first submit error of the frame (validation or driver), or success.
  [[nodiscard]] Status take_submit_status();
  // Test hook: false records no barriers, so tests can show the device catches their absence.
  void set_record_barriers(bool on) { record_barriers_ = on; }

  // ResourceAllocator
  Result<std::uint64_t> create_texture(const graph::TextureDesc& desc, graph::TextureUsage usage,
                                       std::string_view debug_name) override;
  Result<std::uint64_t> create_buffer(const graph::BufferDesc& desc, graph::BufferUsage usage,
                                      std::string_view debug_name) override;
  void destroy_texture(std::uint64_t id) override;
  void destroy_buffer(std::uint64_t id) override;

  // CommandSink
  graph::CommandListRef open(std::uint32_t position, std::string_view pass_name,
                             const graph::PassBarriers& barriers) override;
  void submit(std::uint32_t position, graph::CommandListRef list, const graph::PassBarriers& barriers) override;

  // GpuTimer
  void begin_pass(std::uint64_t, std::uint32_t) override {}
  void end_pass(std::uint64_t, std::uint32_t) override {}
  bool read_results(std::uint64_t frame, std::span<double> gpu_ms) override;

 private:
  // Frames of queries in flight before a slot is reused: as many as the graph keeps timings for.
  static constexpr std::uint64_t kTimerFrames = 8;

  rhi::Device& device_;
  std::vector<std::unique_ptr<rhi::CommandList>> lists_;  // by pass position
  std::mutex lists_mutex_;
  std::vector<std::vector<rhi::TimerHandle>> timers_;     // [frame % kTimerFrames][position]
  std::vector<std::uint64_t> timer_frame_;                // which frame each slot holds
  std::uint64_t frame_ = 0;
  Status submit_status_;
  bool record_barriers_ = true;
};

}  // namespace brume::render

// Device: the one door to the GPU. Validates every desc and command list, then hands them to its backend.
//
// The public functions are not virtual: each validates its arguments against the device's resource
// records and capabilities (the validation layer, shared by every backend) and only then calls the
// backend's hook. An invalid call returns an Error with an ErrorCode from errors.hpp and changes
// nothing. All Device functions are called from one thread (the one owning the GL context);
// CommandLists may be recorded anywhere.
//
//   auto dev = rhi::create_null_device({});
//   auto buf = dev->create_buffer({.name = "grid", .size = 1024, .usage = rhi::BufferUsage::storage});
//   rhi::CommandList cl("lpv-propagate");
//   cl.bind_pipeline(pipe); cl.bind_storage_buffer(0, *buf); cl.dispatch(4, 4, 4);
//   BRUME_TRY(dev->submit(cl));
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/base/slot_pool.hpp"
#include "brume/rhi/command_list.hpp"
#include "brume/rhi/errors.hpp"
#include "brume/rhi/types.hpp"
#include "brume/rhi/write_tracker.hpp"

namespace brume::rhi {

// What the validation layer remembers about shaders and pipelines (backends may read it).
struct ShaderInfo {
  std::string name{};
  bool compute = false;
  bool has_geometry = false;
  bool has_fragment = false;
  Uint3 local_size{};
  CpuKernel cpu_kernel{};
  CpuRasterStages cpu_raster{};
};
struct PipelineInfo {
  std::string name{};
  bool compute = false;
  ShaderHandle shader{};
  GraphicsPipelineDesc graphics{};  // name cleared; valid when !compute
};
struct FramebufferInfo {
  std::string name{};
  FramebufferDesc desc{};  // name cleared
  std::uint32_t color_count = 0;
  std::uint32_t width = 0, height = 0;
};
struct TimerInfo {
  std::string name{};
};

class Device {
 public:
  virtual ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  [[nodiscard]] const Capabilities& capabilities() const { return caps_; }
  [[nodiscard]] virtual std::string_view backend_name() const = 0;  // "null", "gl"

  Result<BufferHandle> create_buffer(const BufferDesc& desc);
  Result<TextureHandle> create_texture(const TextureDesc& desc);
  Result<SamplerHandle> create_sampler(const SamplerDesc& desc);
  Result<ShaderHandle> create_shader(const ShaderDesc& desc);
  Result<PipelineHandle> create_graphics_pipeline(const GraphicsPipelineDesc& desc);
  Result<PipelineHandle> create_compute_pipeline(const ComputePipelineDesc& desc);
  Result<FramebufferHandle> create_framebuffer(const FramebufferDesc& desc);
  Result<TimerHandle> create_timer(std::string_view name = {});

  // A stale handle is an error (stale_handle); destroying a resource that a framebuffer or pipeline
  // still uses is allowed, and using that framebuffer/pipeline afterwards fails validation.
  Status destroy(BufferHandle h);
  Status destroy(TextureHandle h);
  Status destroy(SamplerHandle h);
  Status destroy(ShaderHandle h);
  Status destroy(PipelineHandle h);
  Status destroy(FramebufferHandle h);
  Status destroy(TimerHandle h);

  // Immediate transfers, ordered after every list submitted before them.
  Status update_buffer(BufferHandle h, std::uint64_t offset, std::span<const std::byte> data);
  Status update_texture(TextureHandle h, const TextureRegion& region, std::span<const std::byte> data);
  // size 0 = to the end. Blocks until the GPU has written the data.
  Result<std::vector<std::byte>> read_buffer(BufferHandle h, std::uint64_t offset = 0, std::uint64_t size = 0);
  Result<std::vector<std::byte>> read_texture(TextureHandle h, const TextureRegion& region = {});

  // Validates every command, then executes the list; on error nothing of the list is executed.
  Status submit(const CommandList& list);

  // Immediate timer marks, ordered with submits, for timing whole submissions (TimerPool and the
  // frame graph's GpuTimer mark around each pass's submit). Begin twice or end without begin:
  // cmd_timer_state. A timer begun here cannot be begun inside a list until it is ended.
  Status begin_timer(TimerHandle h);
  Status end_timer(TimerHandle h);

  // GPU nanoseconds between the timer's begin and end of its latest submitted use;
  // nullopt while the GPU has not finished it. Null device: 0 once submitted.
  Result<std::optional<std::uint64_t>> timer_result(TimerHandle h);

  // Waits until the GPU finished everything submitted.
  virtual void finish() {}
  // Forget cached API state (GL: bound program, VAO, framebuffer, blend/depth/raster state) after
  // code outside the RHI (e.g. an ImGui backend) issued its own GL calls on the context.
  virtual void invalidate_state_cache() {}

  // nullptr for a stale handle.
  [[nodiscard]] const BufferInfo* buffer_info(BufferHandle h) const { return buffers_.get(h); }
  [[nodiscard]] const TextureInfo* texture_info(TextureHandle h) const { return textures_.get(h); }
  [[nodiscard]] const ShaderInfo* shader_info(ShaderHandle h) const { return shaders_.get(h); }
  [[nodiscard]] const PipelineInfo* pipeline_info(PipelineHandle h) const { return pipelines_.get(h); }
  [[nodiscard]] const FramebufferInfo* framebuffer_info(FramebufferHandle h) const { return framebuffers_.get(h); }
  [[nodiscard]] bool alive(SamplerHandle h) const { return samplers_.contains(h); }
  [[nodiscard]] bool alive(TimerHandle h) const { return timers_.contains(h); }

  // Resolves a region's zero extents against the texture (texture must be alive).
  [[nodiscard]] TextureRegion resolve_region(TextureHandle h, const TextureRegion& region) const;

 protected:
  explicit Device(const Capabilities& caps) : caps_(caps) {}

  // Backend hooks: called only with validated arguments and live handles. A hook that fails
  // (driver error) returns an Error; the validation layer then forgets the new handle.
  virtual Status backend_create(BufferHandle h, const BufferDesc& desc) = 0;
  virtual Status backend_create(TextureHandle h, const TextureDesc& desc) = 0;
  virtual Status backend_create(SamplerHandle h, const SamplerDesc& desc) = 0;
  virtual Status backend_create(ShaderHandle h, const ShaderDesc& desc) = 0;
  virtual Status backend_create(PipelineHandle h, const PipelineInfo& info) = 0;
  virtual Status backend_create(FramebufferHandle h, const FramebufferInfo& info) = 0;
  virtual Status backend_create(TimerHandle h, const TimerInfo& info) = 0;
  virtual void backend_destroy(BufferHandle h) = 0;
  virtual void backend_destroy(TextureHandle h) = 0;
  virtual void backend_destroy(SamplerHandle h) = 0;
  virtual void backend_destroy(ShaderHandle h) = 0;
  virtual void backend_destroy(PipelineHandle h) = 0;
  virtual void backend_destroy(FramebufferHandle h) = 0;
  virtual void backend_destroy(TimerHandle h) = 0;
  virtual Status backend_update_buffer(BufferHandle h, std::uint64_t offset, std::span<const std::byte> data) = 0;
  virtual Status backend_update_texture(TextureHandle h, const TextureRegion& region,
                                        std::span<const std::byte> data) = 0;
  virtual Status backend_read_buffer(BufferHandle h, std::uint64_t offset, std::span<std::byte> out) = 0;
  virtual Status backend_read_texture(TextureHandle h, const TextureRegion& region, std::span<std::byte> out) = 0;
  virtual Status backend_submit(const CommandList& list) = 0;
  virtual Result<std::optional<std::uint64_t>> backend_timer_result(TimerHandle h) = 0;
  virtual Status backend_timer_mark(TimerHandle h, bool end) = 0;

  // Live handle lists in creation order are the backends' business; these give the records.
  [[nodiscard]] const SamplerDesc* sampler_desc(SamplerHandle h) const { return samplers_.get(h); }
  [[nodiscard]] const TimerInfo* timer_info(TimerHandle h) const { return timers_.get(h); }

  // Call from the most-derived destructor: destroys every live resource through the hooks.
  void destroy_all();

 private:
  struct CommandValidator;
  // Checks every command; replays the list's shader stores and barriers into `writes`.
  Status validate(const CommandList& list, WriteTracker& writes) const;

  Capabilities caps_{};
  SlotPool<BufferInfo, BufferTag> buffers_{};
  SlotPool<TextureInfo, TextureTag> textures_{};
  SlotPool<SamplerDesc, SamplerTag> samplers_{};  // name cleared
  SlotPool<ShaderInfo, ShaderTag> shaders_{};
  SlotPool<PipelineInfo, PipelineTag> pipelines_{};
  SlotPool<FramebufferInfo, FramebufferTag> framebuffers_{};
  SlotPool<TimerInfo, TimerTag> timers_{};
  std::vector<bool> timer_submitted_{};  // by index: begun and ended in a submitted list or by marks
  std::vector<bool> timer_open_{};       // by index: begun by begin_timer, not yet ended
  WriteTracker writes_{};                // shader stores of submitted lists not yet behind a barrier
};

// Bytes of a region's host data (region already resolved).
[[nodiscard]] std::uint64_t region_bytes(Format format, const TextureRegion& resolved);
// Extent of mip level `mip` of a dimension (at least 1).
[[nodiscard]] constexpr std::uint32_t mip_extent(std::uint32_t extent, std::uint32_t mip) {
  const std::uint32_t e = mip < 32 ? extent >> mip : 0;
  return e == 0 ? 1 : e;
}

}  // namespace brume::rhi

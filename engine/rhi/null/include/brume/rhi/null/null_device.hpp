// NullDevice: the RHI without a GPU -- validates, records a canonical trace, keeps resources in host memory, runs CPU kernels.
//
// The trace is one text line per created/destroyed resource, transfer and submitted command, with
// handles renamed by creation order ("buf0", "tex3", ...) and inline data replaced by its FNV-1a
// hash, so equal inputs give equal traces whatever the allocation history or thread count.
// Raster draws are recorded and validated; those whose shader carries CPU stages (cpu_raster.hpp)
// are also rasterised into the framebuffer. Dispatches run the shader's CPU kernel over the grid
// with JobSystem::parallel_for (or inline when no job system is given).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "brume/rhi/device.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::rhi {

struct NullDeviceDesc {
  Capabilities capabilities{};           // e.g. {.compute = false} to test fallbacks
  jobs::JobSystem* jobs = nullptr;     // not owned; nullptr = run kernels on the calling thread
  std::uint32_t kernel_grain = 256;    // invocations per parallel_for chunk
  bool record_trace = true;
  // false: draws and dispatches are validated and traced but their CPU stages and kernels do not
  // run (targets keep their clears), for tests of per-frame bookkeeping over many frames.
  bool execute_kernels = true;
};

class NullDevice : public Device {
 public:
  [[nodiscard]] virtual std::string_view trace() const = 0;
  // FNV-1a 64 of trace().
  [[nodiscard]] virtual std::uint64_t trace_hash() const = 0;
  // Forgets the trace text (and the creation-order names stay).
  virtual void clear_trace() = 0;
  [[nodiscard]] virtual std::uint64_t draw_count() const = 0;      // draws submitted so far
  [[nodiscard]] virtual std::uint64_t dispatch_count() const = 0;  // dispatches run so far

 protected:
  using Device::Device;
};

[[nodiscard]] std::unique_ptr<NullDevice> create_null_device(const NullDeviceDesc& desc = {});

// FNV-1a 64 (what traces and tests hash with).
[[nodiscard]] std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t seed = 0xcbf29ce484222325ull);

}  // namespace brume::rhi

// ReferenceDevice: the RHI device a module's reference tool evaluates on, chosen by name, so module tools never see a backend.
//
//   "gl":   a headless OpenGL 4.5 core context through EGL (Mesa llvmpipe in CI) and the GL device
//   "null": the null device, which runs each compute shader's CPU twin
// Errors name the path and why it cannot be opened (no GL in this build, no context).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/rhi/device.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::reference {

class ReferenceDevice {
 public:
  virtual ~ReferenceDevice() = default;
  [[nodiscard]] virtual rhi::Device& device() = 0;
};

// The device paths this build can open ("null" always; "gl" when the GL backend is built).
[[nodiscard]] std::vector<std::string_view> device_paths();

// `jobs` runs the null device's kernels (nullptr: on the caller); it must outlive the device.
[[nodiscard]] Result<std::unique_ptr<ReferenceDevice>> open_reference_device(std::string_view path,
                                                                             jobs::JobSystem* jobs = nullptr);

}  // namespace brume::reference

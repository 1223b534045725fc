// Opening the null or the headless GL device for reference tools.
#include "brume/reference/reference_device.hpp"

#include "brume/reference/reference_error.hpp"
#include "brume/rhi/null/null_device.hpp"

#if defined(BRUME_REFERENCE_WITH_GL)
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#endif

namespace brume::reference {
namespace {

class NullReferenceDevice final : public ReferenceDevice {
 public:
  explicit NullReferenceDevice(jobs::JobSystem* jobs) : device_(rhi::create_null_device({.jobs = jobs})) {}
  rhi::Device& device() override { return *device_; }

 private:
  std::unique_ptr<rhi::NullDevice> device_;
};

#if defined(BRUME_REFERENCE_WITH_GL)
class GlReferenceDevice final : public ReferenceDevice {
 public:
  GlReferenceDevice(std::unique_ptr<gl::HeadlessContext> context, std::unique_ptr<rhi::Device> device)
      : context_(std::move(context)), device_(std::move(device)) {}
  ~GlReferenceDevice() override { device_.reset(); }  // before the context it lives in
  rhi::Device& device() override { return *device_; }

 private:
  std::unique_ptr<gl::HeadlessContext> context_;
  std::unique_ptr<rhi::Device> device_;
};
#endif

}  // namespace

std::vector<std::string_view> device_paths() {
#if defined(BRUME_REFERENCE_WITH_GL)
  return {"gl", "null"};
#else
  return {"null"};
#endif
}

Result<std::unique_ptr<ReferenceDevice>> open_reference_device(std::string_view path, jobs::JobSystem* jobs) {
  if (path == "null") return std::unique_ptr<ReferenceDevice>(std::make_unique<NullReferenceDevice>(jobs));
  if (path == "gl") {
#if defined(BRUME_REFERENCE_WITH_GL)
    auto context = gl::HeadlessContext::create();
    if (!context) return context.error().with_context("--path gl");
    auto device = rhi::create_gl_device({});
    if (!device) return device.error().with_context("--path gl");
    return std::unique_ptr<ReferenceDevice>(
        std::make_unique<GlReferenceDevice>(std::move(*context), std::move(*device)));
#else
    return make_error(ReferenceErrc::device_unavailable, "--path gl: this build has no GL backend (BRUME_WITH_GL=OFF)");
#endif
  }
  return make_error(ReferenceErrc::unknown_device_path, "device path '{}' is not gl or null", path);
}

}  // namespace brume::reference

// run_sandbox: picks the front end (window, headless capture, --info) and the device (GL or null).
#include "sandbox_app.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/scene_summary.hpp"
#include "headless_capture.hpp"
#include "scene_catalog.hpp"
#include "window_app.hpp"

namespace brume::sandbox {
namespace {

bool display_available() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d != nullptr && *d != '\0') || (w != nullptr && *w != '\0');
}

}  // namespace

Status run_sandbox(const CliOptions& o) {
  if (o.info) {
    auto s = load_scene(o.scene, 1);
    BRUME_TRY(s);
    std::printf("%s\n", scene::scene_summary_json(*s).c_str());
    return {};
  }
  jobs::JobSystem jobs({.worker_threads = o.threads});

  if (o.backend == BackendKind::null) {
    auto device = rhi::create_null_device({.jobs = &jobs});
    auto session = SandboxSession::create(o, *device, jobs);
    BRUME_TRY(session);
    return run_capture(o, **session, device.get(), "null");
  }

  // A window when a display exists and no headless run was asked for; otherwise EGL.
  if (!o.headless && display_available()) return run_window(o, jobs);

  auto ctx = gl::HeadlessContext::create();
  if (!ctx) return ctx.error().with_context("OpenGL 4.5 core through headless EGL");
  auto device = rhi::create_gl_device({});
  BRUME_TRY(device);
  auto session = SandboxSession::create(o, **device, jobs);
  BRUME_TRY(session);
  return run_capture(o, **session, nullptr, (*ctx)->renderer());
}

}  // namespace brume::sandbox

// HeadlessContext: an OpenGL 4.5 core context with no window, through EGL (surfaceless on Mesa, EGL device on NVIDIA).
#pragma once

#include <memory>
#include <string>

#include "brume/base/error.hpp"

namespace brume::gl {

struct HeadlessContextDesc {
  int major = 4;
  int minor = 5;
  bool debug = true;  // a debug context, so KHR_debug reports every error with a message
};

class HeadlessContext {
 public:
  // Creates the context, makes it current on the calling thread and loads GL entry points.
  // Fails with a message naming the EGL step that failed (no display, no GL 4.5 core, ...).
  static Result<std::unique_ptr<HeadlessContext>> create(const HeadlessContextDesc& desc = {});

  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  void make_current();
  void release_current();

  [[nodiscard]] const std::string& platform() const { return platform_; }  // "surfaceless", "device"
  [[nodiscard]] const std::string& renderer() const { return renderer_; }  // GL_RENDERER
  [[nodiscard]] const std::string& version() const { return version_; }    // GL_VERSION

 private:
  HeadlessContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_;
  std::string renderer_;
  std::string version_;
};

}  // namespace brume::gl

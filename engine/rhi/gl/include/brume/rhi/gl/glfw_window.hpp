// GlfwWindow: a desktop window with an OpenGL 4.5 core context, for the sandbox (tests use HeadlessContext).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "brume/base/error.hpp"

struct GLFWwindow;

namespace brume::gl {

struct GlfwWindowDesc {
  std::string title = "Brume";
  std::uint32_t width = 1280;
  std::uint32_t height = 720;
  bool vsync = true;
  bool debug = true;  // debug context, KHR_debug output
};

class GlfwWindow {
 public:
  // Creates the window, makes its context current and loads GL. Fails with GLFW's reason
  // (e.g. no DISPLAY) or when the driver cannot make a 4.5 core context.
  static Result<std::unique_ptr<GlfwWindow>> create(const GlfwWindowDesc& desc = {});
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  [[nodiscard]] bool should_close() const;
  void poll_events();
  void swap_buffers();
  void framebuffer_size(std::uint32_t& width, std::uint32_t& height) const;
  [[nodiscard]] GLFWwindow* native() const { return window_; }

 private:
  GlfwWindow() = default;
  GLFWwindow* window_ = nullptr;
};

}  // namespace brume::gl

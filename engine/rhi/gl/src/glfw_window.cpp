// GlfwWindow: GLFW window + GL 4.5 core context, glad loaded through glfwGetProcAddress.
#include "brume/rhi/gl/glfw_window.hpp"

#include <glad/gl.h>

#include <GLFW/glfw3.h>

#include <mutex>

#include "brume/rhi/gl/debug_output.hpp"
#include "brume/rhi/errors.hpp"

namespace brume::gl {

namespace {
std::string g_glfw_error;
void on_glfw_error(int code, const char* text) { g_glfw_error = fmt::format("GLFW error {}: {}", code, text); }
}  // namespace

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::create(const GlfwWindowDesc& desc) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) return make_error(rhi::ErrorCode::gl_context, "GlfwWindow: glfwInit failed: {}", g_glfw_error);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc.debug ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* w = glfwCreateWindow(static_cast<int>(desc.width), static_cast<int>(desc.height), desc.title.c_str(),
                                   nullptr, nullptr);
  if (w == nullptr) {
    glfwTerminate();
    return make_error(rhi::ErrorCode::gl_context, "GlfwWindow '{}' {}x{}: no OpenGL 4.5 core window: {}", desc.title, desc.width, desc.height,
                      g_glfw_error);
  }
  glfwMakeContextCurrent(w);
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress));
  if (version == 0 || GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45) {
    glfwDestroyWindow(w);
    glfwTerminate();
    return make_error(rhi::ErrorCode::gl_context, "GlfwWindow: glad could not load OpenGL 4.5 core entry points");
  }
  glfwSwapInterval(desc.vsync ? 1 : 0);
  if (desc.debug) install_debug_output();
  auto win = std::unique_ptr<GlfwWindow>(new GlfwWindow());
  win->window_ = w;
  return win;
}

GlfwWindow::~GlfwWindow() {
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) != 0; }
void GlfwWindow::poll_events() { glfwPollEvents(); }
void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }
void GlfwWindow::framebuffer_size(std::uint32_t& width, std::uint32_t& height) const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  width = static_cast<std::uint32_t>(w);
  height = static_cast<std::uint32_t>(h);
}

}  // namespace brume::gl

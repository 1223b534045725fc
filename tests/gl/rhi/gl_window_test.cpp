// GlfwWindow: without a display it fails with GLFW's reason; with one (xvfb-run) it gives a GL 4.5 device that presents.
#include <cstdlib>
#include <string>

#include "brume/rhi/gl/glfw_window.hpp"
#include "brume/test/gl_context.hpp"
#include "gl_rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;

TEST_CASE("GlfwWindow: a clear error without DISPLAY, a presenting device with one", "[gl][rhi]") {
  const char* display = std::getenv("DISPLAY");
  // One current context per thread: the suite's EGL context steps aside while the window's is used.
  brume::test::gl_context().release_current();
  auto win = brume::gl::GlfwWindow::create({.title = "brume-rhi-test", .width = 64, .height = 32, .vsync = false});
  if (display == nullptr || *display == '\0') {
    REQUIRE(!win.ok());
    INFO(win.error().message);
    CHECK(win.error().message.find("DISPLAY") != std::string::npos);
    brume::test::gl_context().make_current();
    return;
  }
  REQUIRE(win.ok());
  {
    auto dev = rhi::test::must(create_gl_device({.default_framebuffer = true}));
    CHECK(dev->capabilities().default_framebuffer);
    std::uint32_t w = 0, h = 0;
    (*win)->framebuffer_size(w, h);
    CHECK(w == 64);
    CHECK(h == 32);
    CommandList cl("present");
    RenderPassDesc pass{};
    pass.colors[0] = {LoadOp::clear, {0.1f, 0.2f, 0.3f, 1.0f}};
    cl.begin_render_pass(pass);
    cl.end_render_pass();
    rhi::test::must_submit(*dev, cl);
    (*win)->swap_buffers();
    (*win)->poll_events();
    CHECK(!(*win)->should_close());
  }
  win = Error{};  // destroy the window before giving the headless context back to the suite
  brume::test::gl_context().make_current();
}

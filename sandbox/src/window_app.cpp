// The window loop: path playback or free-fly, the renderer's output presented, ImGui on top.
#include "window_app.hpp"

#include <glad/gl.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <vector>
#include <cstdio>

#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/glfw_window.hpp"
#include "brume/sandbox/sandbox_shaders.hpp"
#include "canvas.hpp"
#include "free_fly_camera.hpp"
#include "sandbox_session.hpp"
#include "ui_panels.hpp"

namespace brume::sandbox {
namespace {

struct Presenter {
  rhi::Device& device;
  render::FullscreenPipeline pass;
  rhi::SamplerHandle sampler;

  ~Presenter() {
    render::destroy_fullscreen_pipeline(device, pass);
    (void)device.destroy(sampler);
  }
  Status present(rhi::TextureHandle texture, std::uint32_t width, std::uint32_t height) {
    rhi::CommandList cl("sandbox-present");
    rhi::RenderPassDesc rp;  // invalid framebuffer: the window's
    rp.colors[0].op = rhi::LoadOp::clear;
    rp.viewport = {0, 0, width, height};
    cl.begin_render_pass(rp);
    cl.bind_pipeline(pass.pipeline);
    cl.bind_texture(0, texture, sampler);
    cl.draw(3);
    cl.end_render_pass();
    return device.submit(cl);
  }
};

// The window as the user sees it (UI included), read back from the back buffer before the swap.
Status save_window_png(const std::string& path, std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> px(std::size_t{w} * h * 4), flipped(px.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, static_cast<GLsizei>(w), static_cast<GLsizei>(h), GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  const std::size_t row = std::size_t{w} * 4;
  for (std::uint32_t y = 0; y < h; ++y) std::memcpy(&flipped[y * row], &px[(h - 1 - y) * row], row);
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  return write_png_rgba8(path, static_cast<int>(w), static_cast<int>(h), flipped.data());
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().WantCaptureMouse) return;
  if (auto* cam = static_cast<FreeFlyCamera*>(glfwGetWindowUserPointer(w))) cam->add_scroll(dy);
}

}  // namespace

Status run_window(const CliOptions& o, jobs::JobSystem& jobs) {
  auto window = gl::GlfwWindow::create(
      {.title = "Brume sandbox - " + o.scene, .width = o.width, .height = o.height, .vsync = !o.frames.has_value()});
  BRUME_TRY(window);
  GLFWwindow* native = (*window)->native();
  auto device = rhi::create_gl_device({.default_framebuffer = true});
  BRUME_TRY(device);
  rhi::Device& dev = **device;
  auto session_r = SandboxSession::create(o, dev, jobs);
  BRUME_TRY(session_r);
  SandboxSession& session = **session_r;

  auto pass = render::create_fullscreen_pipeline(dev, "sandbox-present",
                                                 {shaders::present_frag, shaders::present_frag_files});
  BRUME_TRY(pass);
  auto sampler = dev.create_sampler({.name = "sandbox-present"});
  BRUME_TRY(sampler);
  Presenter presenter{dev, *pass, *sampler};

  FreeFlyCamera fly;
  fly.set_pose(session.path_pose(session.path().path().start_time_s()));
  glfwSetWindowUserPointer(native, &fly);
  glfwSetScrollCallback(native, on_scroll);  // before ImGui, which chains to it

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini written into the user's directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(native, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");

  UiState ui;
  ui.renderer_name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  using Clock = std::chrono::steady_clock;
  auto last = Clock::now();
  double path_t = session.path().path().start_time_s();
  double fps = 0.0, avg_dt = 0.0;
  bool tab_was_down = false, space_was_down = false;
  Status status;
  for (std::uint64_t i = 0; !(*window)->should_close() && (!o.frames || i < *o.frames); ++i) {
    (*window)->poll_events();
    const auto now = Clock::now();
    const double wall_dt = std::chrono::duration<double>(now - last).count();
    last = now;
    // Average the frame time, not the rate: one tiny first interval must not dominate the display.
    avg_dt = avg_dt == 0.0 ? wall_dt : 0.9 * avg_dt + 0.1 * wall_dt;
    fps = 1.0 / std::max(avg_dt, 1e-6);
    ui.frame_ms.push_back(static_cast<float>(wall_dt * 1e3));
    if (ui.frame_ms.size() > 240) ui.frame_ms.pop_front();

    const bool ui_input = ImGui::GetIO().WantCaptureKeyboard || ImGui::GetIO().WantCaptureMouse;
    const bool tab = glfwGetKey(native, GLFW_KEY_TAB) == GLFW_PRESS;
    const bool space = glfwGetKey(native, GLFW_KEY_SPACE) == GLFW_PRESS;
    if (tab && !tab_was_down && !ui_input) {
      ui.free_fly = !ui.free_fly;
      if (ui.free_fly) fly.set_pose(session.path_pose(path_t));
    }
    if (space && !space_was_down && !ui_input) ui.paused = !ui.paused;
    tab_was_down = tab;
    space_was_down = space;

    // With --frames the path advances by the fixed step (reproducible runs); else by wall time.
    const double step = o.frames ? o.dt : wall_dt;
    if (!ui.paused && !ui.free_fly) {
      path_t += step;
      if (path_t > session.path().path().end_time_s()) path_t = session.path().path().start_time_s();
    }
    if (ui.free_fly) fly.update(native, wall_dt, ui_input);
    status = session.render_frame(i, path_t, ui.free_fly ? std::optional<CameraPose>(fly.pose()) : std::nullopt);
    if (!status) break;
    std::uint32_t fw = 0, fh = 0;
    (*window)->framebuffer_size(fw, fh);
    status = presenter.present(session.renderer().output(), fw, fh);
    if (!status) break;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    draw_panels(session, ui, fps);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    dev.invalidate_state_cache();  // ImGui's backend changed GL state behind the device's cache
    if (o.frames && i + 1 == *o.frames && !o.out_dir.empty()) status = save_window_png(o.out_dir + "/window.png", fw, fh);
    if (!status) break;
    (*window)->swap_buffers();
  }
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  if (status && o.frames) std::printf("brume-sandbox: window closed after %u frames\n", *o.frames);
  return status;
}

}  // namespace brume::sandbox

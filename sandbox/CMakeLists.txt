# brume-sandbox: scenes, camera paths, headless capture with a timing report, the windowed viewport with ImGui.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
brume_add_executable(brume-sandbox
  SOURCES src/main.cpp src/cli_options.cpp src/sandbox_app.cpp src/sandbox_session.cpp src/headless_capture.cpp
          src/window_app.cpp src/ui_panels.cpp src/free_fly_camera.cpp src/scene_catalog.cpp src/module_setup.cpp
          src/canvas.cpp src/timing_log.cpp src/progress_bar.cpp
  DEPS brume_airlight_passes brume_render brume_rhi_null brume_rhi_gl brume_scene brume_assets brume_jobs brume_glad glfw
       PkgConfig::IMGUI PkgConfig::STB nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
brume_add_shaders(brume-sandbox NAMESPACE brume::sandbox::shaders HEADER brume/sandbox/sandbox_shaders.hpp
  FILES shaders/present.frag)
install(TARGETS brume-sandbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Renders the airlight paper's figures 8, 9, 11, 12 (docs/airlight/), through the same renderer.
brume_add_executable(brume-airlight-figures
  SOURCES src/figures_main.cpp src/canvas.cpp
  DEPS brume_airlight_passes brume_render brume_rhi_gl brume_scene brume_jobs PkgConfig::STB)

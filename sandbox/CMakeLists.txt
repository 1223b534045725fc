# brume-sandbox: scenes, camera paths, headless capture with a timing report, the windowed viewport with ImGui.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
# The sandbox's code as a library so that tests drive sessions, parameters and captures in-process.
add_library(brume_sandbox_app STATIC
  src/cli_options.cpp src/sandbox_app.cpp src/sandbox_session.cpp src/headless_capture.cpp src/frame_checks.cpp
  src/window_app.cpp src/ui_panels.cpp src/free_fly_camera.cpp src/scene_catalog.cpp src/module_setup.cpp
  src/timing_log.cpp src/progress_bar.cpp src/bound_parameters.cpp src/core_parameters.cpp
  src/parameter_catalog.cpp src/parameter_help.cpp src/parameter_panel.cpp src/sandbox_parameters.cpp
  src/scene_export.cpp)
target_include_directories(brume_sandbox_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(brume_sandbox_app PUBLIC
  brume_airlight_passes brume_light_volumes_passes brume_clouds_passes brume_translucent_brdf_passes brume_sslpv_passes brume_render brume_rhi_null brume_rhi_gl brume_scene brume_assets brume_jobs brume_glad glfw
  brume_figure_kit PkgConfig::IMGUI PkgConfig::STB nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
brume_set_warnings(brume_sandbox_app)
brume_apply_sanitizers(brume_sandbox_app)
brume_add_shaders(brume_sandbox_app NAMESPACE brume::sandbox::shaders HEADER brume/sandbox/sandbox_shaders.hpp
  FILES shaders/present.frag)

brume_add_executable(brume-sandbox SOURCES src/main.cpp DEPS brume_sandbox_app)
install(TARGETS brume-sandbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

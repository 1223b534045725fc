# brume-sandbox: scenes, camera paths, headless capture with a timing report, the windowed viewport.
brume_add_executable(brume-sandbox
  SOURCES src/main.cpp src/cli_options.cpp src/sandbox_app.cpp src/scene_catalog.cpp src/module_setup.cpp
          src/canvas.cpp src/timing_log.cpp src/progress_bar.cpp
  DEPS brume_render brume_rhi_null brume_rhi_gl brume_scene brume_jobs PkgConfig::STB nlohmann_json::nlohmann_json)

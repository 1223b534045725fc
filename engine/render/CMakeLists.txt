# Render layer: extract, FrameView, core passes (G-buffer, lighting, tone map), the module interface.
brume_add_library(brume_render
  SOURCES src/extract.cpp src/frame_view_validation.cpp src/scene_instance.cpp src/gpu_scene.cpp src/rhi_frame_backend.cpp src/framebuffer_cache.cpp src/fullscreen_pass.cpp src/texture_upload.cpp src/deferred_pass.cpp src/renderer.cpp src/core_cpu_kernels.cpp src/module_parameters.cpp src/light_records.cpp
    src/host_targets.cpp src/host_target_passes.cpp
  DEPS brume_graph brume_rhi brume_ecs brume_scene brume_scene_ecs brume_jobs brume_base glm::glm)
brume_add_shaders(brume_render NAMESPACE brume::render::shaders HEADER brume/render/render_shaders.hpp
  FILES shaders/render_common.glsl shaders/gbuffer_common.glsl shaders/gbuffer_inputs.glsl shaders/gbuffer.vert shaders/gbuffer.frag
        shaders/fullscreen.vert shaders/lighting.frag shaders/tonemap.frag shaders/lights.glsl shaders/gbuffer_surface.glsl
        shaders/host_gbuffer.frag shaders/host_composite.frag)
include(${CMAKE_CURRENT_SOURCE_DIR}/shadows.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/lights.cmake)

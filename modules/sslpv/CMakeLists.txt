# brume_sslpv: technique 3 (subsurface light propagation volumes, Borlum et al. 2011), its CPU heart:
# 2-band SH, the transfer matrices by numerical integration, the float propagation kernel, injection math.
brume_add_library(brume_sslpv
  SOURCES src/sh2.cpp src/propagation_matrices.cpp src/lpv_grid.cpp src/lpv_medium.cpp src/lpv_propagator.cpp src/lpv_face_blocking.cpp src/rsm_solid_angle.cpp src/interface_optics.cpp src/lpv_injection.cpp src/sslpv_texel_math.cpp
  DEPS brume_math brume_base brume_jobs)
# sslpv_layout.h is included by C++ and GLSL alike.
target_include_directories(brume_sslpv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/shaders>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/brume/sslpv/shaders>)
install(FILES shaders/sslpv_layout.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brume/sslpv/shaders)

# The module's frame-graph side (SslpvModule: sslpv-rsm, -inject, -propagate, -render), a library of its
# own so the CPU core stays free of the render layer.
if(TARGET brume_render)
  brume_add_library(brume_sslpv_passes
    SOURCES src/sslpv_module.cpp src/sslpv_kernels.cpp src/sslpv_density_medium.cpp src/sslpv_debug_kernel.cpp
    DEPS brume_sslpv brume_render brume_scene brume_jobs)
  brume_add_shaders(brume_sslpv_passes NAMESPACE brume::sslpv::shaders HEADER brume/sslpv/sslpv_shaders.hpp
    FILES shaders/sslpv_common.glsl shaders/sslpv_rsm_blocks.glsl shaders/sslpv_rsm.vert shaders/sslpv_rsm.frag
    shaders/sslpv_inject.comp shaders/sslpv_propagate.comp shaders/sslpv_resolve.comp shaders/sslpv_render.frag shaders/sslpv_debug.frag
    INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
endif()

# brume-sslpv-fig8: the over-dissipation table and pictures (docs/sslpv/fig8*), without and with
# LpvMedium::remove_outside.
if(TARGET brume_figure_kit)
  brume_add_executable(brume-sslpv-fig8 SOURCES tools/sslpv_fig8_main.cpp DEPS brume_sslpv brume_figure_kit)
  # brume-sslpv-gap-leak: light across a one-cell air gap between two slabs (docs/sslpv/gap_leak*).
  brume_add_executable(brume-sslpv-gap-leak SOURCES tools/sslpv_gap_leak_main.cpp DEPS brume_sslpv brume_figure_kit)
  # brume-sslpv-flicker: frame-to-frame change of SSLPV's light in sandbox frame sequences.
  brume_add_executable(brume-sslpv-flicker SOURCES tools/sslpv_flicker_main.cpp DEPS PkgConfig::STB)
endif()

# brume-sslpv-slab-steady: the converged slab against grid resolution, two readouts and two per-step
# absorptions, against the Monte Carlo (docs/subsurface/sslpv_slab_steady.md).
brume_add_executable(brume-sslpv-slab-steady SOURCES tools/sslpv_slab_steady_main.cpp
  DEPS brume_sslpv nlohmann_json::nlohmann_json)
# brume-sslpv-cascade: a coarse grid with a fine one nested inside on the same slab, against one coarse
# and one fine grid (docs/subsurface/sslpv_cascade.md).
brume_add_executable(brume-sslpv-cascade SOURCES tools/sslpv_cascade_main.cpp
  DEPS brume_sslpv nlohmann_json::nlohmann_json)

# brume-sslpv-pictures OUT_DIR: docs/sslpv/subjects.png (statue, thin ear, veined block; behind and side;
# SSLPV off and on) and docs/sslpv/slime_strip.png, on GL (headless).
if(TARGET brume_figure_kit AND TARGET brume_rhi_gl AND TARGET brume_sslpv_passes)
  brume_add_executable(brume-sslpv-pictures SOURCES tools/sslpv_pictures_main.cpp
    DEPS brume_sslpv_passes brume_render brume_rhi_gl brume_scene brume_scene_ecs brume_jobs brume_figure_kit)
endif()

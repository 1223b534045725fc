# GL RHI tests (llvmpipe in CI): rendering, compute, blending, 3-D sampling, depth clamp, MRT, timers, parity with null.
brume_add_test_suite(brume_rhi_gl_tests GL
  SOURCES gl_device_test.cpp gl_render_test.cpp gl_parity_test.cpp gl_window_test.cpp gl_texture_import_test.cpp
  DEPS brume_rhi_gl brume_rhi_null brume_jobs)
brume_add_shaders(brume_rhi_gl_tests NAMESPACE brume::rhi::test_shaders HEADER brume/rhi/test/rhi_test_shaders.hpp
  FILES shaders/parity.comp shaders/fullscreen.vert shaders/gradient.frag shaders/rhi_test_common.glsl
  INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
target_include_directories(brume_rhi_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/shaders)

# clouds-gather on GL against the same frame on the null device (the pass's CPU twin).
if(TARGET brume_clouds_passes)
  brume_add_test_suite(brume_clouds_gl_tests GL SOURCES clouds_gl_test.cpp clouds_low_density_gl_test.cpp
    DEPS brume_clouds_passes brume_render brume_rhi_gl brume_rhi_null brume_scene brume_scene_ecs brume_jobs)
  # The frame and its scene are shared with the null-device suite.
  target_include_directories(brume_clouds_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/clouds)
endif()

# The core lighting on GL (llvmpipe): the 256 point + 32 spot light frame against the direct sum and the null device's frame.
brume_add_test_suite(brume_lights_gl_tests GL SOURCES lights_gl_test.cpp
  DEPS brume_render brume_rhi_gl brume_rhi_null brume_scene_ecs)
# The frame and its reference are shared with the null-device suite.
target_include_directories(brume_lights_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render)

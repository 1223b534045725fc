# The airlight deferred pass on GL, pixel by pixel against the CPU references and the null device's frame.
if(TARGET brume_airlight_passes)
  brume_add_test_suite(brume_airlight_pass_gl_tests GL SOURCES airlight_pass_test.cpp
    DEPS brume_airlight_passes brume_render brume_rhi_gl brume_rhi_null brume_scene)
  # The floor frame and its CPU references are shared with the null-device suite.
  target_include_directories(brume_airlight_pass_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render)
endif()

# SslpvModule on GL: its grids after injection, 8 and 32 steps and its frame against the null device's CPU twins.
if(TARGET brume_sslpv_passes)
  brume_add_test_suite(brume_sslpv_gl_tests GL SOURCES sslpv_gl_test.cpp sslpv_debug_view_gl_test.cpp
    DEPS brume_sslpv_passes brume_render brume_rhi_gl brume_rhi_null brume_scene_ecs)
  # The test frame is shared with the null-device suite.
  target_include_directories(brume_sslpv_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/sslpv)
endif()

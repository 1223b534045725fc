# TranslucentBrdfModule's passes on GL, pixel by pixel against the null device's CPU kernels.
if(TARGET brume_translucent_brdf_passes)
  brume_add_test_suite(brume_translucent_brdf_pass_gl_tests GL SOURCES translucent_brdf_pass_test.cpp
    DEPS brume_translucent_brdf_passes brume_render brume_rhi_gl brume_rhi_null brume_scene brume_jobs)
  # The floor frame is shared with the null-device suite.
  target_include_directories(brume_translucent_brdf_pass_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/translucent_brdf)
endif()

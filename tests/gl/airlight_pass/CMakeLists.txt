# The airlight deferred pass on GL, pixel by pixel against the CPU double-precision reference.
if(TARGET brume_airlight_passes)
  brume_add_test_suite(brume_airlight_pass_gl_tests GL SOURCES airlight_pass_test.cpp
    DEPS brume_airlight_passes brume_render brume_rhi_gl brume_scene)
endif()

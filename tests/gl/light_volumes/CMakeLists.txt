# LightVolumesModule on GL (llvmpipe): the frame against the double reference of its own shadow map, a
# 4096-sample march of the same map, and the null device's frame.
if(TARGET brume_light_volumes_passes AND TARGET brume_rhi_gl)
  brume_add_test_suite(brume_light_volumes_gl_tests GL SOURCES light_volumes_gl_test.cpp light_volumes_depth_test_gl_test.cpp
    DEPS brume_light_volumes_passes brume_airlight_passes brume_render brume_rhi_gl brume_rhi_null brume_scene)
  # The frame and its CPU reference are shared with the null-device suite.
  target_include_directories(brume_light_volumes_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/light_volumes)
endif()

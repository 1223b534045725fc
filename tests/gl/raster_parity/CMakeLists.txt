# The same draws and the same core frame on llvmpipe and on the null device's CPU rasteriser, compared pixel by pixel.
brume_add_test_suite(brume_raster_parity_gl_tests GL SOURCES raster_parity_test.cpp
  DEPS brume_render brume_rhi_gl brume_rhi_null brume_scene_ecs brume_jobs)

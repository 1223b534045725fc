# Context-free RHI tests: the validation catalogue, trace determinism, round trips and CPU kernels on the null device.
brume_add_test_suite(brume_rhi_null_tests
  SOURCES validation_test.cpp trace_test.cpp roundtrip_test.cpp kernel_test.cpp format_test.cpp
  DEPS brume_rhi_null brume_jobs)
# The null device's CPU rasteriser: coverage, depth and interpolation, pipeline state, sampling, determinism.
brume_add_test_suite(brume_rhi_raster_tests
  SOURCES raster_coverage_test.cpp raster_depth_test.cpp raster_state_test.cpp raster_sampling_test.cpp
          raster_determinism_test.cpp
  DEPS brume_rhi_null brume_jobs)

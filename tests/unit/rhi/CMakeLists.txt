# Context-free RHI tests: the validation catalogue, barriers, executors, the error-catalogue mechanism, trace
# determinism, round trips and CPU kernels on the null device.
brume_add_test_suite(brume_rhi_null_tests
  SOURCES validation_test.cpp barrier_test.cpp command_executor_test.cpp error_catalogue_test.cpp trace_test.cpp
          roundtrip_test.cpp kernel_test.cpp format_test.cpp
  DEPS brume_rhi_null brume_jobs)
# An executor missing one command's handler must not compile (the message is visit_command's
# static_assert); the same file with the handler must. Only the front end runs (seconds).
set(_rhi_executor_includes "-I$<JOIN:$<TARGET_PROPERTY:brume_rhi,INTERFACE_INCLUDE_DIRECTORIES>,$<SEMICOLON>-I>")
add_test(NAME rhi/executor_missing_handler
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only "${_rhi_executor_includes}"
          ${CMAKE_CURRENT_SOURCE_DIR}/executor_missing_handler.cpp
  COMMAND_EXPAND_LISTS)
set_tests_properties(rhi/executor_missing_handler PROPERTIES LABELS null
  PASS_REGULAR_EXPRESSION "an operator\\(\\) is missing for some alternative of rhi::Command")
add_test(NAME rhi/executor_complete
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -DBRUME_WITH_BARRIER_HANDLER "${_rhi_executor_includes}"
          ${CMAKE_CURRENT_SOURCE_DIR}/executor_missing_handler.cpp
  COMMAND_EXPAND_LISTS)
set_tests_properties(rhi/executor_complete PROPERTIES LABELS null)
# The null device's CPU rasteriser: coverage, depth and interpolation, pipeline state, sampling (incl. depth comparison), determinism.
brume_add_test_suite(brume_rhi_raster_tests
  SOURCES raster_coverage_test.cpp raster_depth_test.cpp raster_state_test.cpp raster_sampling_test.cpp
          raster_determinism_test.cpp compare_sampling_test.cpp
  DEPS brume_rhi_null brume_jobs)

# Frame graph unit tests: culling, aliasing, validation codes, usages, barriers, execution order, history, blackboard, timings, dot.
brume_add_test_suite(brume_graph_tests
  SOURCES
    aliasing_test.cpp
    barrier_test.cpp
    blackboard_test.cpp
    culling_test.cpp
    dot_export_test.cpp
    execution_test.cpp
    history_test.cpp
    timings_test.cpp
    usage_test.cpp
    validation_test.cpp
  DEPS brume_graph brume_jobs)

# The derived barriers against the null device's missing-barrier check, through the render layer's RhiFrameBackend.
brume_add_test_suite(brume_graph_null_device_tests
  SOURCES graph_null_device_test.cpp
  DEPS brume_render brume_rhi_null)

# The sandbox on the null backend: parameters and --set, export, the timing record, the
# executable's exit codes and determinism, and a 10,000-frame soak.
if(TARGET brume-sandbox)
  brume_add_test_suite(brume_sandbox_null_tests
    SOURCES sandbox_null_test.cpp sandbox_parameters_test.cpp scene_export_test.cpp timing_log_test.cpp
            parameter_parsing_test.cpp probe_module.cpp village_frame_test.cpp bake_report_test.cpp
            scene_animation_test.cpp frame_checks_test.cpp
    DEPS brume_sandbox_app nlohmann_json::nlohmann_json)
  target_compile_definitions(brume_sandbox_null_tests PRIVATE
    BRUME_SANDBOX_EXE="$<TARGET_FILE:brume-sandbox>" BRUME_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
  add_dependencies(brume_sandbox_null_tests brume-sandbox)

  # Its own executable: it replaces the global operator new to count live bytes.
  brume_add_test_suite(brume_sandbox_soak_tests SOURCES soak_test.cpp live_heap_counter.cpp
    DEPS brume_sandbox_app nlohmann_json::nlohmann_json)
  target_compile_definitions(brume_sandbox_soak_tests PRIVATE BRUME_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
endif()

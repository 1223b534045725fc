# The sandbox on the null backend: the same frame graph, no GPU, deterministic trace hashes.
if(TARGET brume-sandbox)
  brume_add_test_suite(brume_sandbox_null_tests SOURCES sandbox_null_test.cpp DEPS nlohmann_json::nlohmann_json)
  target_compile_definitions(brume_sandbox_null_tests PRIVATE
    BRUME_SANDBOX_EXE="$<TARGET_FILE:brume-sandbox>" BRUME_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
  add_dependencies(brume_sandbox_null_tests brume-sandbox)
endif()

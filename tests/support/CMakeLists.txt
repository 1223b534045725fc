# Test helpers shared by every suite: the reference-data loader (tests/data/reference), abort checks,
# mesh volumes.
add_library(brume_test_support STATIC src/reference_data.cpp)
target_include_directories(brume_test_support PUBLIC include)
target_link_libraries(brume_test_support PUBLIC brume_base nlohmann_json::nlohmann_json Catch2::Catch2)
target_compile_definitions(brume_test_support PRIVATE BRUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
brume_set_warnings(brume_test_support)
brume_apply_sanitizers(brume_test_support)

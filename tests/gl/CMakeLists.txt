# GL test support (headless context main) and the GL suites that need a context.
add_library(brume_gl_test_support STATIC support/src/gl_test_main.cpp)
target_include_directories(brume_gl_test_support PUBLIC support/include)
target_link_libraries(brume_gl_test_support PUBLIC brume_rhi_gl brume_glad brume_test_support Catch2::Catch2)
brume_set_warnings(brume_gl_test_support)
brume_apply_sanitizers(brume_gl_test_support)

brume_add_test_suite(brume_gl_smoke_tests GL SOURCES smoke/compute_smoke_test.cpp)
file(GLOB _gl_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${_gl_dirs})
  if(EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()

# Tests: unit/ (no GL context, label null), gl/ (needs one: llvmpipe in CI, label gl), bench/, consumer/,
# docs/ (the READMEs' C++ blocks, compiled).
#
# brume_add_test_suite(<name> SOURCES ... DEPS ... [GL])
#   One Catch2 executable; each TEST_CASE becomes a ctest test. Cases tagged [slow] get the extra
#   label `slow` (ctest -LE slow skips them). GL suites use a main that makes a headless context:
#   without one they exit 77 (ctest: skipped, reason printed) — except when CI=true, where they fail.
include(BrumeCatchTests)
function(brume_add_test_suite name)
  cmake_parse_arguments(ARG "GL" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  brume_set_warnings(${name})
  brume_apply_test_sanitizers(${name})
  # A test driver's own code is setup and assertions; what it measures runs in the libraries, which
  # keep the build type's -O3. -O1 here cut the release compile of four suites' sources by a quarter
  # (34.9 -> 26.2 s of CPU), and the test sources are most of the build.
  if(CMAKE_BUILD_TYPE STREQUAL "Release")
    target_compile_options(${name} PRIVATE -O1)
  endif()
  target_compile_definitions(${name} PRIVATE BRUME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(ARG_GL)
    target_link_libraries(${name} PRIVATE brume_gl_test_support ${ARG_DEPS})
    set(_label gl)
    set(_extra SKIP_RETURN_CODE 77)
  else()
    target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain brume_test_support ${ARG_DEPS})
    set(_label null)
    set(_extra)
  endif()
  brume_catch_discover_tests(${name} LABELS ${_label} PROPERTIES ${_extra})
endfunction()

add_subdirectory(support)
# The reference values are copies of an independently computed set; a changed byte means a number
# the tests trust was edited here (tests/data/reference/README.md).
add_test(NAME data/reference/checksums COMMAND sha256sum --check --strict SHA256SUMS
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/data/reference)
set_tests_properties(data/reference/checksums PROPERTIES LABELS null)
if(BRUME_WITH_GL)
  add_subdirectory(gl)
endif()
file(GLOB _unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(d ${_unit_dirs})
  if(EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
if(BRUME_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
add_subdirectory(docs)
add_subdirectory(consumer)

# brume_catch_discover_tests(<target> LABELS <label>... [PROPERTIES <prop> <value>...])
#
# Registers every TEST_CASE of a Catch2 v2 executable as its own ctest test, after each build of the
# target. Every test gets LABELS; a case tagged [slow] also gets the label `slow`. One listing per
# build instead of one discovery per tag filter: Catch's own catch_discover_tests warns "contains no
# tests" for a filter that matches nothing, which most suites' [slow] filter does.
set(_BRUME_CATCH_ADD_TESTS_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/BrumeCatchAddTests.cmake)

function(brume_catch_discover_tests target)
  cmake_parse_arguments(ARG "" "" "LABELS;PROPERTIES" ${ARGN})
  set(_tests_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_tests.cmake")
  set(_include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  add_custom_command(TARGET ${target} POST_BUILD
    BYPRODUCTS "${_tests_file}"
    COMMAND "${CMAKE_COMMAND}"
      -D "TEST_EXECUTABLE=$<TARGET_FILE:${target}>"
      -D "TEST_WORKING_DIR=${CMAKE_CURRENT_BINARY_DIR}"
      -D "TEST_LABELS=${ARG_LABELS}"
      -D "TEST_PROPERTIES=${ARG_PROPERTIES}"
      -D "CTEST_FILE=${_tests_file}"
      -P "${_BRUME_CATCH_ADD_TESTS_SCRIPT}"
    VERBATIM)
  # Before the first build there is no list: ctest then reports one failing placeholder per suite
  # rather than silently running fewer tests.
  file(WRITE "${_include_file}"
    "if(EXISTS \"${_tests_file}\")\n"
    "  include(\"${_tests_file}\")\n"
    "else()\n"
    "  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${_include_file}")
endfunction()

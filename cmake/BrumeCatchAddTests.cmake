# Script run after a test executable is built (brume_catch_discover_tests): lists its test cases and
# writes the ctest file that adds each one, labelled, with [slow] cases also labelled `slow`.
# Inputs (-D): TEST_EXECUTABLE, TEST_WORKING_DIR, TEST_LABELS, TEST_PROPERTIES, CTEST_FILE.
cmake_minimum_required(VERSION 3.25)  # a -P script starts with every policy OLD (IN_LIST needs NEW)

# Catch2 v2 exits with the number of listed cases (modulo 256), so only a signal or a failure to
# start is an error; the listing itself says whether there are cases.
function(_brume_list_cases spec out_var)
  execute_process(
    COMMAND "${TEST_EXECUTABLE}" ${spec} --list-test-names-only
    OUTPUT_VARIABLE _output
    ERROR_VARIABLE _error
    RESULT_VARIABLE _result
    WORKING_DIRECTORY "${TEST_WORKING_DIR}")
  if(NOT _result MATCHES "^[0-9]+$")
    message(FATAL_ERROR "listing the test cases of ${TEST_EXECUTABLE} failed (${_result}):\n${_output}${_error}")
  endif()
  # CMake lists split at ';' except inside [...]: a ';' in a name would split it, and an unbalanced
  # '[' (as in "[0, 1)") would glue the following names onto it, so ctest entries would match no
  # case. The three characters travel as placeholders and are restored where the script is written.
  string(REPLACE ";" "<brume-semicolon>" _output "${_output}")
  string(REPLACE "[" "<brume-open>" _output "${_output}")
  string(REPLACE "]" "<brume-close>" _output "${_output}")
  string(REPLACE "\n" ";" _lines "${_output}")
  set(_cases)
  foreach(_line IN LISTS _lines)
    if(NOT _line STREQUAL "")
      list(APPEND _cases "${_line}")
    endif()
  endforeach()
  set(${out_var} "${_cases}" PARENT_SCOPE)
endfunction()

function(_brume_restore value out_var)
  string(REPLACE "<brume-semicolon>" ";" value "${value}")
  string(REPLACE "<brume-open>" "[" value "${value}")
  string(REPLACE "<brume-close>" "]" value "${value}")
  set(${out_var} "${value}" PARENT_SCOPE)
endfunction()

# Quotes an argument for the generated script as a bracket argument, which needs no escaping.
function(_brume_quote value out_var)
  set(${out_var} "[==[${value}]==]" PARENT_SCOPE)
endfunction()

if(NOT EXISTS "${TEST_EXECUTABLE}")
  message(FATAL_ERROR "test executable ${TEST_EXECUTABLE} does not exist")
endif()
_brume_list_cases("" _all)
_brume_list_cases("[slow]" _slow)
if(NOT _all)
  message(FATAL_ERROR "${TEST_EXECUTABLE} has no test cases: a suite that checks nothing cannot fail")
endif()

set(_props "")
foreach(_p IN LISTS TEST_PROPERTIES)
  _brume_quote("${_p}" _q)
  string(APPEND _props " ${_q}")
endforeach()

set(_script "")
foreach(_listed IN LISTS _all)
  _brume_restore("${_listed}" _case)
  # Catch2 reads ',' '[' ']' in a test spec as syntax.
  set(_spec "${_case}")
  foreach(_char , [ ])
    string(REPLACE "${_char}" "\\${_char}" _spec "${_spec}")
  endforeach()
  set(_labels ${TEST_LABELS})
  if("${_listed}" IN_LIST _slow)
    list(APPEND _labels slow)
  endif()
  _brume_quote("${_case}" _name)
  _brume_quote("${TEST_EXECUTABLE}" _exe)
  _brume_quote("${_spec}" _spec_q)
  _brume_quote("${TEST_WORKING_DIR}" _wd)
  _brume_quote("${_labels}" _labels_q)
  # --warn NoTests: a spec that matches no case fails (exit 2) instead of passing with nothing run.
  string(APPEND _script "add_test(${_name} ${_exe} ${_spec_q} --warn NoTests)\n")
  string(APPEND _script
    "set_tests_properties(${_name} PROPERTIES WORKING_DIRECTORY ${_wd} LABELS ${_labels_q}${_props})\n")
endforeach()
file(WRITE "${CTEST_FILE}" "${_script}")

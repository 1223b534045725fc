# Unit tests of brume_airlight's CPU reference: reference cases, brute-force ray and hemisphere integrals, regimes.
brume_add_test_suite(brume_airlight_tests
  SOURCES airlight_exact_test.cpp surface_radiance_test.cpp airlight_tabulated_test.cpp
    airlight_params_test.cpp airlight_tables_test.cpp airlight_pixel_test.cpp inscatter_cull_test.cpp
  DEPS brume_airlight)
# The ctest driver of the brume-reference checks, against a stand-in tool (La = 0, NaN, inf verdicts).
add_test(NAME airlight/check-reference-output
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_reference_output_test.py
    ${PROJECT_SOURCE_DIR}/modules/airlight/tools/check_reference_output.py)
set_tests_properties(airlight/check-reference-output PROPERTIES LABELS null)

# Unit tests of brume_airlight's CPU reference: reference cases, brute-force ray and hemisphere integrals, regimes.
brume_add_test_suite(brume_airlight_tests
  SOURCES airlight_exact_test.cpp surface_radiance_test.cpp airlight_tabulated_test.cpp
    airlight_params_test.cpp airlight_tables_test.cpp airlight_pixel_test.cpp
  DEPS brume_airlight)

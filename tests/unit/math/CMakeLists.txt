# Unit tests of brume_math: Legendre closed forms and orthogonality, HG moments, quadrature on closed forms, rng.
brume_add_test_suite(brume_math_tests
  SOURCES legendre_test.cpp hg_phase_test.cpp quadrature_test.cpp rng_test.cpp split_mix64_test.cpp
  DEPS brume_math)

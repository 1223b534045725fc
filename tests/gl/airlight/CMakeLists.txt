# GL tests of the airlight path: airlight_eval.comp on llvmpipe through the RHI, against the reference file and the CPU float path.
if(TARGET brume_airlight_eval AND TARGET brume_rhi_gl)
  brume_add_test_suite(brume_airlight_gl_tests GL SOURCES airlight_gl_test.cpp DEPS brume_airlight_eval brume_rhi_gl)
  # ray_of() and the brute-force integrals are shared with the CPU suite.
  target_include_directories(brume_airlight_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/airlight)
endif()

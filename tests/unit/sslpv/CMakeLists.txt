# Unit tests of brume_sslpv: SH against sphere quadrature, the computed transfer matrices against the
# reference file and closed forms, the float kernel against a double gather, energy, determinism.
brume_add_test_suite(brume_sslpv_tests
  SOURCES sh2_test.cpp propagation_matrices_test.cpp propagate_test.cpp remove_outside_test.cpp injection_test.cpp
  crossing_readout_test.cpp face_blocking_test.cpp
  DEPS brume_sslpv brume_jobs)
# SslpvModule in whole null-device frames: passes only where it applies, the grids against the CPU
# core, determinism over thread counts.
if(TARGET brume_sslpv_passes)
  brume_add_test_suite(brume_sslpv_module_tests
    SOURCES sslpv_module_null_test.cpp sslpv_heterogeneous_test.cpp sslpv_debug_view_test.cpp
    sslpv_flicker_test.cpp
    DEPS brume_sslpv_passes brume_render brume_rhi_null brume_scene_ecs)
endif()

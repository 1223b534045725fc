# Unit tests of brume_translucent_brdf: the dipole against the reference file and quadrature, its
# sampler's histogram, the presets against the published tables, each term of Eq. 4, energy.
brume_add_test_suite(brume_translucent_brdf_tests
  SOURCES dipole_test.cpp dipole_sampler_test.cpp translucent_presets_test.cpp brdf_sss_terms_test.cpp
    dipole_energy_test.cpp cube_light_box_test.cpp
  DEPS brume_translucent_brdf)

# TranslucentBrdfModule's passes on the null device (the CPU kernels through the whole frame).
if(TARGET brume_translucent_brdf_passes)
  brume_add_test_suite(brume_translucent_brdf_module_tests
    SOURCES translucent_brdf_module_test.cpp translucent_brdf_transmission_test.cpp
      translucent_brdf_cube_box_test.cpp
    DEPS brume_translucent_brdf_passes brume_render brume_rhi_null brume_scene brume_jobs)
endif()

# The shared subsurface random walk (tools/subsurface_mc) against exact transport results.
brume_add_test_suite(brume_subsurface_mc_tests
  SOURCES random_walk_test.cpp
  DEPS brume_subsurface_mc brume_translucent_brdf)

# Unit tests of brume_clouds: the diffusion solver against closed forms and tests/data/reference/diffusion.json.
brume_add_test_suite(brume_clouds_tests
  SOURCES slab_test.cpp robin_slab_test.cpp point_source_test.cpp layered_test.cpp solver_test.cpp
    cloud_diffusion_test.cpp problem_json_test.cpp
    direction_bins_test.cpp incident_radiance_test.cpp cloud_bake_test.cpp cloud_gather_test.cpp
    cloud_path_tracer_test.cpp scene_inputs_test.cpp henyey_greenstein_test.cpp
  DEPS brume_clouds brume_clouds_reference brume_jobs)

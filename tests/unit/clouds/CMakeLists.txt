# Unit tests of brume_clouds: the diffusion solver against closed forms and tests/data/reference/diffusion.json.
brume_add_test_suite(brume_clouds_tests
  SOURCES slab_test.cpp robin_slab_test.cpp point_source_test.cpp layered_test.cpp solver_test.cpp
    cloud_diffusion_test.cpp problem_json_test.cpp
    direction_bins_test.cpp incident_radiance_test.cpp cloud_bake_test.cpp cloud_gather_test.cpp
    cloud_path_tracer_test.cpp scene_inputs_test.cpp henyey_greenstein_test.cpp low_density_test.cpp viewing_cube_test.cpp clear_air_test.cpp clear_air_channels_test.cpp
    low_density_gather_test.cpp cube_field_test.cpp
  DEPS brume_clouds brume_clouds_reference brume_jobs)

# CloudsModule on the null device: the clouds-gather pass through the Renderer (thin and opaque
# limits, composition by depth, the bake on the job system, determinism).
if(TARGET brume_clouds_passes)
  brume_add_test_suite(brume_clouds_module_tests SOURCES clouds_module_test.cpp clouds_bake_parameters_test.cpp clouds_low_density_frame_test.cpp
    DEPS brume_clouds_passes brume_render brume_rhi_null brume_scene brume_scene_ecs brume_jobs)
endif()

# Unit tests of brume_light_volumes: the reference file, brute-force integrals along the ray, closed-form
# frusta and shadows against the light-volume mesh, the ray march's convergence.
brume_add_test_suite(brume_light_volumes_tests
  SOURCES lit_interval_test.cpp lit_inscatter_test.cpp directional_inscatter_test.cpp light_volume_mesh_test.cpp
    shadow_march_test.cpp shadow_face_test.cpp light_volume_draw_test.cpp light_volume_index_test.cpp
  DEPS brume_light_volumes)

# LightVolumesModule's passes on the null device against the double reference of the frame's own shadow map.
brume_add_test_suite(brume_light_volumes_module_tests
  SOURCES light_volumes_module_test.cpp light_volumes_method_test.cpp light_volumes_cull_test.cpp
    light_volumes_per_light_test.cpp light_volumes_depth_test_test.cpp
  DEPS brume_light_volumes_passes brume_airlight_passes brume_rhi_null brume_render brume_scene)

# engine/render on the null device: transforms, extract, the frame's passes, determinism.
brume_add_test_suite(brume_render_tests
  SOURCES transforms_test.cpp extract_test.cpp renderer_null_test.cpp
  DEPS brume_render brume_airlight_passes brume_rhi_null brume_scene_ecs)

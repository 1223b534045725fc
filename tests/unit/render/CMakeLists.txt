# engine/render on the null device: transforms, extract, the frame's passes, determinism.
brume_add_test_suite(brume_render_tests
  SOURCES transforms_test.cpp extract_test.cpp renderer_null_test.cpp texture_upload_test.cpp deferred_pass_test.cpp
    airlight_parameters_test.cpp airlight_null_frame_test.cpp surface_light_list_test.cpp
  DEPS brume_render brume_airlight_passes brume_rhi_null brume_scene_ecs)
# A whole Renderer frame on the null device: pixels from the core passes' CPU twins, deterministic for any thread count.
brume_add_test_suite(brume_render_frame_tests
  SOURCES null_frame_image_test.cpp
  DEPS brume_render brume_rhi_null brume_scene_ecs)
# The composition order: every subset of stage writers, their order, and the radiance they compose.
brume_add_test_suite(brume_render_composition_tests
  SOURCES composition_test.cpp
  DEPS brume_render brume_rhi_null brume_scene_ecs)
# Shadow maps: the light matrices, the lookup's CPU twin, the depth passes on the null device.
brume_add_test_suite(brume_shadow_tests
  SOURCES shadow_fit_test.cpp shadow_null_test.cpp
  DEPS brume_render brume_rhi_null brume_scene_ecs)
target_include_directories(brume_shadow_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/render/src)
# Many lights: cull radii and their bounds, tile lists against an exhaustive per-pixel test, null frames of every light type.
brume_add_test_suite(brume_light_tests
  SOURCES light_cull_test.cpp light_frame_test.cpp light_module_test.cpp gbuffer_surface_test.cpp
  DEPS brume_render brume_rhi_null brume_scene_ecs)
# Embedding: two renderers side by side, a host scheduler's threads, the host's log sink.
brume_add_test_suite(brume_embedding_tests
  SOURCES embedding_test.cpp
  DEPS brume_render brume_airlight_passes brume_rhi_null brume_scene_ecs)
target_include_directories(brume_embedding_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/jobs)
# A host-filled FrameView: the boundary check of every column, and the same frame as the registry's.
brume_add_test_suite(brume_host_frame_view_tests
  SOURCES frame_view_validation_test.cpp host_frame_view_test.cpp ${PROJECT_SOURCE_DIR}/sandbox/minimal_host/host_world.cpp
  DEPS Brume::brume)
target_include_directories(brume_host_frame_view_tests PRIVATE ${PROJECT_SOURCE_DIR}/sandbox/minimal_host)
# Host-target mode: media and clouds composited into the host's own colour, reading its depth.
brume_add_test_suite(brume_host_targets_tests
  SOURCES host_targets_test.cpp
  DEPS Brume::brume)

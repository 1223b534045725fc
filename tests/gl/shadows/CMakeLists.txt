# Shadow maps on llvmpipe: GL's depth comparison against rhi::sample_compare, maps against the null device's, the GLSL lookup against ray casting.
brume_add_test_suite(brume_shadow_gl_tests GL SOURCES shadow_gl_test.cpp
  DEPS brume_render brume_rhi_gl brume_rhi_null brume_scene brume_jobs)
brume_add_shaders(brume_shadow_gl_tests NAMESPACE brume::shadow_test::shaders HEADER brume/shadow_test/probe_shaders.hpp
  FILES shadow_probe.comp compare_probe.comp)
# The shadow test scene, harness and ray caster are shared with the null-device suite.
target_include_directories(brume_shadow_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render ${PROJECT_SOURCE_DIR}/engine/render/src)
# brume-shadow-bias: acne and peter-panning per receiver offset on the cathedral and atrium (writes docs/render/shadow_bias.md).
brume_add_executable(brume-shadow-bias SOURCES shadow_bias_main.cpp
  DEPS brume_render brume_rhi_null brume_scene brume_scene_ecs brume_figure_kit brume_jobs)
target_include_directories(brume-shadow-bias PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render ${PROJECT_SOURCE_DIR}/engine/render/src)
# brume-shadow-picture: a scene's direct light times the shadow maps' visibility (the pictures in docs/render/shadows.md).
brume_add_executable(brume-shadow-picture SOURCES shadow_picture_main.cpp
  DEPS brume_render brume_rhi_null brume_scene brume_scene_ecs brume_figure_kit brume_jobs)
target_include_directories(brume-shadow-picture PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/render ${PROJECT_SOURCE_DIR}/engine/render/src)

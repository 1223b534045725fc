# Unit tests of engine/scene: component validation, SceneData, the pavilion builder, camera paths.
brume_add_test_suite(brume_scene_tests
  SOURCES components_test.cpp scene_data_test.cpp pavilion_test.cpp camera_path_test.cpp camera_path_json_test.cpp slime_test.cpp cloudscape_test.cpp builders_test.cpp
  DEPS brume_scene nlohmann_json::nlohmann_json)
if(TARGET brume_scene_ecs)
  brume_add_test_suite(brume_scene_ecs_tests
    SOURCES instantiate_test.cpp
    DEPS brume_scene_ecs nlohmann_json::nlohmann_json)
endif()

# Unit tests of engine/assets: glTF round trips, Draco, accessor decoding, every error path.
brume_add_test_suite(brume_assets_tests
  SOURCES gltf_roundtrip_test.cpp gltf_draco_test.cpp gltf_accessor_test.cpp gltf_errors_test.cpp light_units_test.cpp
  DEPS brume_assets brume_scene nlohmann_json::nlohmann_json)

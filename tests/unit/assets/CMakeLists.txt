# Unit tests of engine/assets: glTF round trips, Draco, accessor decoding, every error path.
brume_add_test_suite(brume_assets_tests
  SOURCES gltf_roundtrip_test.cpp gltf_draco_test.cpp gltf_accessor_test.cpp gltf_errors_test.cpp light_units_test.cpp
    gltf_light_shadow_test.cpp gltf_translucent_preset_test.cpp gltf_lpv_volume_test.cpp
  DEPS brume_assets brume_scene nlohmann_json::nlohmann_json)

# The Khronos glTF Validator (tools/gltf-validator, installed by tools/setup-debian.sh) on every file
# the writer produces from the project's scenes: any error or warning fails; infos are listed.
add_executable(brume-test-export-scenes export_scenes_main.cpp)
target_link_libraries(brume-test-export-scenes PRIVATE brume_assets brume_scene)
brume_set_warnings(brume-test-export-scenes)
brume_apply_sanitizers(brume-test-export-scenes)
set(_exported_glb ${CMAKE_CURRENT_BINARY_DIR}/exported_glb)
add_test(NAME assets/gltf-validator/export COMMAND brume-test-export-scenes ${_exported_glb})
set_tests_properties(assets/gltf-validator/export PROPERTIES LABELS null FIXTURES_SETUP brume_exported_glb)
find_program(BRUME_NODE_EXECUTABLE NAMES node nodejs)
if(BRUME_NODE_EXECUTABLE)
  add_test(NAME assets/gltf-validator
    COMMAND ${BRUME_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gltf-validator/validate.js ${_exported_glb})
else()
  # No node: the check fails and says how to get it, rather than silently not running.
  add_test(NAME assets/gltf-validator
    COMMAND sh -c "echo 'node not found: run tools/setup-debian.sh (Node.js and tools/gltf-validator)'; exit 1")
endif()
set_tests_properties(assets/gltf-validator PROPERTIES LABELS null FIXTURES_REQUIRED brume_exported_glb)

// Error codes of engine/scene (component validation, scene graphs, camera path files), stable for tests.
#pragma once

namespace brume::scene {

enum class SceneErrc : int {
  invalid_component = 4000,   // a component field is out of range or not finite
  invalid_scene = 4001,       // a SceneData index or hierarchy is inconsistent
  camera_path_syntax = 4010,  // a camera path file is not valid JSON
  camera_path_invalid = 4011, // a key is missing, has the wrong type or an invalid value
  io = 4020,                  // a file could not be read or written
};

[[nodiscard]] constexpr int code(SceneErrc e) { return static_cast<int>(e); }

}  // namespace brume::scene

// Error codes of engine/scene (component validation, scene graphs, camera path files), stable for tests.
#pragma once

#include "brume/base/error_catalogue.hpp"

namespace brume::scene {

// X(name, code, description); the scene's row of brume/base/error_ranges.hpp is 4000-4099.
#define BRUME_SCENE_ERRORS(X)                                                              \
  X(invalid_component, 4000, "a component field is out of range or not finite")           \
  X(invalid_scene, 4001, "a SceneData index or hierarchy is inconsistent")                \
  X(camera_path_syntax, 4010, "a camera path file is not valid JSON")                     \
  X(camera_path_invalid, 4011, "a key is missing, has the wrong type or an invalid value") \
  X(io, 4020, "a file could not be read or written")                                     \
  X(unknown_preset, 4030, "no translucent material preset has this name")

BRUME_ERROR_CATALOGUE(SceneErrc, scene, BRUME_SCENE_ERRORS);

[[nodiscard]] constexpr int code(SceneErrc e) { return static_cast<int>(e); }

}  // namespace brume::scene

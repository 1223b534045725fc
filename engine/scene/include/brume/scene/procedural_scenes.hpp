// The procedural scenes by name: one list for every tool that offers them (sandbox --scene, the
// glTF export check, the builder tests), so a new builder is added in one place.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

struct ProceduralScene {
  std::string_view name;  // the SceneData's name too
  SceneData (*build)(std::uint64_t seed);
  CameraPath (*camera_path)();
};

// pavilion, atrium, cathedral, translucent, slime, cloudscape (engine/scene/README.md); the first is
// the sandbox's default.
[[nodiscard]] std::span<const ProceduralScene> procedural_scenes();

// nullptr when no procedural scene has that name.
[[nodiscard]] const ProceduralScene* find_procedural_scene(std::string_view name);

}  // namespace brume::scene

// The `atrium` procedural scene: a two-storey colonnaded courtyard (Sponza-like), open to the
// sky, lit by the sun, the sky and two torches.
#pragma once

#include <cstdint>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

inline constexpr float kAtriumHalfX = 8.0f;   // courtyard: 16 m x 24 m inside the colonnades
inline constexpr float kAtriumHalfZ = 12.0f;
inline constexpr float kAtriumStorey = 5.0f;  // storey height

[[nodiscard]] SceneData build_atrium(std::uint64_t seed = 1);
[[nodiscard]] CameraPath atrium_camera_path();

}  // namespace brume::scene

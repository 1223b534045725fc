// The `cage` procedural scene: a shadowed point light inside a cage of vertical bars on a floor, in
// fog, so the bars' shadows cut the fog into radial shafts (a light-volume picture).
#pragma once

#include <cstdint>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

inline constexpr float kCageRadius = 1.2f;       // m, the bars' circle
inline constexpr float kCageHeight = 2.4f;       // m
inline constexpr float kCageLightHeight = 1.2f;  // m, the lamp at the cage's centre
inline constexpr int kCageBars = 20;

[[nodiscard]] SceneData build_cage(std::uint64_t seed = 1);
// One turn round the cage, 24 s, outside the bars.
[[nodiscard]] CameraPath cage_camera_path();

}  // namespace brume::scene

// The `pavilion` procedural scene: an open, roofed pavilion in fog with four hanging lanterns
// (point lights) and a few pumpkins: the airlight paper's setting and the sandbox's default scene.
#pragma once

#include <cstdint>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

// Pavilion layout, metres (y up, the pavilion centred on the origin).
inline constexpr float kPavilionHalfSize = 6.0f;     // columns stand on a 12 m square
inline constexpr float kPavilionColumnHeight = 4.0f;
inline constexpr float kPavilionLanternHeight = 3.0f;  // lantern centres
inline constexpr float kPavilionLanternOffset = 3.0f;  // lanterns at (+-3, 3, +-3)

// Deterministic in `seed` (pumpkin count, placement, sizes, lantern tints); ~20-30K triangles.
[[nodiscard]] SceneData build_pavilion(std::uint64_t seed = 1);

// The default "gameplay-like" path: walk in from outside, stop and look up at a lantern, stroll
// between the pumpkins, step out and orbit the pavilion. C1 in position (no non_c1_keyframes).
[[nodiscard]] CameraPath pavilion_camera_path();

}  // namespace brume::scene

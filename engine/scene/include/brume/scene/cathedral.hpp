// The `cathedral` procedural scene: a nave with tall windows in one wall, a strong sun outside
// them and a spot light from above, in a light haze (the light-volume paper's god rays).
#pragma once

#include <cstdint>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

inline constexpr float kNaveHalfWidth = 6.0f;   // x
inline constexpr float kNaveHalfLength = 20.0f; // z
inline constexpr float kNaveHeight = 18.0f;
inline constexpr int kNaveWindows = 6;          // in the +x wall

[[nodiscard]] SceneData build_cathedral(std::uint64_t seed = 1);
[[nodiscard]] CameraPath cathedral_camera_path();

}  // namespace brume::scene

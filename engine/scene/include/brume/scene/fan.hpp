// The `fan` procedural scene: a spot light shining down through the blades of a ceiling fan into
// fog, so the blades cut the cone into slatted shafts (a light-volume picture). The blades sit on
// their own node ("fan-blades", a child of the hub); fan_blades_rotation gives its rotation at a time.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

inline constexpr float kFanHeight = 4.0f;        // m, the blades' plane
inline constexpr float kFanRadius = 1.6f;        // m, blade tips
inline constexpr float kFanLightHeight = 6.5f;   // m, the spot light above the blades
inline constexpr int kFanBlades = 5;
inline constexpr double kFanTurnsPerSecond = 0.25;

// The blades' rotation about +Y at `time_s` (kFanTurnsPerSecond, anticlockwise seen from above).
[[nodiscard]] glm::quat fan_blades_rotation(double time_s);

[[nodiscard]] SceneData build_fan(std::uint64_t seed = 1);
// One orbit round the fan, 20 s, low and looking up at the blades.
[[nodiscard]] CameraPath fan_camera_path();

}  // namespace brume::scene

// CameraPath: keyframes and the segments between them (the data of a camera path file, format v1).
//
// Segment i runs from keyframes[i] to keyframes[i+1]. Units: seconds, metres, degrees (fov).
// Orientations are camera-to-world rotations of a camera looking down -Z with +Y up.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::scene {

inline constexpr int kCameraPathVersion = 1;

enum class SegmentType { spline, constant_speed, orbit, walk, fly, hold };
enum class Ease { none, in, out, in_out };

struct CameraKeyframe {
  double time_s = 0.0;
  glm::dvec3 position_m{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // from look_at when has_look_at
  bool has_look_at = false;
  glm::dvec3 look_at_m{0.0, 0.0, -1.0};
  double fov_deg = 60.0;  // vertical
};

struct CameraSegment {
  SegmentType type = SegmentType::spline;
  Ease ease = Ease::none;
  // orbit
  glm::dvec3 center_m{0.0};
  bool clockwise = false;  // seen from above (+Y)
  int turns = 0;           // extra full revolutions
  // walk
  double step_length_m = 0.7;
  double bob_amplitude_m = 0.03;
  bool face_forward = true;  // false: orientation from the keyframes (strafing when they look sideways)
};

struct CameraPath {
  std::vector<CameraKeyframe> keyframes;
  std::vector<CameraSegment> segments;  // keyframes.size() - 1 entries

  [[nodiscard]] double start_time_s() const { return keyframes.empty() ? 0.0 : keyframes.front().time_s; }
  [[nodiscard]] double end_time_s() const { return keyframes.empty() ? 0.0 : keyframes.back().time_s; }
};

[[nodiscard]] const char* to_string(SegmentType t);
[[nodiscard]] const char* to_string(Ease e);

// Camera-to-world rotation of a camera at `eye` looking at `target` with +Y up (+Z up when
// looking straight up or down).
[[nodiscard]] glm::dquat look_at_rotation(glm::dvec3 eye, glm::dvec3 target);

// At least 2 keyframes, strictly increasing times, finite values, fov in (0, 180), segment count,
// hold segments between equal positions, look_at != position, walk steps > 0. Names the element.
[[nodiscard]] Status validate(const CameraPath& p);

// Keyframes where the position is not C1 by construction (velocity may jump there): see
// engine/scene/README.md "Continuity". Empty for every shipped default path.
[[nodiscard]] std::vector<std::size_t> non_c1_keyframes(const CameraPath& p);

}  // namespace brume::scene

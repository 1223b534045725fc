// Camera: a perspective camera looking down its node's local -Z with +Y up (the glTF convention).
#pragma once

#include "brume/base/error.hpp"

namespace brume::scene {

struct Camera {
  float vertical_fov_rad = 1.0471976f;  // 60 degrees
  float near_m = 0.05f;
  float far_m = 500.0f;
  float aspect_ratio = 0.0f;  // width / height; 0 = take the viewport's
};

// 0 < fov < pi, 0 < near < far (far finite), aspect >= 0.
[[nodiscard]] Status validate(const Camera& c);

}  // namespace brume::scene

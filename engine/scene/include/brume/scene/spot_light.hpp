// SpotLight: a point emitter restricted to a cone around its node's local -Z (glTF convention).
#pragma once

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/scene/light_shadow.hpp"

namespace brume::scene {

struct SpotLight {
  glm::vec3 intensity_w_per_sr{0.0f};  // on the axis, linear RGB
  float range_m = 0.0f;                // 0 = unbounded
  float inner_cone_rad = 0.0f;         // full intensity inside this half-angle
  float outer_cone_rad = 0.7853982f;   // zero outside this half-angle (pi/4, glTF's default)
  LightShadow shadow{};  // off by default
};

// As PointLight, plus 0 <= inner < outer <= pi/2.
[[nodiscard]] Status validate(const SpotLight& l);

}  // namespace brume::scene

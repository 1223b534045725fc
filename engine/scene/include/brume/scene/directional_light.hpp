// DirectionalLight: a distant emitter (sun) shining along its node's local -Z; irradiance per RGB.
//
// glTF gives illuminance in lux; engine/assets converts E[W/m^2] = E[lx] / 683.
#pragma once

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/scene/light_shadow.hpp"

namespace brume::scene {

struct DirectionalLight {
  glm::vec3 irradiance_w_per_m2{0.0f};  // on a surface facing the light, linear RGB
  float angular_radius_rad = 0.0f;      // 0 = a true point at infinity; the sun is ~0.00465
  LightShadow shadow{};  // off by default
};

// Irradiance finite and >= 0, angular radius in [0, pi/2), shadow as validate(LightShadow).
[[nodiscard]] Status validate(const DirectionalLight& l);

}  // namespace brume::scene

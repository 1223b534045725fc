// PointLight: an isotropic point emitter at its node's origin; radiometric intensity per RGB channel.
//
// glTF's KHR_lights_punctual gives candela; engine/assets converts with the luminous efficacy
// kLumensPerWatt (683 lm/W): I[W/sr] = I[cd] / 683 (engine/assets/README.md).
#pragma once

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/scene/light_shadow.hpp"

namespace brume::scene {

struct PointLight {
  glm::vec3 intensity_w_per_sr{0.0f};  // radiant intensity, linear RGB
  float range_m = 0.0f;                // 0 = unbounded (inverse-square falloff everywhere)
  LightShadow shadow{};  // off by default
};

// Intensity finite and >= 0 per channel, range finite and >= 0, shadow as validate(LightShadow).
[[nodiscard]] Status validate(const PointLight& l);

}  // namespace brume::scene

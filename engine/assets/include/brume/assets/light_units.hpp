// Photometric <-> radiometric conversion used for KHR_lights_punctual (glTF gives cd and lx).
//
// Brume's lights are radiometric (W/sr, W/m^2). glTF's intensities are photometric; we convert
// with the maximum luminous efficacy, 683 lm/W (the definition of the candela at 555 nm):
//   I[W/sr] = color * I[cd] / 683,   E[W/m^2] = color * E[lx] / 683.
// This treats every channel as if it were 555 nm light, so a glTF light of 683 cd has
// 1 W/sr per unit of colour: simple, invertible, and what the exporter writes back.
#pragma once

#include <glm/vec3.hpp>

namespace brume::assets {

inline constexpr double kLumensPerWatt = 683.0;

// Radiometric RGB from glTF's (colour, photometric intensity).
[[nodiscard]] glm::vec3 gltf_to_radiometric(const double colour[3], double photometric);

// glTF's (colour with max channel 1, photometric intensity) from radiometric RGB; exact inverse
// of gltf_to_radiometric for floats (the product max * 683 is exact in double).
void radiometric_to_gltf(glm::vec3 radiometric, double colour[3], double* photometric);

}  // namespace brume::assets

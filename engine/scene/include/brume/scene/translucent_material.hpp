// TranslucentMaterial: subsurface parameters of a material (jade, marble, skin), per RGB channel.
//
// The first block mirrors KHR_materials_transmission / _ior / _volume; the second is Brume's
// own (the BRUME_translucent glTF extension). Without BRUME_translucent, engine/assets derives
// sigma_a from the volume extension (defaults_from_volume) and leaves sigma_s' at 0.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <limits>

#include "brume/base/error.hpp"

namespace brume::scene {

struct TranslucentMaterial {
  float transmission = 0.0f;  // KHR_materials_transmission transmissionFactor, [0, 1]
  float ior = 1.5f;           // eta, KHR_materials_ior, >= 1
  float thickness_m = 0.0f;   // KHR_materials_volume thicknessFactor, >= 0
  float attenuation_distance_m = std::numeric_limits<float>::infinity();  // > 0, inf = none
  glm::vec3 attenuation_color{1.0f};  // in [0, 1]

  glm::vec3 sigma_a_per_m{0.0f};            // absorption coefficient, >= 0
  glm::vec3 sigma_s_reduced_per_m{0.0f};    // reduced scattering sigma_s (1 - g), >= 0
  float g = 0.0f;                           // phase asymmetry, (-1, 1)
  std::int32_t density_grid = -1;           // SceneData::grids index scaling sigma; -1 = homogeneous
};

// Beer-Lambert absorption that KHR_materials_volume defines: white light becomes
// attenuation_color after attenuation_distance, so sigma_a = -ln(c) / d (0 when d is infinite).
[[nodiscard]] glm::vec3 sigma_a_from_volume(glm::vec3 attenuation_color, float attenuation_distance_m);

[[nodiscard]] Status validate(const TranslucentMaterial& m);

}  // namespace brume::scene

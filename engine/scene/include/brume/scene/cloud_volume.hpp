// CloudVolume: a box of cloud whose droplet density comes from a DensityGrid (SceneData::grids).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {

struct CloudVolume {
  glm::vec3 bounds_min_m{0.0f};
  glm::vec3 bounds_max_m{0.0f};
  std::int32_t density_grid = -1;         // index into SceneData::grids; required
  float extinction_per_m = 0.05f;         // kappa_t where the grid value is 1 (grid is unitless)
  float albedo = 0.99f;                   // water droplets barely absorb in the visible
  float g = 0.85f;                        // strong forward Mie peak of ~10 um droplets
};

// Bounds ordered, extinction finite >= 0, albedo in [0,1], |g| < 1 (grid index checked by SceneData).
[[nodiscard]] Status validate(const CloudVolume& v);

}  // namespace brume::scene

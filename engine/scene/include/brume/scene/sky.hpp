// Sky: the scene's sky dome radiance (what lights a cloud or fog from every direction but the sun).
#pragma once

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {

// Radiance blends from horizon_radiance at the horizon to zenith_radiance straight up
// (linear in the sine of the elevation); below the horizon it is the horizon value.
struct Sky {
  glm::vec3 zenith_radiance_w_per_m2_sr{0.0f};
  glm::vec3 horizon_radiance_w_per_m2_sr{0.0f};
};

[[nodiscard]] Status validate(const Sky& s);

}  // namespace brume::scene

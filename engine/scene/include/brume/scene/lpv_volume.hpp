// LpvVolume: the box a light propagation volume (SSLPV) covers, and its grid resolution.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {

struct LpvVolume {
  glm::vec3 bounds_min_m{-8.0f};
  glm::vec3 bounds_max_m{8.0f};
  std::uint32_t resolution[3] = {32, 32, 32};  // cells per axis, 1..512
  std::uint32_t propagation_iterations = 8;    // 1..256
};

[[nodiscard]] Status validate(const LpvVolume& v);

}  // namespace brume::scene

// CloudCamera: a pinhole camera for the CPU gather and the Monte Carlo ground truth (pixel centres, row 0 at the top).
#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::clouds {

struct CloudCamera {
  glm::dvec3 position_m{0.0};
  glm::dvec3 forward{0.0, 0.0, -1.0};  // unit view direction
  glm::dvec3 up{0.0, 1.0, 0.0};        // not parallel to forward
  double vertical_fov_rad = 0.8;       // (0, pi)
  std::uint32_t width = 160;
  std::uint32_t height = 120;
};

// Errors name the field: forward unit, up not parallel to it, fov in (0, pi), sizes in [1, 8192].
[[nodiscard]] Status validate(const CloudCamera& c);

// Unit direction through the centre of pixel (x, y).
[[nodiscard]] glm::dvec3 pixel_direction(const CloudCamera& c, double x, double y);

}  // namespace brume::clouds

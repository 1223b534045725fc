// CloudCamera validation and pixel rays.
#include "brume/clouds/cloud_camera.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"

namespace brume::clouds {

Status validate(const CloudCamera& c) {
  const auto err = code(CloudsErrc::invalid_camera);
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(c.position_m[a])) return make_error(err, "cloud camera: position_m: not finite along {}", "xyz"[a]);
  if (!(std::abs(glm::length(c.forward) - 1.0) <= 1e-6))
    return make_error(err, "cloud camera: forward: ({}, {}, {}) (must be a unit vector)", c.forward.x, c.forward.y, c.forward.z);
  const glm::dvec3 side = glm::cross(c.forward, c.up);
  if (!(glm::length(side) > 1e-6))
    return make_error(err, "cloud camera: up: ({}, {}, {}) (must be finite and not parallel to forward)", c.up.x, c.up.y, c.up.z);
  if (!(c.vertical_fov_rad > 0.0 && c.vertical_fov_rad < std::numbers::pi))
    return make_error(err, "cloud camera: vertical_fov_rad: {} (must be in (0, pi))", c.vertical_fov_rad);
  if (c.width < 1 || c.width > 8192) return make_error(err, "cloud camera: width: {} (must be in [1, 8192])", c.width);
  if (c.height < 1 || c.height > 8192) return make_error(err, "cloud camera: height: {} (must be in [1, 8192])", c.height);
  return {};
}

glm::dvec3 pixel_direction(const CloudCamera& c, double x, double y) {
  const glm::dvec3 right = glm::normalize(glm::cross(c.forward, c.up));
  const glm::dvec3 up = glm::cross(right, c.forward);
  const double t = std::tan(0.5 * c.vertical_fov_rad);
  const double aspect = static_cast<double>(c.width) / static_cast<double>(c.height);
  const double sx = (2.0 * (x + 0.5) / c.width - 1.0) * t * aspect;
  const double sy = (1.0 - 2.0 * (y + 0.5) / c.height) * t;
  return glm::normalize(c.forward + sx * right + sy * up);
}

}  // namespace brume::clouds

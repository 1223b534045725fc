// CloudLighting: one colour channel of the light that reaches a cloud: the sun (a direction and an
// irradiance) and the sky dome (zenith / horizon radiance, scene::Sky's model).
#pragma once

#include <array>
#include <cstddef>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/direction_bins.hpp"

namespace brume::scene {
struct DirectionalLight;
struct Sky;
}  // namespace brume::scene

namespace brume::clouds {

struct CloudLighting {
  glm::dvec3 sun_travel{0.0, -1.0, 0.0};  // unit direction the sunlight travels in
  double sun_irradiance = 0.0;            // W/m^2 on a surface facing the sun
  double sky_zenith = 0.0;                // W m^-2 sr^-1 looking straight up
  double sky_horizon = 0.0;               // W m^-2 sr^-1 looking at (and below) the horizon
  glm::dvec3 up{0.0, 1.0, 0.0};           // unit; the scene's up axis
};

// Errors name the field: sun_travel and up must be unit (to 1e-6), the rest finite and >= 0.
[[nodiscard]] Status validate(const CloudLighting& l);

// Sky radiance seen looking along `look` (unit): scene::Sky's blend, linear in the sine of the
// elevation, the horizon value below the horizon.
[[nodiscard]] double sky_radiance(const CloudLighting& l, const glm::dvec3& look);

// The sky's mean radiance over each bin, for light TRAVELLING in the bin's directions (so seen
// looking the opposite way). Averaged over the same subcells as the bins' moments.
[[nodiscard]] std::array<double, kDirectionBins> binned_sky(const CloudLighting& l);

// Channel c (0 r, 1 g, 2 b) of the scene's sun and sky; sun_travel is the light node's -Z in world
// space (render's extract computes it). Validated.
[[nodiscard]] Result<CloudLighting> lighting_channel(const scene::DirectionalLight& sun, const glm::dvec3& sun_travel,
                                                     const scene::Sky& sky, int channel,
                                                     const glm::dvec3& up = glm::dvec3(0.0, 1.0, 0.0));

}  // namespace brume::clouds

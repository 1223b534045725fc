// CloudLighting: validation, the sky model and its 96-bin averages.
#include "brume/clouds/cloud_lighting.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/sky.hpp"

namespace brume::clouds {

namespace {

bool unit(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::abs(glm::length(v) - 1.0) <= 1e-6;
}

bool non_negative(double v) { return std::isfinite(v) && v >= 0.0; }

// Subcells per bin side for the sky averages: the blend is smooth, so 16 x 16 midpoints per bin
// are far below the binning's own error.
constexpr int kSkySubcells = 16;

}  // namespace

Status validate(const CloudLighting& l) {
  const auto err = code(CloudsErrc::invalid_lighting);
  if (!unit(l.sun_travel))
    return make_error(err, "cloud lighting: sun_travel: ({}, {}, {}) (must be a unit vector)", l.sun_travel.x,
                      l.sun_travel.y, l.sun_travel.z);
  if (!unit(l.up)) return make_error(err, "cloud lighting: up: ({}, {}, {}) (must be a unit vector)", l.up.x, l.up.y, l.up.z);
  if (!non_negative(l.sun_irradiance))
    return make_error(err, "cloud lighting: sun_irradiance: {} (must be finite and >= 0)", l.sun_irradiance);
  if (!non_negative(l.sky_zenith)) return make_error(err, "cloud lighting: sky_zenith: {} (must be finite and >= 0)", l.sky_zenith);
  if (!non_negative(l.sky_horizon))
    return make_error(err, "cloud lighting: sky_horizon: {} (must be finite and >= 0)", l.sky_horizon);
  return {};
}

double sky_radiance(const CloudLighting& l, const glm::dvec3& look) {
  const double sin_elevation = std::clamp(glm::dot(look, l.up), 0.0, 1.0);
  return l.sky_horizon + (l.sky_zenith - l.sky_horizon) * sin_elevation;
}

std::array<double, kDirectionBins> binned_sky(const CloudLighting& l) {
  std::array<double, kDirectionBins> out{};
  for (const DirectionBin& b : direction_bins()) {
    const double s0 = equal_angle_boundary(b.s), s1 = equal_angle_boundary(b.s + 1);
    const double t0 = equal_angle_boundary(b.t), t1 = equal_angle_boundary(b.t + 1);
    double sum = 0.0, w = 0.0;
    for (int j = 0; j < kSkySubcells; ++j) {
      for (int i = 0; i < kSkySubcells; ++i) {
        const double a0 = s0 + (s1 - s0) * i / kSkySubcells, a1 = s0 + (s1 - s0) * (i + 1) / kSkySubcells;
        const double c0 = t0 + (t1 - t0) * j / kSkySubcells, c1 = t0 + (t1 - t0) * (j + 1) / kSkySubcells;
        const double omega = cube_face_solid_angle(a0, a1, c0, c1);
        const glm::dvec3 travel = glm::normalize(cube_face_point(b.face, 0.5 * (a0 + a1), 0.5 * (c0 + c1)));
        sum += omega * sky_radiance(l, -travel);
        w += omega;
      }
    }
    out[static_cast<std::size_t>(b.face * 16 + b.t * 4 + b.s)] = sum / w;
  }
  return out;
}

Result<CloudLighting> lighting_channel(const scene::DirectionalLight& sun, const glm::dvec3& sun_travel,
                                       const scene::Sky& sky, int channel, const glm::dvec3& up) {
  if (channel < 0 || channel > 2)
    return make_error(code(CloudsErrc::invalid_lighting), "cloud lighting: channel: {} (must be 0, 1 or 2)", channel);
  if (auto s = scene::validate(sun); !s.ok()) return s.error().with_context("cloud lighting: DirectionalLight");
  if (auto s = scene::validate(sky); !s.ok()) return s.error().with_context("cloud lighting: Sky");
  CloudLighting l;
  l.sun_travel = sun_travel;
  l.sun_irradiance = sun.irradiance_w_per_m2[channel];
  l.sky_zenith = sky.zenith_radiance_w_per_m2_sr[channel];
  l.sky_horizon = sky.horizon_radiance_w_per_m2_sr[channel];
  l.up = up;
  BRUME_TRY(validate(l));
  return l;
}

}  // namespace brume::clouds

// Reduced incident radiance: parallel-ray Beer's-law walks per direction, Q0 / Q1 / sun per voxel.
#include "brume/clouds/incident_radiance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/grid_traversal.hpp"

namespace brume::clouds {

namespace {

// Mean of e^{-x} over [0, tau] relative to its start: (1 - e^{-tau}) / tau, series near 0.
double mean_decay(double tau) { return tau > 1e-4 ? -std::expm1(-tau) / tau : 1.0 - tau * (0.5 - tau / 6.0); }

// Directions walked at once: each needs its own per-voxel buffer.
constexpr std::size_t kBatch = 8;

}  // namespace

Status validate(const IncidentRadianceSettings& s) {
  if (!std::isfinite(s.rays_per_voxel) || s.rays_per_voxel < 1.5)
    return make_error(code(CloudsErrc::invalid_settings), "incident radiance: rays_per_voxel: {} (must be finite and >= 1.5)",
                      s.rays_per_voxel);
  return {};
}

std::vector<double> voxel_transmittance(const CloudMedium& m, const glm::dvec3& travel, const IncidentRadianceSettings& s) {
  const std::size_t n = m.voxel_count();
  std::vector<double> length(n, 0.0), weighted(n, 0.0);
  // The ray plane's axes: u normal to travel and to the box axis least aligned with it.
  const glm::dvec3 a = glm::abs(travel);
  const glm::dvec3 axis = (a.x <= a.y && a.x <= a.z) ? glm::dvec3(1, 0, 0) : (a.y <= a.z ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1));
  const glm::dvec3 u = glm::normalize(glm::cross(travel, axis));
  const glm::dvec3 v = glm::cross(travel, u);
  double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0, v1 = -u0, w0 = u0;
  const glm::dvec3 ext = m.extent_m();
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p = m.origin_m + ext * glm::dvec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    u0 = std::min(u0, glm::dot(p, u));
    u1 = std::max(u1, glm::dot(p, u));
    v0 = std::min(v0, glm::dot(p, v));
    v1 = std::max(v1, glm::dot(p, v));
    w0 = std::min(w0, glm::dot(p, travel));
  }
  const double h = std::min({m.spacing_m.x, m.spacing_m.y, m.spacing_m.z});
  const double spacing = h / s.rays_per_voxel;
  const auto nu = static_cast<std::size_t>(std::ceil((u1 - u0) / spacing));
  const auto nv = static_cast<std::size_t>(std::ceil((v1 - v0) / spacing));
  const double start = w0 - h;  // a plane in front of the whole box
  const double far = glm::length(ext) + 2.0 * h;
  for (std::size_t j = 0; j < nv; ++j) {
    for (std::size_t i = 0; i < nu; ++i) {
      const glm::dvec3 origin = u * (u0 + (static_cast<double>(i) + 0.5) * spacing) +
                                v * (v0 + (static_cast<double>(j) + 0.5) * spacing) + travel * start;
      double T = 1.0;
      traverse_grid(m, origin, travel, far, [&](std::size_t vox, double t0, double t1) {
        const double l = t1 - t0;
        const double tau = static_cast<double>(m.extinction[vox]) * l;
        length[vox] += l;
        weighted[vox] += l * T * mean_decay(tau);
        T *= std::exp(-tau);
        return true;
      });
    }
  }
  std::vector<double> out(n, 0.0);
  for (std::uint32_t z = 0; z < m.size[2]; ++z) {
    for (std::uint32_t y = 0; y < m.size[1]; ++y) {
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const std::size_t i = m.index(x, y, z);
        if (length[i] > 0.0) {
          out[i] = weighted[i] / length[i];
        } else {
          // No ray crossed this voxel (only possible through rounding at a grazing edge): its
          // centre's point value, by a walk back towards the light.
          out[i] = std::exp(-optical_depth(m, m.voxel_centre_m(x, y, z), -travel, far));
        }
      }
    }
  }
  return out;
}

Result<std::vector<IncidentRadiance>> compute_incident_radiance_channels(const CloudMedium& m,
                                                                         std::span<const CloudLighting> channels,
                                                                         const IncidentRadianceSettings& s,
                                                                         const jobs::ParallelFor& parallel) {
  BRUME_TRY(validate(m));
  BRUME_TRY(validate(s));
  if (channels.empty())
    return make_error(code(CloudsErrc::invalid_lighting), "incident radiance: no lighting channel given");
  for (std::size_t c = 0; c < channels.size(); ++c) {
    BRUME_TRY(validate(channels[c]));
    if (channels[c].sun_travel != channels[0].sun_travel || channels[c].up != channels[0].up)
      return make_error(code(CloudsErrc::invalid_lighting),
                        "incident radiance: channel {}: sun_travel and up must equal channel 0's (one geometry)", c);
  }
  const std::size_t nc = channels.size();
  const auto& bins = direction_bins();
  std::vector<std::array<double, kDirectionBins>> sky(nc);
  for (std::size_t c = 0; c < nc; ++c) sky[c] = binned_sky(channels[c]);
  // The directions that carry light in some channel: the sun first, then every sky bin.
  struct Light {
    glm::dvec3 travel;
    std::vector<double> power;       // per channel, sphere-integrated radiance: E for the sun, L_j W_j for a bin
    std::vector<glm::dvec3> moment;  // per channel, E omega_s or L_j m_j
    bool sun;
  };
  std::vector<Light> lights;
  const glm::dvec3 sun_travel = channels[0].sun_travel;
  if (std::any_of(channels.begin(), channels.end(), [](const CloudLighting& l) { return l.sun_irradiance > 0.0; })) {
    Light L{sun_travel, {}, {}, true};
    for (const CloudLighting& l : channels) {
      L.power.push_back(l.sun_irradiance);
      L.moment.push_back(l.sun_irradiance * sun_travel);
    }
    lights.push_back(std::move(L));
  }
  for (std::size_t j = 0; j < kDirectionBins; ++j) {
    if (std::none_of(sky.begin(), sky.end(), [&](const auto& k) { return k[j] > 0.0; })) continue;
    Light L{bins[j].direction, {}, {}, false};
    for (std::size_t c = 0; c < nc; ++c) {
      L.power.push_back(sky[c][j] * bins[j].solid_angle);
      L.moment.push_back(sky[c][j] * bins[j].moment);
    }
    lights.push_back(std::move(L));
  }
  const std::size_t n = m.voxel_count();
  std::vector<std::vector<double>> q0(nc, std::vector<double>(n, 0.0)), sky0(nc, std::vector<double>(n, 0.0));
  std::vector<std::vector<glm::dvec3>> q1(nc, std::vector<glm::dvec3>(n, glm::dvec3(0.0)));
  std::vector<std::vector<glm::dvec3>> sky1(nc, std::vector<glm::dvec3>(n, glm::dvec3(0.0)));
  std::vector<IncidentRadiance> out(nc);
  std::vector<float> sun_transmittance(n, 0.0f);
  std::vector<std::vector<double>> batch(kBatch);
  for (std::size_t first = 0; first < lights.size(); first += kBatch) {
    const std::size_t count = std::min(kBatch, lights.size() - first);
    parallel(static_cast<std::uint32_t>(count), 1, [&](std::uint32_t b0, std::uint32_t b1) {
      for (std::uint32_t b = b0; b < b1; ++b) batch[b] = voxel_transmittance(m, lights[first + b].travel, s);
    });
    // Voxel by voxel in light order: the sums do not depend on which thread walked what.
    for (std::size_t b = 0; b < count; ++b) {
      const Light& L = lights[first + b];
      const std::vector<double>& T = batch[b];
      for (std::size_t c = 0; c < nc; ++c) {
        for (std::size_t i = 0; i < n; ++i) {
          q0[c][i] += L.power[c] * T[i];
          q1[c][i] += L.moment[c] * T[i];
        }
        if (!L.sun) {
          for (std::size_t i = 0; i < n; ++i) {
            sky0[c][i] += L.power[c] * T[i];
            sky1[c][i] += L.moment[c] * T[i];
          }
        }
      }
      if (L.sun) {
        for (std::size_t i = 0; i < n; ++i) sun_transmittance[i] = static_cast<float>(T[i]);
      }
    }
    if (s.progress) s.progress(static_cast<double>(first + count) / static_cast<double>(lights.size()));
  }
  const double scale = m.albedo / (4.0 * std::numbers::pi);
  for (std::size_t c = 0; c < nc; ++c) {
    IncidentRadiance& o = out[c];
    o.sun_transmittance = sun_transmittance;
    o.q0.resize(n);
    o.q1.resize(n);
    o.sky_mean.resize(n);
    o.sky_flux.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double k = scale * static_cast<double>(m.extinction[i]);
      o.q0[i] = static_cast<float>(k * q0[c][i]);
      o.q1[i] = glm::vec3(k * m.g * q1[c][i]);
      o.sky_mean[i] = static_cast<float>(sky0[c][i] / (4.0 * std::numbers::pi));
      o.sky_flux[i] = glm::vec3(sky1[c][i] / (4.0 * std::numbers::pi));
    }
  }
  return out;
}

Result<IncidentRadiance> compute_incident_radiance(const CloudMedium& m, const CloudLighting& l,
                                                   const IncidentRadianceSettings& s, const jobs::ParallelFor& parallel) {
  auto r = compute_incident_radiance_channels(m, std::span<const CloudLighting>(&l, 1), s, parallel);
  if (!r.ok()) return r.error();
  return std::move(r.value()[0]);
}

}  // namespace brume::clouds

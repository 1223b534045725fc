// Reduced incident radiance (Max et al. 2004, step 2): the sun and the 96 sky bins attenuated
// through the cloud by Beer's law, and per voxel the first-scattered source Q0, Q1 and the sun's
// transmittance.
//
// For each direction, a lattice of parallel rays (spacing = smallest voxel edge / rays_per_voxel,
// on the plane normal to the direction) walks the grid voxel by voxel. Along a segment of
// length l in a voxel of extinction kappa the ray's mean transmittance is exact,
// T_in (1 - e^{-kappa l}) / (kappa l), and a voxel's value is the mean over its segments weighted
// by their lengths (the paper's weighting): the voxel average of the transmittance, up to how
// well the rays sample the voxel's volume. The sun is its own, exact direction (binning it would
// smear the only sharp light there is); the sky uses each bin's mean direction and mean radiance.
//
// With L_j the sky's mean radiance in bin j (solid angle W_j, first moment m_j), T_j the
// voxel-average transmittance along bin j, E the sun's irradiance and T_s its transmittance:
//   Q0 = a kappa / (4 pi) (sum_j L_j W_j T_j + E T_s)
//   Q1 = a kappa g / (4 pi) (sum_j L_j T_j m_j + E T_s omega_s)
// (the first-scattered source S(omega) = a kappa int p(omega . omega') L_ri(omega') d omega'
// averaged over the sphere and its first moment, with int p(omega . omega') omega d omega = g omega'),
// the Q0, Q1 of cloud_diffusion.hpp's equation.
#pragma once

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"
#include "brume/jobs/parallel_for.hpp"

namespace brume::clouds {

struct IncidentRadianceSettings {
  // Rays per smallest voxel edge. Above sqrt(2) every voxel is crossed by at least one ray (a
  // voxel's shadow on the ray plane contains a disk of half its smallest edge).
  double rays_per_voxel = 2.0;
  // The same for the sky bins. A bin stands for 0.13 sr (about 20 degrees across) by its mean
  // direction, which displaces its light by ~0.17 of the path length across the cloud: far more
  // than a finer lattice would resolve, so the bins take the coarsest lattice that still crosses
  // every voxel (the sun, the one sharp light, keeps rays_per_voxel).
  double sky_rays_per_voxel = 1.5;
  // Called on the calling thread after each direction with the fraction walked (0, 1]; empty: none.
  std::function<void(double fraction)> progress;
};

struct IncidentRadiance {
  std::vector<float> q0;                 // W m^-3 sr^-1 per voxel
  std::vector<glm::vec3> q1;             // W m^-3 sr^-1 per voxel
  std::vector<float> sun_transmittance;  // voxel-average transmittance of the sunlight; direct sun = E T
  // The reduced sky radiance's moments, for the gather's single scattering of the sky:
  // R0 = sum_j L_j W_j T_j / (4 pi) (its sphere average) and R1 = sum_j L_j T_j m_j / (4 pi), so
  // the reduced sky is about R0 + 3 R1 . omega and its in-scattering a kappa (R0 + 3 g R1 . omega).
  std::vector<float> sky_mean;
  std::vector<glm::vec3> sky_flux;
};

// Errors: rays_per_voxel or sky_rays_per_voxel not finite or < 1.5 (named), and validate(medium), validate(lighting).
[[nodiscard]] Status validate(const IncidentRadianceSettings& s);

// Voxel-average transmittance of light entering the box with radiance 1 and travelling along
// `travel` (unit). Deterministic: one direction is one serial walk.
[[nodiscard]] std::vector<double> voxel_transmittance(const CloudMedium& m, const glm::dvec3& travel,
                                                      const IncidentRadianceSettings& s);

// One direction at a time, its rays in parallel through `parallel` (serial without one) in a fixed
// number of row groups that every voxel sums in a fixed order, then its directions in a fixed
// order: the result is bit-identical for every thread count.
[[nodiscard]] Result<IncidentRadiance> compute_incident_radiance(const CloudMedium& m, const CloudLighting& l,
                                                                 const IncidentRadianceSettings& s,
                                                                 const jobs::ParallelFor& parallel = {});

// Several colour channels of one geometry (every channel's sun_travel and up equal, else an error
// naming the channel): each direction is walked once and its transmittance weighted per channel,
// so three channels cost one walk. Channel c's result equals compute_incident_radiance(channels[c])
// to rounding (a channel dark in a direction another lights adds exact zeros).
[[nodiscard]] Result<std::vector<IncidentRadiance>> compute_incident_radiance_channels(
    const CloudMedium& m, std::span<const CloudLighting> channels, const IncidentRadianceSettings& s,
    const jobs::ParallelFor& parallel = {});

}  // namespace brume::clouds

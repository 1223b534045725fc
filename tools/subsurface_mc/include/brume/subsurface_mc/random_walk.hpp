// Ground truth for subsurface transport: an analogue Monte Carlo random walk of photons through a
// homogeneous medium (sigma_s, sigma_a, Henyey-Greenstein g) behind a smooth dielectric boundary
// of relative index eta (Fresnel reflection and refraction, total internal reflection). Neutral
// of any technique: the translucent-BRDF and SSLPV modules both compare against it.
//
// Deterministic: photon i draws from its own counter-based stream (seed, i), and every tally is an
// integer count, so results are bit-identical across runs and for any number of threads (each
// thread walks a contiguous range of photon indices; the counts are summed).
// Lengths are in the unit of 1/sigma.
#pragma once

#include <cstdint>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::subsurface_mc {

#define BRUME_SUBSURFACE_MC_ERRORS(X) \
  X(bad_walk, 9170, "a random-walk medium, geometry or photon count is not valid")
BRUME_ERROR_CATALOGUE(SubsurfaceMcErrc, tools, BRUME_SUBSURFACE_MC_ERRORS);

struct Medium {
  double sigma_s;  // scattering (not reduced), >= 0
  double sigma_a;  // absorption, >= 0; sigma_s + sigma_a > 0
  double g;        // HG asymmetry, (-1, 1)
  double eta;      // medium index over the outside's, [1, 3]
};
[[nodiscard]] Status validate(const Medium& m);

// A semi-infinite medium z < 0 lit at the origin by a pencil beam at normal incidence. Only the
// light that enters counts (the beam's Fresnel reflection at entry is left out, as the dipole's Rd
// leaves it out): the tallies are fractions of the entering flux.
struct SlabSettings {
  std::uint64_t photons = 100000;
  std::uint64_t seed = 1;
  double r_max = 10.0;           // radial histogram of exit points out to r_max ...
  std::uint32_t r_bins = 50;     // ... in equal-width annuli
  std::uint32_t max_events = 1000000;  // a photon still inside after this many scatterings is counted as lost
  std::uint32_t threads = 1;           // 1..256
  // Radiance tally: exits whose direction is within acos(exit_cone_cos) of the outward normal.
  double exit_cone_cos = 0.70710678118654752;  // (0, 1); 45 degrees
};

struct SlabResult {
  double reflectance = 0.0;         // fraction of entering flux that leaves through z = 0
  double reflectance_single = 0.0;  // ... after exactly one scattering
  double absorbed = 0.0;
  double lost = 0.0;                // cut by max_events
  double reflectance_std_error = 0.0;  // standard error of `reflectance` (per-photon variance / sqrt(N))
  std::vector<double> rd_r;         // Rd(r) per annulus: flux fraction / annulus area (1/length^2)
  std::vector<double> r_mid;        // annulus midpoints
  // pi times the mean radiance of the exits inside the cone, per unit entering flux: the exits
  // there over the cone's share of a Lambertian exit, sin^2 of its half-angle. Equals
  // `reflectance` when the exit is Lambertian; what a camera near the normal sees, times pi.
  double reflectance_cone = 0.0;
  double reflectance_cone_single = 0.0;
  double reflectance_cone_std_error = 0.0;
};
[[nodiscard]] Result<SlabResult> walk_slab(const Medium& m, const SlabSettings& s);

// A sphere of radius R centred at the origin, lit by a uniform directional light travelling along
// -z (from +z). Photons arrive uniformly over the sphere's projected disc; the Fresnel-reflected
// share at entry is tallied apart. Exits are binned by the polar angle theta of the exit point
// (theta = 0 faces the light), each bin's flux divided by its area: radiant exitance per unit
// incident irradiance.
struct SphereSettings {
  std::uint64_t photons = 100000;
  std::uint64_t seed = 1;
  double radius = 1.0;
  std::uint32_t theta_bins = 18;
  std::uint32_t max_events = 1000000;
  std::uint32_t threads = 1;                   // 1..256
  double exit_cone_cos = 0.70710678118654752;  // the radiance tally's cone, as SlabSettings
};

struct SphereResult {
  double specular = 0.0;     // fraction of the incident flux reflected at entry
  double transmitted_out = 0.0;  // fraction that entered and left again (anywhere)
  double absorbed = 0.0;
  double lost = 0.0;
  std::vector<double> theta_mid;   // bin centres (radians)
  std::vector<double> exitance;    // exiting flux per area / incident irradiance, per theta bin
  std::vector<double> exitance_single;     // ... of the photons that scattered exactly once
  std::vector<double> exitance_std_error;  // one standard error of `exitance` (binomial count)
  // pi times the mean radiance of the exits within the cone about the normal, per bin and unit
  // incident irradiance (as SlabResult::reflectance_cone): equals `exitance` for a Lambertian exit.
  std::vector<double> exitance_cone;
  std::vector<double> exitance_cone_single;
  std::vector<double> exitance_cone_std_error;
};
[[nodiscard]] Result<SphereResult> walk_sphere(const Medium& m, const SphereSettings& s);

}  // namespace brume::subsurface_mc

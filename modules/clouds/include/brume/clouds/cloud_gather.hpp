// The final gather on the CPU (Max et al. 2004, step 5, dense part): per pixel, a ray march over
// the voxels that adds, with the view ray's exact transmittance,
//   single scattering of the attenuated sun with the true phase: a kappa p_HG(omega_s . omega) E T_s
//   single scattering of the reduced sky, from its first two moments: a kappa (R0 + 3 g R1 . omega)
//   (the sky is smooth, so its P1 part is what HG's convolution keeps; clamped at 0)
//   the diffusion's in-scattering:  a kappa int p (I0 + I1 . omega') d omega' = a kappa (I0 + 3 g J . omega)
//                                    (the J term optional, see GatherSettings)
// (omega: the direction the light travels, towards the camera) and the sky behind, attenuated.
// The diffusion's I0 covers all orders from the first on, so its in-scattering is orders 2 and
// up, and the reduced light (sun and sky) scattered once completes the picture.
// I0 and J are interpolated trilinearly between dense voxel centres (weights renormalised over the
// dense ones), only inside dense voxels; T_s trilinearly between all voxel centres. Each voxel
// segment is split into `substeps` pieces whose transmittance is exact; the source is taken at
// each piece's midpoint.
//
// Not here yet: the low-density (Poisson / i-fold HG convolution) segments and the clear-air
// iteration; a voxel below the bake's threshold gets single scattering only.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_camera.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"
#include "brume/jobs/parallel_for.hpp"

namespace brume::clouds {

struct GatherSettings {
  bool single_scattering = true;  // of the sun and of the sky
  bool diffusion = true;
  // The diffusion's anisotropic part 3 g J . omega (clamped: I0 + I1 . omega goes negative where
  // the flux is strong against I0). Off by default, by measurement: with g = 0.85 the first-
  // scattered light near a face is so forward-peaked that J points into the cloud there, and
  // seen from outside the term darkens the face (the uniform-sky furnace, exact answer 1: 0.49 ..
  // 0.54 with it, 0.85 .. 0.87 without; against the Monte Carlo ground truth a bias of -50% with
  // it, -16% without; cloud_gather_test.cpp, docs/clouds/README.md).
  bool diffusion_first_moment = false;
  bool sky_background = true;
  std::uint32_t substeps = 4;  // per voxel segment, [1, 64]
};

struct CloudImage {
  std::uint32_t width = 0, height = 0;
  std::vector<float> radiance;       // W m^-2 sr^-1, row 0 at the top
  std::vector<float> transmittance;  // of the view ray through the whole box
};

[[nodiscard]] Status validate(const GatherSettings& s);

// One colour channel of the baked fields the gather reads, per voxel (views into CloudBakes).
struct GatherChannel {
  double sun_irradiance = 0.0;         // W/m^2 facing the sun
  std::span<const float> i0;           // the diffusion's I0 (0 in clear air)
  std::span<const glm::vec3> flux;     // J; read only when diffusion_first_moment is set
  std::span<const float> sky_mean;     // R0
  std::span<const glm::vec3> sky_flux; // R1
};

// What every channel shares: the medium, the sun's direction and transmittance, the dense mask.
// The grey medium makes T_s and the mask the same in every channel.
struct GatherFields {
  const CloudMedium* medium = nullptr;
  glm::dvec3 sun_travel{0.0, -1.0, 0.0};
  std::span<const float> sun_transmittance;
  std::span<const std::uint8_t> dense;
  std::array<GatherChannel, 3> channels{};
  std::uint32_t channel_count = 1;  // [1, 3]
};

struct RayGather {
  std::array<double, 3> radiance{};  // the cloud's in-scattered radiance towards the origin, per channel
  double transmittance = 1.0;        // of the ray through the cloud over [0, t_max]
  double entry_t = std::numeric_limits<double>::infinity();  // where the ray enters the box (inf: misses)
};

// The fields of one bake (channel 0 only), for one-channel gathers.
[[nodiscard]] GatherFields gather_fields(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake);

// The per-pixel march of the gather over [0, t_max] of the ray origin + t dir (dir unit), without
// the sky behind: the one implementation of the gather's arithmetic, shared by gather_cloud, the
// clouds-gather pass's CPU twin and the tests. Deterministic: one serial walk.
[[nodiscard]] RayGather gather_ray(const GatherFields& f, const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                                   const GatherSettings& s);

// The bake must be of this medium (its arrays sized to it). Rows in parallel; every pixel is one
// serial march, so the image is bit-identical for every thread count.
[[nodiscard]] Result<CloudImage> gather_cloud(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake,
                                              const CloudCamera& camera, const GatherSettings& s,
                                              const jobs::ParallelFor& parallel = {});

}  // namespace brume::clouds

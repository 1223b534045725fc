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
// Low-density segments (GatherSettings::low_density, the paper's border correction): a voxel of
// optical depth tau = kappa * (its smallest edge) below low_density_below is thin, one below
// low_density_below + low_density_blend partly (weight w falls linearly from 1 to 0 across the
// band). A maximal run of consecutive voxels with kappa > 0 and w > 0 along the ray is one
// segment, of optical depth D; its light is that of cloud_low_density.hpp from the viewing cube
// at its optical-depth midpoint c (render_viewing_cube: the cloud's own dense gather and the sky):
//   V = sum_{i>=1} q_i a^i C_i  +  sum_{i>=2} q_i a^i p_{g^i}(sun . w) E T_s(c)
// (the sun is a delta in the cube, so its orders are exact; its first order stays the march's
// exact single scattering). V leaves the segment towards the eye; spread over the segment as the
// source V / (1 - e^{-D}) per unit of scattering probability, the march adds exactly T_front V over
// a segment of thin voxels. Per piece of voxel the march adds
//   a (p E T_s + (1 - w)(sky + diffusion)) T (1 - e^{-kappa dt}) + w V / (1 - e^{-D}) T (1 - e^{-kappa dt})
// so the two solutions meet without a seam as the density crosses the band.
// Where the cube sees the segment's own thin voxels their single scattering is counted again in
// its convolution (the paper's stated double counting).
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

  bool low_density = false;
  double low_density_below = 0.25;  // voxel optical depth under which a voxel is wholly thin, >= 0
  double low_density_blend = 0.25;  // width of the blend band above it, >= 0 (0: a hard switch)
  int cube_subcells = 2;            // render_viewing_cube's rays per bin side, 1..16
  int phase_subcells = 12;          // the phase's quadrature per bin side, 1..64
  // The cubes' convolutions per pixel (gather_cloud): exact on every 8th pixel in x and y, then
  // inside each 8 x 8 (then 4 x 4, 2 x 2) block interpolated bilinearly from its corners when they
  // agree (each corner's segments matched at the others by centre, within two voxel diagonals, and
  // every order of the matched convolutions within this relative tolerance), else refined: exact
  // at the block's edge midpoints and centre and the four sub-blocks decided the same way.
  // false: every pixel exact.
  bool hierarchical = true;
  double agree_tolerance = 0.05;  // (0, 1)
};

// The weight w of the low-density solution in a voxel of optical depth tau (the band above).
[[nodiscard]] double low_density_weight(const GatherSettings& s, double voxel_optical_depth);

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

// One low-density segment of a view ray: [t0, t1] along it, optical depth D, and the
// optical-depth midpoint where its viewing cube sits.
struct LowDensitySegment {
  double t0 = 0.0, t1 = 0.0;
  double optical_depth = 0.0;
  glm::dvec3 centre{0.0};
};

// The segments of origin + t dir over [0, t_max], front to back (empty unless s.low_density).
[[nodiscard]] std::vector<LowDensitySegment> low_density_segments(const CloudMedium& m, const glm::dvec3& origin,
                                                                  const glm::dvec3& dir, double t_max, const GatherSettings& s);

// A segment's light for the march, per channel: V / (1 - e^{-D}) (above).
using SegmentSource = std::array<double, 3>;

// The fields of one bake (channel 0 only), for one-channel gathers.
[[nodiscard]] GatherFields gather_fields(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake);

// The per-pixel march of the gather over [0, t_max] of the ray origin + t dir (dir unit), without
// the sky behind: the one implementation of the gather's arithmetic, shared by gather_cloud, the
// clouds-gather pass's CPU twin and the tests. Deterministic: one serial walk.
// `segments`: one source per low_density_segments() entry of this ray, in order; with no sources
// (as in the viewing cubes' own rays) the ray is marched as if low_density were off, and a segment
// beyond the sources given is marched as dense.
[[nodiscard]] RayGather gather_ray(const GatherFields& f, const glm::dvec3& origin, const glm::dvec3& dir, double t_max,
                                   const GatherSettings& s, std::span<const SegmentSource> segments = {});

// The convolutions C_i (channel 0, i = 1..low_density_orders(D)) of the viewing cube at the
// segment's centre for a view ray along dir: the part of a segment's light that the pixel
// hierarchy interpolates. l: the sky behind the cube's rays.
[[nodiscard]] Result<std::vector<double>> segment_convolutions(const GatherFields& f, const CloudLighting& l,
                                                               const LowDensitySegment& seg, const glm::dvec3& dir,
                                                               const GatherSettings& s);

// T_s at p: trilinear between all voxel centres, clamped at the box (the march's stencil).
[[nodiscard]] double sun_transmittance_at(const GatherFields& f, const glm::dvec3& p);

// V / (1 - e^{-D}) of channel 0 from the segment's convolutions (at least low_density_orders(D)).
[[nodiscard]] double segment_source(const GatherFields& f, const LowDensitySegment& seg, const glm::dvec3& dir,
                                    std::span<const double> convolutions);

// The bake must be of this medium (its arrays sized to it). Rows in parallel; every pixel is one
// serial march, so the image is bit-identical for every thread count.
struct GatherStats {
  std::uint64_t segments = 0;           // low-density segments over all pixels
  std::uint64_t exact_pixels = 0;       // pixels whose convolutions were evaluated (a cube each segment)
  std::uint64_t interpolated_pixels = 0;
};

[[nodiscard]] Result<CloudImage> gather_cloud(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake,
                                              const CloudCamera& camera, const GatherSettings& s,
                                              const jobs::ParallelFor& parallel = {}, GatherStats* stats = nullptr);

}  // namespace brume::clouds

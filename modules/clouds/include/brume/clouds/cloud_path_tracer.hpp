// The clouds' Monte Carlo ground truth: a volumetric path tracer over the same CloudMedium, with
// all orders of scattering, the same HG phase, the sun and the sky (one colour channel).
//
// Paths start at the camera. Free flights are delta tracking against the grid's largest kappa
// (unbiased for any piecewise-constant kappa); at each real collision the path's weight takes the
// albedo, the sun is added by next-event estimation with its exact transmittance (a voxel walk:
// kappa is piecewise constant), and a new direction is drawn from HG. A path that leaves the box
// adds the sky it sees. Weights below 0.25 play Russian roulette (survive with probability w/0.25
// at weight 0.25), so no order is cut off; with albedo 1 weights stay 1 and no roulette happens.
//
// Every pixel has its own math::SplitMix64 stream (seed mixed with the pixel index), so the image
// depends on the seed only: bit-identical for every thread count and run.
#pragma once

#include <cstdint>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/clouds/cloud_camera.hpp"
#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"
#include "brume/jobs/parallel_for.hpp"

namespace brume::clouds {

struct PathTracerSettings {
  std::uint32_t samples_per_pixel = 64;  // [1, 1 << 20]
  std::uint64_t seed = 1;
};

struct PathTracedImage {
  std::uint32_t width = 0, height = 0, samples_per_pixel = 0;
  // Per pixel, mean over its samples, W m^-2 sr^-1, row 0 at the top:
  std::vector<float> background;  // sky reached with no collision (the attenuated sky behind)
  std::vector<float> single;      // light scattered once: the sun at the first collision, the sky after one
  std::vector<float> multiple;    // everything else: sun after 2+ collisions, sky after 2+
  std::vector<float> variance;    // of one sample's total, per pixel (the mean's is this / spp)
  [[nodiscard]] std::vector<float> total() const;
};

[[nodiscard]] Status validate(const PathTracerSettings& s);

[[nodiscard]] Result<PathTracedImage> path_trace_cloud(const CloudMedium& m, const CloudLighting& l, const CloudCamera& camera,
                                                       const PathTracerSettings& s, const jobs::ParallelFor& parallel = {});

}  // namespace brume::clouds

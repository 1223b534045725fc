// The `cloudscape` procedural scene: a 100 x 80 x 60 droplet-density grid of cumulus from seeded
// fBm noise over a ground plane, lit by a sun and a sky (the cloud paper's grid resolution).
#pragma once

#include <cstdint>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

// Grid axes: x (100 cells, 40 m), y up (80 cells, 20 m, from 1000 m to 2600 m), z (60 cells, 40 m).
inline constexpr std::uint32_t kCloudGridSize[3] = {100, 80, 60};
inline constexpr float kCloudCellM[3] = {40.0f, 20.0f, 40.0f};
inline constexpr float kCloudBaseM = 1000.0f;

// Densities in [0, 1]: fBm value noise (5 octaves) above a coverage threshold, shaped by a
// cumulus height profile (flat base, rounded tops, zero at the grid's top and bottom layers).
[[nodiscard]] DensityGrid cloud_density_grid(std::uint64_t seed);

// The same cumulus field on any grid: `size` cells of `cell_m` metres, noise features of about
// `feature_m` (the cloudscape's are 800 m; a village's small clouds over the roofs ~60 m).
struct CloudGridShape {
  std::uint32_t size[3] = {kCloudGridSize[0], kCloudGridSize[1], kCloudGridSize[2]};
  float cell_m[3] = {kCloudCellM[0], kCloudCellM[1], kCloudCellM[2]};
  float feature_m = 800.0f;
  float coverage = 0.55f;  // the noise level below which the air is clear
};
[[nodiscard]] DensityGrid cloud_density_grid(std::uint64_t seed, const CloudGridShape& shape);

[[nodiscard]] SceneData build_cloudscape(std::uint64_t seed = 1);

// A slow flight under the cloud base, then a climb towards it.
[[nodiscard]] CameraPath cloudscape_camera_path();

}  // namespace brume::scene

// CloudMedium: the cloud as the lighting pipeline sees it: a box of voxels with piecewise-constant extinction.
//
// Every stage (incident radiance, gather, the Monte Carlo ground truth) treats kappa as constant
// inside a voxel, so they all describe exactly the same medium and differ only in how they
// transport light through it. The medium is grey (kappa, albedo and g do not depend on
// wavelength), so light transport is one scalar problem per colour channel.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "brume/base/error.hpp"

namespace brume::scene {
struct CloudVolume;
struct DensityGrid;
}  // namespace brume::scene

namespace brume::clouds {

struct CloudMedium {
  std::array<std::uint32_t, 3> size{0, 0, 0};  // voxels
  glm::dvec3 origin_m{0.0};                    // world position of the grid's minimum corner
  glm::dvec3 spacing_m{1.0};                   // voxel edge lengths
  std::vector<float> extinction;               // kappa per voxel (1/m), x fastest
  double albedo = 0.99;                        // [0, 1]
  double g = 0.85;                             // HG asymmetry, (-1, 1)

  [[nodiscard]] std::size_t voxel_count() const {
    return static_cast<std::size_t>(size[0]) * size[1] * size[2];
  }
  [[nodiscard]] std::size_t index(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return (static_cast<std::size_t>(z) * size[1] + y) * size[0] + x;
  }
  [[nodiscard]] glm::dvec3 extent_m() const {
    return spacing_m * glm::dvec3(size[0], size[1], size[2]);
  }
  [[nodiscard]] glm::dvec3 voxel_centre_m(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    return origin_m + spacing_m * (glm::dvec3(x, y, z) + 0.5);
  }
};

// Errors name the field (size, spacing, origin, extinction with its voxel, albedo, g).
[[nodiscard]] Status validate(const CloudMedium& m);

// The medium of a scene's CloudVolume over its density grid: kappa = grid value * extinction_per_m,
// voxels spanning the volume's bounds. Both inputs are validated first.
[[nodiscard]] Result<CloudMedium> medium_from_scene(const scene::CloudVolume& volume, const scene::DensityGrid& grid);

}  // namespace brume::clouds

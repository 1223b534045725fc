#include "sslpv_density_medium.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace brume::sslpv {
namespace {

// Lower grid index and weight of the upper one for the unit coordinate u over n cell-centred values.
void tap(double u, std::uint32_t n, std::uint32_t& i0, double& w) {
  const double q = std::clamp(u * static_cast<double>(n) - 0.5, 0.0, static_cast<double>(n - 1));
  const double f = std::floor(q);
  i0 = std::min(static_cast<std::uint32_t>(f), n - 1);
  w = i0 + 1 < n ? q - f : 0.0;
}

}  // namespace

std::vector<double> density_scale_per_cell(const scene::DensityGrid& grid, glm::vec3 box_min, glm::vec3 box_max,
                                           glm::vec3 origin, float cell, GridDims dims) {
  std::vector<double> out(dims.cells());
  const std::uint32_t n[3] = {dims.nx, dims.ny, dims.nz};
  // Per axis and cell index: the grid tap, computed once.
  std::vector<std::uint32_t> lo[3];
  std::vector<double> wt[3];
  for (int a = 0; a < 3; ++a) {
    lo[a].resize(n[a]);
    wt[a].resize(n[a]);
    const double extent = static_cast<double>(box_max[a]) - static_cast<double>(box_min[a]);
    for (std::uint32_t i = 0; i < n[a]; ++i) {
      const double centre = static_cast<double>(origin[a]) + static_cast<double>(cell) * (i + 0.5);
      const double u = extent > 0.0 ? (centre - static_cast<double>(box_min[a])) / extent : 0.5;
      tap(u, grid.size[a], lo[a][i], wt[a][i]);
    }
  }
  const auto value = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return static_cast<double>(grid.at(x, y, z)); };
  std::size_t k = 0;
  for (std::uint32_t z = 0; z < dims.nz; ++z)
    for (std::uint32_t y = 0; y < dims.ny; ++y)
      for (std::uint32_t x = 0; x < dims.nx; ++x, ++k) {
        const std::uint32_t x0 = lo[0][x], y0 = lo[1][y], z0 = lo[2][z];
        const std::uint32_t x1 = std::min(x0 + 1, grid.size[0] - 1), y1 = std::min(y0 + 1, grid.size[1] - 1),
                            z1 = std::min(z0 + 1, grid.size[2] - 1);
        const double wx = wt[0][x], wy = wt[1][y], wz = wt[2][z];
        const auto lerp = [](double p, double q, double t) { return t == 0.0 ? p : p + (q - p) * t; };
        const double c00 = lerp(value(x0, y0, z0), value(x1, y0, z0), wx), c10 = lerp(value(x0, y1, z0), value(x1, y1, z0), wx);
        const double c01 = lerp(value(x0, y0, z1), value(x1, y0, z1), wx), c11 = lerp(value(x0, y1, z1), value(x1, y1, z1), wx);
        out[k] = lerp(lerp(c00, c10, wy), lerp(c01, c11, wy), wz);
      }
  return out;
}

}  // namespace brume::sslpv

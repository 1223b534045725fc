// A heterogeneous translucent material in the grid: the material's density grid (SceneData::grids,
// cell-centred values) stretched over the world box of the object drawn with it and read at each
// LPV cell's centre, the scale of sigma_a and sigma_s' there.
#pragma once

#include <glm/vec3.hpp>
#include <vector>

#include "brume/scene/density_grid.hpp"
#include "brume/sslpv/lpv_grid.hpp"

namespace brume::sslpv {

// One scale per interior cell, x fastest then y then z: trilinear between the density grid's cell
// centres, clamped to the nearest centre past them (cells outside the box read its face values). An
// axis on which the box is flat reads the grid's middle. `grid` must be valid (scene::validate).
[[nodiscard]] std::vector<double> density_scale_per_cell(const scene::DensityGrid& grid, glm::vec3 box_min, glm::vec3 box_max,
                                                         glm::vec3 origin, float cell, GridDims dims);

}  // namespace brume::sslpv

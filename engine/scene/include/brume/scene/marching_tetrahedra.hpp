// Iso-surface extraction from a sampled scalar field (the slime's metaballs, each frame).
//
// Each grid cube is split into six tetrahedra around its main diagonal and each tetrahedron is
// polygonised on its own (the marching-cubes family member that needs no 256-case table and
// has no ambiguous faces). Vertices on shared grid edges are shared, so a closed iso-surface
// comes out watertight; triangles wind counter-clockwise seen from the side where the field
// is below the iso-value ("outside"), and normals are the normalised negative field gradient.
#pragma once

#include <cstdint>
#include <functional>
#include <glm/vec3.hpp>

#include "brume/scene/mesh_data.hpp"

namespace brume::scene {

struct IsoGrid {
  glm::vec3 origin_m{0.0f};       // position of grid point (0, 0, 0)
  float spacing_m = 0.1f;         // distance between neighbouring grid points
  std::uint32_t points[3] = {0, 0, 0};  // grid points per axis (cells = points - 1), each >= 2
};

// `inside` is field >= iso. The field is sampled once per grid point.
[[nodiscard]] Primitive polygonise(const IsoGrid& grid, const std::function<float(glm::vec3)>& field, float iso);

}  // namespace brume::scene

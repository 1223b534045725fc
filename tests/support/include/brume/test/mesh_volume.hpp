// signed_volume: a closed triangle mesh's volume by the divergence theorem (tests of geometry builders).
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "brume/scene/mesh_data.hpp"

namespace brume::test {

// Sum over triangles of det(a, b, c) / 6. Positive only when the triangles wind counter-clockwise
// seen from outside; the mesh must be closed for the result to be its volume.
inline double signed_volume(const scene::Primitive& p) {
  double v = 0.0;
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    const glm::dvec3 a(p.positions[p.indices[t]]), b(p.positions[p.indices[t + 1]]), c(p.positions[p.indices[t + 2]]);
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

}  // namespace brume::test

// Mesh operations shared by loaders and builders: vertex normals and tangents from triangles.
#pragma once

#include "brume/scene/mesh_data.hpp"

namespace brume::scene {

// Area-weighted vertex normals (the cross product's length is twice the triangle's area).
// Vertices touched by no non-degenerate triangle get +Y.
void compute_normals(Primitive& p);

// Per-vertex tangents from UV derivatives (Lengyel's method), Gram-Schmidt against the normal,
// w = handedness. Needs normals and uvs; a vertex with degenerate UVs gets any unit tangent
// perpendicular to its normal.
void compute_tangents(Primitive& p);

}  // namespace brume::scene

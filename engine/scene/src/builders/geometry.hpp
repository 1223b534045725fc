// Parametric meshes for the procedural builders (boxes, cylinders, spheres, pumpkins, planes).
#pragma once

#include <functional>
#include <glm/vec3.hpp>

#include "brume/scene/mesh_data.hpp"

namespace brume::scene::geometry {

// Axis-aligned box centred on the origin, flat faces (24 vertices).
Primitive box(glm::vec3 half_extents_m);

// Horizontal plane y = 0, centred, nx x nz quads, normal +Y.
Primitive plane(float size_x_m, float size_z_m, int nx, int nz);

// Cylinder along +Y from y = 0 to height, with caps.
Primitive cylinder(float radius_m, float height_m, int segments, int rings);

// A surface of revolution r(theta, phi) * direction(theta, phi), theta polar from +Y:
// grid of (segments + 1) x (rings + 1) vertices, normals from the surface's derivatives.
Primitive revolved(const std::function<float(float theta, float phi)>& radius, int segments, int rings);

Primitive sphere(float radius_m, int segments, int rings);

// Pumpkin: ribbed, flattened sphere; rib_depth in [0, 0.3] of the radius.
Primitive pumpkin(float radius_m, int ribs, float rib_depth, float squash, int segments, int rings);

// Four-sided pyramid roof: square base of half-size `half_m` at y = 0, apex at `height_m`.
Primitive pyramid(float half_m, float height_m);

// Appends b into a (same material), moving b by `offset`.
void append(Primitive& a, const Primitive& b, glm::vec3 offset_m);

}  // namespace brume::scene::geometry

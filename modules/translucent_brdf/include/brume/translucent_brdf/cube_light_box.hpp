// The paper's cube light box (Wang et al. §3.1, "the ambient light as cubes light source"): the
// environment as six area lights, the faces of a cube around the point, each of one radiance.
//
// A face's irradiance on a plane of normal n is its radiance times the projected solid angle of the
// part of the face above the plane (Lambert's polygon formula on the face clipped by n.w >= 0). The
// six faces tile the sphere, so a uniform environment of radiance L gives pi L on every plane:
// the box makes no error there; a non-uniform one is off by its variation within each face.
// Double CPU reference; the passes' float twins are tbrdf_cube_box_irradiance (GLSL) and
// kernel::cube_box_irradiance.
#pragma once

#include <array>
#include <glm/vec3.hpp>

namespace brume::translucent_brdf {

// Face f: axis f / 2 (x, y, z), +axis for even f, -axis for odd f.
inline constexpr int kCubeFaces = 6;

// The projected solid angle (sr) of face f's part above the plane of unit normal n.
[[nodiscard]] double cube_face_projected_solid_angle(int face, glm::dvec3 n);

// The vector form of the same (the face's vector irradiance per unit radiance, oriented so n.F >= 0):
// F = 1/2 sum_edges theta_i u_i over the clipped face, n.F its projected solid angle. As a light,
// the face is a directional one from F / |F| carrying irradiance radiance x |F| (normal to it).
[[nodiscard]] glm::dvec3 cube_face_vector(int face, glm::dvec3 n);

// sum_f radiance[f] x cube_face_projected_solid_angle(f, n).
[[nodiscard]] glm::dvec3 cube_box_irradiance(const std::array<glm::dvec3, kCubeFaces>& radiance, glm::dvec3 n);

// Each face's mean radiance of the core's sky, L(w) = horizon + (zenith - horizon) max(w.y, 0) (the
// model whose irradiance lighting.frag's ambient term is), over the face's solid angle.
[[nodiscard]] std::array<glm::dvec3, kCubeFaces> cube_box_sky_radiance(glm::dvec3 zenith, glm::dvec3 horizon);

// That sky's exact irradiance on a plane of normal n (lighting.frag's ambient formula, in double).
[[nodiscard]] glm::dvec3 sky_irradiance_exact(glm::dvec3 zenith, glm::dvec3 horizon, glm::dvec3 n);

}  // namespace brume::translucent_brdf

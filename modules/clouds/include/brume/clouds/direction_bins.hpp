// The 96 direction bins of the incident light: 4 x 4 bins on each face of a cube, equal-angle spaced.
//
// A bin is the set of unit vectors whose cube-map projection falls in one cell. The cells split
// each face's two angles atan(s), atan(t) into 4 equal parts of pi/8 (s = tan(pi/4 sigma) for
// sigma in {-1, -1/2, 0, 1/2, 1}) instead of the face's coordinates: equal-angle cells are more
// uniform in solid angle (ratio largest / smallest 1.20 against 2.47 for equal coordinates;
// tests/unit/clouds/direction_bins_test.cpp measures both from the closed form). Each bin
// carries its exact solid angle, its first moment integral of omega d omega, and the unit mean
// direction, so a radiance constant over a bin has its exact zeroth and first moments.
#pragma once

#include <array>
#include <cstddef>

#include <glm/vec3.hpp>

namespace brume::clouds {

inline constexpr std::size_t kDirectionBins = 96;
inline constexpr int kBinsPerFaceSide = 4;

struct DirectionBin {
  glm::dvec3 direction{0.0};  // unit mean direction of the bin
  double solid_angle = 0.0;   // sr
  glm::dvec3 moment{0.0};     // integral over the bin of omega d omega (sr); |moment| < solid_angle
  int face = 0;               // 0..5: +x, -x, +y, -y, +z, -z
  int s = 0, t = 0;           // cell on the face, 0..3
};

// Solid angle (sr) of the rectangle [s0, s1] x [t0, t1] on the cube face at distance 1 (closed form).
[[nodiscard]] double cube_face_solid_angle(double s0, double s1, double t0, double t1);

// The face coordinate of cell boundary b in 0..4 of the chosen spacing.
[[nodiscard]] double equal_angle_boundary(int b);
[[nodiscard]] double equal_coordinate_boundary(int b);

// The unit vector of face coordinates (s, t) on `face` (before normalising: the face's axis = +-1).
[[nodiscard]] glm::dvec3 cube_face_point(int face, double s, double t);

// The 96 bins, face by face, t then s (index = face * 16 + t * 4 + s). Built once.
[[nodiscard]] const std::array<DirectionBin, kDirectionBins>& direction_bins();

// The bin containing a (non-zero) direction.
[[nodiscard]] std::size_t bin_of(const glm::dvec3& direction);

}  // namespace brume::clouds

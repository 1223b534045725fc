// The 96 equal-angle cube-map bins: exact solid angles, first moments by subdivided quadrature.
#include "brume/clouds/direction_bins.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace brume::clouds {

namespace {

double corner_term(double s, double t) { return std::atan(s * t / std::sqrt(1.0 + s * s + t * t)); }

// Subcells per bin side for the first moment: the moment converges as the square of the subcell
// size (midpoint rule on each subcell, whose solid angle is exact); 64 puts it below 1e-6 relative.
constexpr int kMomentSubcells = 64;

std::array<DirectionBin, kDirectionBins> build_bins() {
  std::array<DirectionBin, kDirectionBins> bins{};
  for (int face = 0; face < 6; ++face) {
    for (int t = 0; t < kBinsPerFaceSide; ++t) {
      for (int s = 0; s < kBinsPerFaceSide; ++s) {
        DirectionBin& b = bins[static_cast<std::size_t>(face * 16 + t * 4 + s)];
        b.face = face;
        b.s = s;
        b.t = t;
        const double s0 = equal_angle_boundary(s), s1 = equal_angle_boundary(s + 1);
        const double t0 = equal_angle_boundary(t), t1 = equal_angle_boundary(t + 1);
        b.solid_angle = cube_face_solid_angle(s0, s1, t0, t1);
        glm::dvec3 m(0.0);
        for (int j = 0; j < kMomentSubcells; ++j) {
          for (int i = 0; i < kMomentSubcells; ++i) {
            const double a0 = s0 + (s1 - s0) * i / kMomentSubcells, a1 = s0 + (s1 - s0) * (i + 1) / kMomentSubcells;
            const double c0 = t0 + (t1 - t0) * j / kMomentSubcells, c1 = t0 + (t1 - t0) * (j + 1) / kMomentSubcells;
            m += cube_face_solid_angle(a0, a1, c0, c1) * glm::normalize(cube_face_point(face, 0.5 * (a0 + a1), 0.5 * (c0 + c1)));
          }
        }
        b.moment = m;
        b.direction = glm::normalize(m);
      }
    }
  }
  return bins;
}

}  // namespace

double cube_face_solid_angle(double s0, double s1, double t0, double t1) {
  return corner_term(s1, t1) - corner_term(s0, t1) - corner_term(s1, t0) + corner_term(s0, t0);
}

double equal_angle_boundary(int b) {
  return std::tan(std::numbers::pi / 4.0 * (-1.0 + 2.0 * b / kBinsPerFaceSide));
}

double equal_coordinate_boundary(int b) { return -1.0 + 2.0 * b / kBinsPerFaceSide; }

glm::dvec3 cube_face_point(int face, double s, double t) {
  switch (face) {
    case 0: return {1.0, t, -s};
    case 1: return {-1.0, t, s};
    case 2: return {s, 1.0, -t};
    case 3: return {s, -1.0, t};
    case 4: return {s, t, 1.0};
    default: return {-s, t, -1.0};
  }
}

const std::array<DirectionBin, kDirectionBins>& direction_bins() {
  static const std::array<DirectionBin, kDirectionBins> bins = build_bins();
  return bins;
}

std::size_t bin_of(const glm::dvec3& d) {
  const glm::dvec3 a = glm::abs(d);
  int face = 0;
  double s = 0.0, t = 0.0;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x > 0 ? 0 : 1;
    s = d.x > 0 ? -d.z / a.x : d.z / a.x;
    t = d.y / a.x;
  } else if (a.y >= a.z) {
    face = d.y > 0 ? 2 : 3;
    s = d.x / a.y;
    t = d.y > 0 ? -d.z / a.y : d.z / a.y;
  } else {
    face = d.z > 0 ? 4 : 5;
    s = d.z > 0 ? d.x / a.z : -d.x / a.z;
    t = d.y / a.z;
  }
  auto cell = [](double c) {
    // Inverse of equal_angle_boundary: sigma = atan(c) * 4 / pi in [-1, 1].
    const double sigma = std::atan(c) * 4.0 / std::numbers::pi;
    const int k = static_cast<int>(std::floor((sigma + 1.0) * 0.5 * kBinsPerFaceSide));
    return k < 0 ? 0 : (k >= kBinsPerFaceSide ? kBinsPerFaceSide - 1 : k);
  };
  return static_cast<std::size_t>(face * 16 + cell(t) * 4 + cell(s));
}

}  // namespace brume::clouds

// The 96 cube-map bins against closed forms: solid angles sum to 4 pi, the half-space moments to
// pi, every bin's mean direction falls in its own bin; the solid-angle uniformity is measured.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/direction_bins.hpp"

using namespace brume::clouds;

TEST_CASE("Direction bins: the 96 solid angles sum to 4 pi", "[null]") {
  double sum = 0.0;
  for (const DirectionBin& b : direction_bins()) {
    CHECK(b.solid_angle > 0.0);
    sum += b.solid_angle;
  }
  CHECK(std::abs(sum - 4.0 * std::numbers::pi) < 1e-12);
}

TEST_CASE("Direction bins: the first moments over a half space are pi, over the sphere 0", "[null]") {
  // int over omega . n > 0 of omega . n d omega = pi, and no bin straddles a coordinate plane (the
  // cells split each face at s = 0 and t = 0), so the bins' moments must add up to it, to the
  // moments' quadrature error (64 x 64 midpoints per bin: 1.5e-5 measured, 5e-6 relative).
  for (int a = 0; a < 3; ++a) {
    double positive = 0.0, total = 0.0;
    for (const DirectionBin& b : direction_bins()) {
      positive += std::max(b.moment[a], 0.0);
      total += b.moment[a];
    }
    CHECK(std::abs(positive - std::numbers::pi) < 3e-5);
    CHECK(std::abs(total) < 1e-12);
  }
}

TEST_CASE("Direction bins: each mean direction lies in its bin; |moment| < solid angle", "[null]") {
  const auto& bins = direction_bins();
  for (std::size_t j = 0; j < bins.size(); ++j) {
    CHECK(bin_of(bins[j].direction) == j);
    CHECK(std::abs(glm::length(bins[j].direction) - 1.0) < 1e-12);
    const double m = glm::length(bins[j].moment);
    CHECK(m < bins[j].solid_angle);
    // A bin spans at most ~0.6 rad, so its moment is at least cos(0.3)-ish of its solid angle.
    CHECK(m > 0.95 * bins[j].solid_angle);
  }
  // The faces' centre axes and a corner direction.
  CHECK(bin_of({1, 0.01, 0.01}) / 16 == 0);
  CHECK(bin_of({-1, 0.01, 0.01}) / 16 == 1);
  CHECK(bin_of({0.01, 1, 0.01}) / 16 == 2);
  CHECK(bin_of({0.01, -1, 0.01}) / 16 == 3);
  CHECK(bin_of({0.01, 0.01, 1}) / 16 == 4);
  CHECK(bin_of({0.01, 0.01, -1}) / 16 == 5);
}

TEST_CASE("Direction bins: equal-angle cells are more uniform in solid angle than equal-coordinate ones", "[null]") {
  auto ratio = [](double (*boundary)(int)) {
    double lo = 1e9, hi = 0.0;
    for (int t = 0; t < kBinsPerFaceSide; ++t)
      for (int s = 0; s < kBinsPerFaceSide; ++s) {
        const double w = cube_face_solid_angle(boundary(s), boundary(s + 1), boundary(t), boundary(t + 1));
        lo = std::min(lo, w);
        hi = std::max(hi, w);
      }
    return hi / lo;
  };
  const double equal_angle = ratio(equal_angle_boundary);
  const double equal_coordinate = ratio(equal_coordinate_boundary);
  std::printf("direction bins: largest / smallest solid angle: equal-angle %.4f, equal-coordinate %.4f (mean 4pi/96 = %.5f sr)\n",
              equal_angle, equal_coordinate, 4.0 * std::numbers::pi / 96.0);
  CHECK(equal_angle < equal_coordinate);
  CHECK(equal_angle < 1.5);
}

// The cube light box (cube_light_box.hpp) against closed forms: a uniform environment's pi L on every
// plane, a face's projected solid angle from the rectangle form factor, each face's mean sky radiance
// by quadrature over the face, and the box's error on the core's zenith/horizon sky per normal.
#include <catch2/catch.hpp>

#include <cmath>
#include <glm/geometric.hpp>
#include <sstream>
#include <vector>

#include "brume/translucent_brdf/cube_light_box.hpp"

using namespace brume;
using namespace brume::translucent_brdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Normals over the whole sphere (a Fibonacci lattice) plus the axes, the edge and corner diagonals.
std::vector<glm::dvec3> normals() {
  std::vector<glm::dvec3> out;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double r = std::sqrt(1.0 - z * z);
    const double phi = i * kPi * (3.0 - std::sqrt(5.0));
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x != 0 || y != 0 || z != 0) out.push_back(glm::normalize(glm::dvec3(x, y, z)));
  return out;
}

}  // namespace

TEST_CASE("Cube light box: a uniform environment gives pi L on every plane", "[translucent_brdf]") {
  // The six faces tile the sphere and each plane's upper hemisphere has projected solid angle pi,
  // so the box's sum is exact, whatever the normal (measured worst 4e-16 relative).
  std::array<glm::dvec3, kCubeFaces> uniform{};
  uniform.fill(glm::dvec3(0.7, 1.0, 2.5));
  double worst = 0.0;
  for (const glm::dvec3& n : normals()) {
    const glm::dvec3 e = cube_box_irradiance(uniform, n);
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(e[c] - kPi * uniform[0][c]) / (kPi * uniform[0][c]));
  }
  WARN("uniform environment: worst relative error of the six-face box over 2026 normals " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("Cube light box: a face's projected solid angle on its own axis is the square's form factor", "[translucent_brdf]") {
  // The form factor from a point to a 1 x 1 rectangle at distance 1 with a corner above it is
  // (1/2pi) 2 (1/sqrt2) atan(1/sqrt2); the face is four of them: pi x 4 x that = 2 sqrt2 atan(1/sqrt2).
  const double exact = 2.0 * std::sqrt(2.0) * std::atan(1.0 / std::sqrt(2.0));
  const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int f = 0; f < kCubeFaces; ++f) {
    const glm::dvec3 n = (f % 2 == 0 ? 1.0 : -1.0) * axes[f / 2];
    CHECK(cube_face_projected_solid_angle(f, n) == Approx(exact).epsilon(1e-13));
    CHECK(cube_face_projected_solid_angle(f, -n) == 0.0);  // the face behind the plane
  }
}

TEST_CASE("Cube light box: each face's radiance is the sky's mean over the face", "[translucent_brdf]") {
  // Quadrature over each face (600 x 600 midpoints, solid angle dA / r^3) of
  // L(w) = horizon + (zenith - horizon) max(w.y, 0); the closed form's face means agree to 1e-5.
  const glm::dvec3 zenith(1.0, 2.0, 4.0), horizon(0.5, 0.25, 0.0);
  const auto box = cube_box_sky_radiance(zenith, horizon);
  const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int m = 600;
  for (int f = 0; f < kCubeFaces; ++f) {
    const int a = f / 2;
    const glm::dvec3 c = (f % 2 == 0 ? 1.0 : -1.0) * axes[a], u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
    glm::dvec3 sum(0.0);
    double omega = 0.0;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) {
        const glm::dvec3 p = c + u * (-1.0 + (2.0 * i + 1.0) / m) + v * (-1.0 + (2.0 * j + 1.0) / m);
        const double r = glm::length(p);
        const double dw = (4.0 / (double(m) * m)) / (r * r * r);
        const glm::dvec3 w = p / r;
        sum += (horizon + (zenith - horizon) * std::max(w.y, 0.0)) * dw;
        omega += dw;
      }
    CHECK(omega == Approx(4.0 * kPi / 6.0).epsilon(1e-5));
    for (int ch = 0; ch < 3; ++ch) CHECK(box[static_cast<std::size_t>(f)][ch] == Approx(sum[ch] / omega).epsilon(1e-5));
  }
}

TEST_CASE("Cube light box on the core's sky: its error against the exact sky irradiance per normal", "[translucent_brdf]") {
  // Zenith-only sky (horizon 0): exact E(n) = (2/3)((pi - a) cos a + sin a), a the normal's angle
  // from up. The box gives each face its mean radiance, so planes whose hemisphere cuts the side
  // faces unevenly are off: the top face's mean (0.83 of the zenith's) stands for its brighter
  // centre, a side face's for its lit upper half and dark lower half. Measured (worst over azimuth,
  // per polar angle of the normal from up, % of the up-facing plane's 2pi/3): 0: -19.7, 30: -15.2,
  // 60: -7.3, 90: +1.6, 120: +8.2, 150: +11.6, 180: +11.2; worst 19.7%. Bound 21%. A horizon
  // term adds a uniform part, which the box carries exactly.
  const glm::dvec3 zenith(1.0), horizon(0.0);
  const auto box = cube_box_sky_radiance(zenith, horizon);
  const double up = 2.0 * kPi / 3.0;
  double worst = 0.0;
  std::ostringstream table;
  for (int deg = 0; deg <= 180; deg += 15) {
    double row = 0.0, signed_row = 0.0;
    for (int k = 0; k < 72; ++k) {
      const double t = deg * kPi / 180.0, p = k * kPi / 36.0;
      const glm::dvec3 n(std::sin(t) * std::cos(p), std::cos(t), std::sin(t) * std::sin(p));
      const double e = cube_box_irradiance(box, n).x - sky_irradiance_exact(zenith, horizon, n).x;
      if (std::abs(e) > row) {
        row = std::abs(e);
        signed_row = e;
      }
    }
    worst = std::max(worst, row / up);
    table << ' ' << deg << ": " << 100.0 * signed_row / up << '%';
  }
  for (const glm::dvec3& n : normals())
    worst = std::max(worst, std::abs(cube_box_irradiance(box, n).x - sky_irradiance_exact(zenith, horizon, n).x) / up);
  WARN("cube box vs exact zenith sky, per polar angle (worst over azimuth, % of E(up)):" << table.str() << "; worst "
                                                                                          << worst);
  CHECK(worst < 0.21);
}

TEST_CASE("Cube light box: the face's vector irradiance projects onto n as its projected solid angle", "[translucent_brdf]") {
  // n.F = 1/2 sum theta_i (n.u_i): the same sum as the scalar form, so the face as a directional
  // light from F / |F| of irradiance L |F| gives the face's irradiance on the plane. F's length is
  // at least n.F (it is a projection), and F = 0 for a face wholly behind the plane.
  double worst = 0.0;
  for (const glm::dvec3& n : normals())
    for (int f = 0; f < kCubeFaces; ++f) {
      const glm::dvec3 v = cube_face_vector(f, n);
      const double p = cube_face_projected_solid_angle(f, n);
      worst = std::max(worst, std::abs(glm::dot(n, v) - p));
      CHECK(glm::length(v) >= p - 1e-12);
    }
  CHECK(worst < 1e-12);
  CHECK(glm::length(cube_face_vector(3, {0, 1, 0})) == 0.0);
}

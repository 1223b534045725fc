// The cube light box: six faces clipped to a plane's upper side, Lambert's projected solid angle of each.
#include "brume/translucent_brdf/cube_light_box.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace brume::translucent_brdf {
namespace {

constexpr double kPi = 3.14159265358979323846;
// A cube face's solid angle from the centre.
constexpr double kFaceSolidAngle = 4.0 * kPi / 6.0;

glm::dvec3 axis(int a) { return a == 0 ? glm::dvec3(1, 0, 0) : a == 1 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1); }

}  // namespace

glm::dvec3 cube_face_vector(int face, glm::dvec3 n) {
  const int a = face / 2;
  const double s = face % 2 == 0 ? 1.0 : -1.0;
  const glm::dvec3 c = s * axis(a), u = axis((a + 1) % 3), v = axis((a + 2) % 3);
  const glm::dvec3 quad[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
  glm::dvec3 poly[8];
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 p = quad[i], q = quad[(i + 1) % 4];
    const double dp = glm::dot(n, p), dq = glm::dot(n, q);
    if (dp >= 0.0) poly[count++] = p;
    if ((dp >= 0.0) != (dq >= 0.0)) poly[count++] = p + (q - p) * (dp / (dp - dq));
  }
  glm::dvec3 f(0.0);
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 p = glm::normalize(poly[i]), q = glm::normalize(poly[(i + 1) % count]);
    const glm::dvec3 x = glm::cross(p, q);
    const double len = glm::length(x);
    if (len <= 1e-12) continue;
    f += std::acos(std::clamp(glm::dot(p, q), -1.0, 1.0)) * (x / len);
  }
  f *= 0.5;
  return glm::dot(n, f) < 0.0 ? -f : f;
}

double cube_face_projected_solid_angle(int face, glm::dvec3 n) {
  const int a = face / 2;
  const double s = face % 2 == 0 ? 1.0 : -1.0;
  const glm::dvec3 c = s * axis(a), u = axis((a + 1) % 3), v = axis((a + 2) % 3);
  const glm::dvec3 quad[4] = {c - u - v, c + u - v, c + u + v, c - u + v};
  // Sutherland-Hodgman against n.w >= 0: a quad cut by one plane keeps at most 5 corners.
  glm::dvec3 poly[8];
  int count = 0;
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 p = quad[i], q = quad[(i + 1) % 4];
    const double dp = glm::dot(n, p), dq = glm::dot(n, q);
    if (dp >= 0.0) poly[count++] = p;
    if ((dp >= 0.0) != (dq >= 0.0)) poly[count++] = p + (q - p) * (dp / (dp - dq));
  }
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 p = glm::normalize(poly[i]), q = glm::normalize(poly[(i + 1) % count]);
    const glm::dvec3 x = glm::cross(p, q);
    const double len = glm::length(x);
    if (len <= 1e-12) continue;
    sum += std::acos(std::clamp(glm::dot(p, q), -1.0, 1.0)) * glm::dot(n, x / len);
  }
  return 0.5 * std::abs(sum);
}

glm::dvec3 cube_box_irradiance(const std::array<glm::dvec3, kCubeFaces>& radiance, glm::dvec3 n) {
  glm::dvec3 e(0.0);
  for (int f = 0; f < kCubeFaces; ++f) e += radiance[static_cast<std::size_t>(f)] * cube_face_projected_solid_angle(f, n);
  return e;
}

std::array<glm::dvec3, kCubeFaces> cube_box_sky_radiance(glm::dvec3 zenith, glm::dvec3 horizon) {
  // The integral of max(w.y, 0) over a face is its projected solid angle on the plane y = 0 seen
  // from +y: the top face's P, each side face's (pi - P) / 4 (the upper hemisphere's total is pi).
  const double top = cube_face_projected_solid_angle(2, glm::dvec3(0, 1, 0));
  const double side = (kPi - top) / 4.0;
  std::array<glm::dvec3, kCubeFaces> out{};
  for (int f = 0; f < kCubeFaces; ++f) {
    const double k = f == 2 ? top : f == 3 ? 0.0 : side;
    out[static_cast<std::size_t>(f)] = horizon + (zenith - horizon) * (k / kFaceSolidAngle);
  }
  return out;
}

glm::dvec3 sky_irradiance_exact(glm::dvec3 zenith, glm::dvec3 horizon, glm::dvec3 n) {
  const double c = std::clamp(n.y, -1.0, 1.0);
  const double a = std::acos(c);
  const double s = std::sqrt(std::max(1.0 - c * c, 0.0));
  return kPi * horizon + (zenith - horizon) * ((2.0 / 3.0) * ((kPi - a) * c + s));
}

}  // namespace brume::translucent_brdf

// Test helpers: brute-force in-scatter integrals along the ray in x, and spot / orthographic shadow faces.
#pragma once

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "brume/airlight/airlight_ray.hpp"
#include "brume/light_volumes/directional_inscatter.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/light_volumes/shadow_face.hpp"
#include "brume/math/adaptive_quadrature.hpp"

namespace brume::light_volumes::test {

// The in-scatter integrand at x, straight from its definition (no angle form, no substitution).
inline double point_integrand(const PointLightRay& ray, const airlight::AirlightPhase& phase, double x) {
  const glm::dvec3 lp = ray.eye + x * ray.dir - ray.light;
  const double d = glm::length(lp);
  const double cos_theta = -glm::dot(lp, ray.dir) / d;
  return ray.kt * airlight::phase_value(phase, cos_theta) * ray.intensity * std::exp(-ray.kt * (d + x)) / (d * d);
}

// ∫_a^b by adaptive Gauss–Kronrod in x, with a break at the closest approach (the glow's peak);
// b = inf is cut where e^{−κt x} has fallen by e^{−60} (every term of the integrand carries it).
inline double brute_force_point(const PointLightRay& ray, const airlight::AirlightPhase& phase, double a, double b) {
  if (!(b > a)) return 0.0;
  if (std::isinf(b)) b = a + 60.0 / ray.kt;
  const double t = glm::dot(ray.light - ray.eye, ray.dir);
  std::vector<double> br{a};
  if (t > a && t < b) br.push_back(t);
  br.push_back(b);
  math::QuadratureOptions opt;
  opt.abs_tol = 0.0;
  opt.rel_tol = 1e-12;
  opt.max_intervals = 20000;
  auto f = [&](double x, std::span<double, 1> out) { out[0] = point_integrand(ray, phase, x); };
  return math::integrate_adaptive_n<1>(f, std::span<const double>(br), opt).value[0];
}

// A spot face like render::spot_shadow's: perspective (half-angle atan(tan_half)), looking down `dir`.
inline glm::mat4 spot_view_proj(glm::vec3 pos, glm::vec3 dir, float tan_half, float near_m, float far_m) {
  const glm::vec3 f = glm::normalize(dir);
  const glm::vec3 up = std::abs(f.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::perspective(2.0f * std::atan(tan_half), 1.0f, near_m, far_m) * glm::lookAt(pos, pos + f, up);
}

// An orthographic face (directional light travelling along `travel`) seen from `centre`: half-size `half` m,
// window depth 0 at near_m and 1 at far_m metres along the light from `centre`.
inline glm::mat4 ortho_view_proj(glm::vec3 centre, glm::vec3 travel, float half, float near_m, float far_m) {
  const glm::vec3 f = glm::normalize(travel);
  const glm::vec3 up = std::abs(f.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::ortho(-half, half, -half, half, near_m, far_m) * glm::lookAt(centre, centre + f, up);
}

// Window depth of world point p under view_proj (double).
inline double window_depth(const glm::mat4& view_proj, glm::dvec3 p) {
  const glm::dvec4 c = glm::dmat4(view_proj) * glm::dvec4(p, 1.0);
  return c.z / c.w * 0.5 + 0.5;
}

// Ray eye + x dir (x >= 0) inside the half-spaces {P : dot(plane_k, (P, 1)) >= 0}: [lo, hi], empty when lo >= hi.
struct Span {
  double lo = 0.0, hi = 0.0;
  double lo_cos = 1.0, hi_cos = 1.0;  // |cos| between the ray and the normal of the plane that sets lo / hi
  [[nodiscard]] bool empty() const { return !(hi > lo); }
};
inline Span clip_to_planes(const std::vector<glm::dvec4>& planes, glm::dvec3 eye, glm::dvec3 dir) {
  Span s{0.0, std::numeric_limits<double>::infinity()};
  for (const glm::dvec4& p : planes) {
    const double alpha = glm::dot(p, glm::dvec4(eye, 1.0)), beta = glm::dot(p, glm::dvec4(dir, 0.0));
    if (beta == 0.0) {
      if (alpha < 0.0) return {0.0, 0.0};
      continue;
    }
    const double x = -alpha / beta, c = std::abs(beta) / glm::length(glm::dvec3(p));
    if (beta > 0.0 && x > s.lo) {
      s.lo = x;
      s.lo_cos = c;
    } else if (beta < 0.0 && x < s.hi) {
      s.hi = x;
      s.hi_cos = c;
    }
  }
  return s;
}

// The half-spaces of the clip-space box ndc x in [x0, x1], y in [y0, y1], window depth in [z0, z1], w > 0.
inline std::vector<glm::dvec4> clip_box_planes(const glm::mat4& view_proj, double x0, double x1, double y0, double y1,
                                               double z0, double z1) {
  const glm::dmat4 m = glm::transpose(glm::dmat4(view_proj));  // rows of view_proj as columns
  const glm::dvec4 rx = m[0], ry = m[1], rz = m[2], rw = m[3];
  const double nz0 = 2.0 * z0 - 1.0, nz1 = 2.0 * z1 - 1.0;
  std::vector<glm::dvec4> planes{rx - x0 * rw, x1 * rw - rx, ry - y0 * rw, y1 * rw - ry, nz1 * rw - rz, rw};
  if (std::isfinite(z0)) planes.push_back(rz - nz0 * rw);  // z0 = -inf: no near bound (a perspective face's apex side)
  return planes;
}

// ndc coordinate of texel centre i of r.
inline double centre_ndc(double i, double r) { return 2.0 * (i + 0.5) / r - 1.0; }

}  // namespace brume::light_volumes::test

// Point-light in-scatter over lit intervals: the exact path (brume_airlight's quadrature from the interval's start) and Sun et al.'s F.
#include "brume/light_volumes/lit_inscatter.hpp"

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "brume/airlight/airlight_exact.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/sun_special_function.hpp"
#include "brume/math/constants.hpp"

namespace brume::light_volumes {
namespace {

// sin γ at or below which the light counts as on the ray (then only the exact path's closed forms are accurate).
constexpr double kOnAxisSine = 1e-12;

struct RayGeometry {
  double dsv, t, h;  // eye–light distance, where the closest approach lies along the ray, its distance (m)
};

RayGeometry geometry(const PointLightRay& ray) {
  const glm::dvec3 s = ray.light - ray.eye;
  return {glm::length(s), glm::dot(ray.dir, s), glm::length(glm::cross(ray.dir, s))};
}

}  // namespace

double point_inscatter_interval(const PointLightRay& ray, const airlight::AirlightPhase& phase, double a, double b) {
  if (!(b > a) || ray.kt <= 0.0 || ray.intensity <= 0.0) return 0.0;
  // Seen from the interval's start P(a), the stretch [a, b] is the first b − a metres of a view ray
  // with the same direction (so the same scattering angles), dimmed by e^{−κt a} on its way back to the eye.
  const glm::dvec3 s = ray.light - (ray.eye + a * ray.dir);
  airlight::AirlightRay r;
  r.dsv = glm::length(s);
  r.gamma = std::atan2(glm::length(glm::cross(ray.dir, s)), glm::dot(ray.dir, s));
  r.kt = ray.kt;
  r.length = std::isinf(b) ? std::numeric_limits<double>::infinity() : b - a;
  r.intensity = ray.intensity;
  return std::exp(-ray.kt * a) * airlight::airlight_exact(r, phase);
}

double point_inscatter_interval_isotropic(const PointLightRay& ray, double a, double b) {
  if (!(b > a) || ray.kt <= 0.0 || ray.intensity <= 0.0) return 0.0;
  const RayGeometry g = geometry(ray);
  if (g.h <= kOnAxisSine * g.dsv) return point_inscatter_interval(ray, airlight::AirlightPhase{airlight::PhaseMode::kExact, 0.0, 0}, a, b);
  // ξ(a) = π/4 + ½ atan((a − t)/h) and ξ(b) − ξ(a) from one atan2 each: short intervals keep their digits.
  const double xi_a = 0.25 * math::kPi + 0.5 * std::atan2(a - g.t, g.h);
  const double dxi = std::isinf(b) ? 0.5 * std::atan2(g.h, a - g.t)
                                   : 0.5 * std::atan2(g.h * (b - a), g.h * g.h + (a - g.t) * (b - g.t));
  const double d_a = glm::length(ray.light - (ray.eye + a * ray.dir));
  // A0 e^{−A1 tan ξ(a)} = κt I0 e^{−κt (a + d(a))} / (2π h): the optical path light → P(a) → eye.
  const double pre = ray.kt * ray.intensity * std::exp(-ray.kt * (a + d_a)) / (2.0 * math::kPi * g.h);
  return pre * sun_f_scaled_difference(ray.kt * g.h, xi_a, dxi);
}

double point_inscatter(const PointLightRay& ray, const airlight::AirlightPhase& phase, std::span<const LitInterval> lit) {
  const bool isotropic = phase.mode == airlight::PhaseMode::kExact && phase.g == 0.0;
  double sum = 0.0;
  for (const LitInterval& l : lit)
    sum += isotropic ? point_inscatter_interval_isotropic(ray, l.a, l.b) : point_inscatter_interval(ray, phase, l.a, l.b);
  return sum;
}

double point_antiderivative(const PointLightRay& ray, const airlight::AirlightPhase& phase, double x) {
  return point_inscatter_interval(ray, phase, 0.0, x);
}

Status validate_point_light_ray(const PointLightRay& ray, const airlight::AirlightPhase& phase, std::string_view where) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(ray.eye[i]) || !std::isfinite(ray.dir[i]))
      return make_error(LightVolumesErrc::bad_ray, "{}: eye ({}, {}, {}) and dir ({}, {}, {}) must be finite", where,
                        ray.eye.x, ray.eye.y, ray.eye.z, ray.dir.x, ray.dir.y, ray.dir.z);
    if (!std::isfinite(ray.light[i]))
      return make_error(LightVolumesErrc::bad_light, "{}: light position ({}, {}, {}) must be finite", where,
                        ray.light.x, ray.light.y, ray.light.z);
  }
  if (std::abs(glm::length(ray.dir) - 1.0) > 1e-9)
    return make_error(LightVolumesErrc::bad_ray, "{}: dir ({}, {}, {}) must have unit length", where, ray.dir.x,
                      ray.dir.y, ray.dir.z);
  BRUME_TRY(airlight::validate_medium_params({ray.kt, ray.kt, ray.kt}, phase.g, 1.0, where));
  BRUME_TRY(airlight::validate_point_light({ray.intensity, ray.intensity, ray.intensity}, where));
  return {};
}

}  // namespace brume::light_volumes

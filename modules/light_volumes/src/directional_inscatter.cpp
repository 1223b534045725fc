// Directional-light in-scatter over lit intervals in closed form (fixed scattering angle, attenuation along the sun path).
#include "brume/light_volumes/directional_inscatter.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "brume/airlight/airlight_ray.hpp"

namespace brume::light_volumes {

double directional_inscatter_interval(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase, double a,
                                      double b) {
  if (!(b > a) || ray.kt <= 0.0 || ray.irradiance <= 0.0) return 0.0;
  const double mu = glm::dot(ray.dir, ray.travel);
  const double s0 = glm::dot(ray.eye - ray.entry, ray.travel);
  // Cut [a, b] to s(x) = s0 + x mu >= 0: in front of the entry plane the light has not reached the medium.
  if (mu > 0.0) a = std::max(a, -s0 / mu);
  else if (mu < 0.0) b = std::min(b, s0 / -mu);
  else if (s0 < 0.0) return 0.0;
  if (!(b > a)) return 0.0;
  const double s_a = std::max(0.0, s0 + a * mu);
  const double k = ray.kt * (1.0 + mu);
  const double len = b - a;  // +inf only where mu > −1 (else b was cut)
  // (1 − e^{−k L}) / k without cancellation for small k L; its limit L at k = 0.
  double integral = 0.0;
  if (k == 0.0) integral = len;
  else if (std::isinf(len)) integral = 1.0 / k;
  else integral = -std::expm1(-k * len) / k;
  return ray.kt * airlight::phase_value(phase, -mu) * ray.irradiance * std::exp(-ray.kt * (s_a + a)) * integral;
}

double directional_inscatter(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase,
                             std::span<const LitInterval> lit) {
  double sum = 0.0;
  for (const LitInterval& l : lit) sum += directional_inscatter_interval(ray, phase, l.a, l.b);
  return sum;
}

double directional_antiderivative(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase, double x) {
  return directional_inscatter_interval(ray, phase, 0.0, x);
}

}  // namespace brume::light_volumes

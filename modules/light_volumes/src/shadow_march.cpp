// Ray marching against a shadow face: the nearest-texel and mesh-surface readings of the map, midpoint rule.
#include "brume/light_volumes/shadow_march.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/airlight/airlight_ray.hpp"

namespace brume::light_volumes {

bool face_lit(const ShadowFace& face, glm::dvec3 p, ShadowReading reading) {
  const glm::dvec4 c = face_coordinates(face, p);
  if (!face.orthographic && !(c.w > 0.0)) return false;  // behind the light
  if (face.orthographic && c.z < 0.0) return false;      // on the light's side of the near plane
  const double r = face.resolution;
  const auto depth_at = [&](std::uint32_t i, std::uint32_t j) { return double{face.depth[std::size_t{j} * face.resolution + i]}; };
  if (reading == ShadowReading::kTexel) {
    if (!(c.x >= 0.0 && c.x < r && c.y >= 0.0 && c.y < r)) return false;
    return c.z <= depth_at(static_cast<std::uint32_t>(c.x), static_cast<std::uint32_t>(c.y));
  }
  // Texel centres sit at i + ½: the mesh's grid spans [½, r − ½].
  const double u = c.x - 0.5, v = c.y - 0.5;
  if (!(u >= 0.0 && u <= r - 1.0 && v >= 0.0 && v <= r - 1.0)) return false;
  const auto i = static_cast<std::uint32_t>(std::min(std::floor(u), r - 2.0));
  const auto j = static_cast<std::uint32_t>(std::min(std::floor(v), r - 2.0));
  const double fu = u - i, fv = v - j;
  const double d00 = depth_at(i, j), d10 = depth_at(i + 1, j), d01 = depth_at(i, j + 1), d11 = depth_at(i + 1, j + 1);
  // The two triangles (00, 10, 11) where fu >= fv and (00, 11, 01) where fv >= fu.
  const double surface = fu >= fv ? d00 + fu * (d10 - d00) + fv * (d11 - d10) : d00 + fv * (d01 - d00) + fu * (d11 - d01);
  return c.z <= surface;
}

double march_point_inscatter(const PointLightRay& ray, const airlight::AirlightPhase& phase, const ShadowFace& face,
                             ShadowReading reading, double length, int samples) {
  const double dx = length / samples;
  double sum = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double x = (k + 0.5) * dx;
    const glm::dvec3 p = ray.eye + x * ray.dir;
    if (!face_lit(face, p, reading)) continue;
    const glm::dvec3 lp = p - ray.light;
    const double d = glm::length(lp);
    const double cos_theta = -glm::dot(lp, ray.dir) / d;  // light's travel (light -> p) against p -> eye
    sum += airlight::phase_value(phase, cos_theta) * std::exp(-ray.kt * (d + x)) / (d * d);
  }
  return ray.kt * ray.intensity * dx * sum;
}

double march_directional_inscatter(const DirectionalLightRay& ray, const airlight::AirlightPhase& phase,
                                   const ShadowFace& face, ShadowReading reading, double length, int samples) {
  const double dx = length / samples;
  const double p_theta = airlight::phase_value(phase, -glm::dot(ray.dir, ray.travel));
  double sum = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double x = (k + 0.5) * dx;
    const glm::dvec3 p = ray.eye + x * ray.dir;
    const double s = glm::dot(p - ray.entry, ray.travel);
    if (s < 0.0 || !face_lit(face, p, reading)) continue;
    sum += std::exp(-ray.kt * (s + x));
  }
  return ray.kt * p_theta * ray.irradiance * dx * sum;
}

}  // namespace brume::light_volumes

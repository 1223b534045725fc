// The in-scatter bound's light radius and the ray-segment distance, in the shader's float order.
#include "brume/airlight/inscatter_cull.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace brume::airlight {

float inscatter_cull_scale(float g, float cutoff_w_per_m2_sr) {
  const float a = std::abs(g);
  const float pi = std::numbers::pi_v<float>;
  const float p_max = (1.0f + a) / (4.0f * pi * (1.0f - a) * (1.0f - a));
  return p_max * pi / cutoff_w_per_m2_sr;
}

float inscatter_cull_radius_m(glm::vec3 intensity_w_per_sr, float dsv, glm::vec3 kt, glm::vec3 albedo, float scale) {
  float b = 0.0f;
  for (int c = 0; c < 3; ++c) b = std::max(b, albedo[c] * kt[c] * intensity_w_per_sr[c] * std::exp(-kt[c] * dsv));
  return b * scale;
}

float ray_segment_distance_m(glm::vec3 s, glm::vec3 dir, float d_vp) {
  float t = std::max(glm::dot(s, dir), 0.0f);
  if (d_vp >= 0.0f) t = std::min(t, d_vp);
  return glm::length(s - t * dir);
}

}  // namespace brume::airlight

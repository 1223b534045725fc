// Float RSM texel flux, Fresnel, the texel's virtual point light on SH and the exit factor.
#include "brume/sslpv/sslpv_texel_math.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace brume::sslpv {
namespace {
constexpr float kInvTwoSqrtPi = 0.28209479177387814f;  // Y00 = 1 / (2 sqrt(pi)): (1/pi) sqrt(pi)/2
constexpr float kInvSqrtThreePi = 0.32573500793527993f;  // (1/pi) sqrt(pi/3)
constexpr float kY1 = 0.48860251190291992f;              // sqrt(3 / (4 pi))
}  // namespace

float rsm_texel_solid_angle(float t, float texels, float fx, float fy) {
  const float u = 2.0f * fx / texels - 1.0f, v = 2.0f * fy / texels - 1.0f;
  const float cos_t = 1.0f / std::sqrt(1.0f + (u * u + v * v) * (t * t));
  const float side = 2.0f * t / texels;
  return side * side * cos_t * cos_t * cos_t;
}

glm::vec3 rsm_texel_flux(const RsmFaceBlock& f, float fx, float fy, glm::vec3 p) {
  const int type = static_cast<int>(f.light.w);
  const glm::vec3 e(f.intensity);
  if (type == SSLPV_LIGHT_DIRECTIONAL) return e * f.frame.y;
  const glm::vec3 to_p = p - glm::vec3(f.light);
  const float d2 = glm::dot(to_p, to_p);
  float w = 1.0f;
  if (f.intensity.w > 0.0f) {
    const float q = d2 / (f.intensity.w * f.intensity.w);
    const float r = std::clamp(1.0f - q * q, 0.0f, 1.0f);
    w = r * r;
  }
  if (type == SSLPV_LIGHT_SPOT) {
    const float cd = glm::dot(to_p / std::sqrt(std::max(d2, 1e-20f)), glm::vec3(f.spot));
    const float t = std::clamp((cd - f.spot.w) / std::max(f.frame.x - f.spot.w, 1e-3f), 0.0f, 1.0f);
    w *= t * t;
  }
  return e * (w * rsm_texel_solid_angle(f.frame.y, f.frame.z, fx, fy));
}

float fresnel_transmittance_f(float cos_i, float eta) {
  const float ci = std::clamp(cos_i, 0.0f, 1.0f);
  const float s2t = (1.0f - ci * ci) / (eta * eta);
  if (s2t >= 1.0f) return 0.0f;
  const float ct = std::sqrt(1.0f - s2t);
  const float rs = (ci - eta * ct) / (ci + eta * ct);
  const float rp = (eta * ci - ct) / (eta * ci + ct);
  return 1.0f - 0.5f * (rs * rs + rp * rp);
}

bool texel_vpl_per_flux(glm::vec3 w, glm::vec3 n, float eta, std::array<float, 4>& c) {
  const float cos_i = -glm::dot(w, n);
  if (!(cos_i > 0.0f)) return false;
  const float inv = 1.0f / eta;
  const float k = 1.0f - inv * inv * (1.0f - cos_i * cos_i);
  if (k <= 0.0f) return false;
  const glm::vec3 wt = glm::normalize(inv * w + (inv * cos_i - std::sqrt(k)) * n);
  const float t = fresnel_transmittance_f(cos_i, eta);
  c = {t * kInvTwoSqrtPi, t * kInvSqrtThreePi * wt.y, t * kInvSqrtThreePi * wt.z, t * kInvSqrtThreePi * wt.x};
  return true;
}

float exit_factor_f(const std::array<float, 4>& c, glm::vec3 n) {
  const float c10 = n.y * c[1] + n.z * c[2] + n.x * c[3];
  return 2.0f * (kInvTwoSqrtPi * c[0] + 0.5f * kY1 * c10);
}

}  // namespace brume::sslpv

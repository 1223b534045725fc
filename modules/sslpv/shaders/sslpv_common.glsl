// The SSLPV float arithmetic shared by its passes; sslpv_texel_math.cpp is the same, operation for operation.
#include "sslpv_layout.h"

const float SSLPV_INV_TWO_SQRT_PI = 0.28209479177387814;  // Y00 = (1/pi) sqrt(pi)/2
const float SSLPV_INV_SQRT_THREE_PI = 0.32573500793527993;  // (1/pi) sqrt(pi/3)
const float SSLPV_Y1 = 0.48860251190291992;               // sqrt(3 / (4 pi))

float sslpv_texel_solid_angle(float t, float texels, float fx, float fy) {
  float u = 2.0 * fx / texels - 1.0, v = 2.0 * fy / texels - 1.0;
  float cos_t = 1.0 / sqrt(1.0 + (u * u + v * v) * (t * t));
  float side = 2.0 * t / texels;
  return side * side * cos_t * cos_t * cos_t;
}

float sslpv_fresnel_transmittance(float cos_i, float eta) {
  float ci = clamp(cos_i, 0.0, 1.0);
  float s2t = (1.0 - ci * ci) / (eta * eta);
  if (s2t >= 1.0) return 0.0;
  float ct = sqrt(1.0 - s2t);
  float rs = (ci - eta * ct) / (ci + eta * ct);
  float rp = (eta * ci - ct) / (eta * ci + ct);
  return 1.0 - 0.5 * (rs * rs + rp * rp);
}

// False when nothing enters (light from behind, total internal reflection); c: SH per unit flux.
bool sslpv_texel_vpl_per_flux(vec3 w, vec3 n, float eta, out vec4 c) {
  c = vec4(0.0);
  float cos_i = -dot(w, n);
  if (!(cos_i > 0.0)) return false;
  float inv = 1.0 / eta;
  float k = 1.0 - inv * inv * (1.0 - cos_i * cos_i);
  if (k <= 0.0) return false;
  vec3 wt = normalize(inv * w + (inv * cos_i - sqrt(k)) * n);
  float t = sslpv_fresnel_transmittance(cos_i, eta);
  c = vec4(t * SSLPV_INV_TWO_SQRT_PI, t * SSLPV_INV_SQRT_THREE_PI * wt.y, t * SSLPV_INV_SQRT_THREE_PI * wt.z,
           t * SSLPV_INV_SQRT_THREE_PI * wt.x);
  return true;
}

float sslpv_exit_factor(vec4 c, vec3 n) {
  float c10 = n.y * c.y + n.z * c.z + n.x * c.w;
  return 2.0 * (SSLPV_INV_TWO_SQRT_PI * c.x + 0.5 * SSLPV_Y1 * c10);
}

uint sslpv_padded_index(uvec3 d, uvec3 c) { return ((c.z + 1u) * (d.y + 2u) + (c.y + 1u)) * (d.x + 2u) + (c.x + 1u); }
uint sslpv_padded_cells(uvec3 d) { return (d.x + 2u) * (d.y + 2u) * (d.z + 2u); }

// RSM texel solid angles and the frustum's exact solid angle.
#include "brume/sslpv/rsm_solid_angle.hpp"

#include <cmath>

#include "brume/math/constants.hpp"
#include "brume/sslpv/sslpv_error.hpp"

namespace brume::sslpv {

Status validate_shadow_map(const ShadowMapDesc& d) {
  if (!(d.fov > 0.0 && d.fov < math::kPi))
    return make_error(SslpvErrc::bad_shadow_map, "ShadowMapDesc: fov = {} rad is not in (0, pi)", d.fov);
  if (!(std::isfinite(d.alpha) && d.alpha > 0.0))
    return make_error(SslpvErrc::bad_shadow_map, "ShadowMapDesc: alpha = {} is not finite and > 0", d.alpha);
  if (d.nx < 1 || d.ny < 1)
    return make_error(SslpvErrc::bad_shadow_map, "ShadowMapDesc: resolution {}x{} has no texel", d.nx, d.ny);
  return {};
}

double rsm_texel_solid_angle(const ShadowMapDesc& d, std::uint32_t i, std::uint32_t j) {
  const double t = std::tan(0.5 * d.fov);
  const double u = (2.0 * (i + 0.5) / d.nx - 1.0) * t;
  const double v = (2.0 * (j + 0.5) / d.ny - 1.0) * d.alpha * t;
  const double cos_theta = 1.0 / std::sqrt(1.0 + u * u + v * v);
  return 4.0 * d.alpha * t * t * cos_theta * cos_theta * cos_theta / (static_cast<double>(d.nx) * d.ny);
}

double rsm_solid_angle_sum(const ShadowMapDesc& d) {
  double s = 0.0;
  for (std::uint32_t j = 0; j < d.ny; ++j)
    for (std::uint32_t i = 0; i < d.nx; ++i) s += rsm_texel_solid_angle(d, i, j);
  return s;
}

double rsm_frustum_solid_angle(const ShadowMapDesc& d) {
  const double a = std::tan(0.5 * d.fov);
  const double b = d.alpha * a;
  return 4.0 * std::asin(a * b / std::sqrt((1.0 + a * a) * (1.0 + b * b)));
}

}  // namespace brume::sslpv

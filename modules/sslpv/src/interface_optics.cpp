// Snell and Fresnel at a smooth interface; the texel's virtual point light on SH.
#include "brume/sslpv/interface_optics.hpp"

#include <cmath>

#include "brume/math/constants.hpp"

namespace brume::sslpv {

double fresnel_transmittance(double cos_i, double eta) {
  if (eta == 1.0) return 1.0;  // no interface; the formulas below are 0/0 at grazing incidence
  const double ci = std::fmin(1.0, std::fmax(0.0, cos_i));
  const double sin_t2 = (1.0 - ci * ci) / (eta * eta);
  if (sin_t2 >= 1.0) return 0.0;
  const double ct = std::sqrt(1.0 - sin_t2);
  const double rs = (ci - eta * ct) / (ci + eta * ct);
  const double rp = (eta * ci - ct) / (eta * ci + ct);
  return 1.0 - 0.5 * (rs * rs + rp * rp);
}

std::optional<Dir3> refract(Dir3 d, Dir3 n, double eta) {
  const double ci = -(d.x * n.x + d.y * n.y + d.z * n.z);
  const double r = 1.0 / eta;
  const double k = 1.0 - r * r * (1.0 - ci * ci);
  if (k < 0.0) return std::nullopt;
  const double a = r * ci - std::sqrt(k);
  return Dir3{r * d.x + a * n.x, r * d.y + a * n.y, r * d.z + a * n.z};
}

Sh2 vpl_sh(double flux, double transmittance, Dir3 wt) {
  Sh2 c = sh2_clamped_cosine(wt);
  const double s = transmittance * flux / math::kPi;
  for (double& v : c) v *= s;
  return c;
}

}  // namespace brume::sslpv

// 2-band real SH: basis, clamped cosine, rotation of band 1 into a normal frame, exit factor.
#include "brume/sslpv/sh2.hpp"

#include <cmath>

#include "brume/math/constants.hpp"

namespace brume::sslpv {

Sh2 sh2_basis(Dir3 w) { return {kY00, kY1 * w.y, kY1 * w.z, kY1 * w.x}; }

double sh2_eval(const Sh2& c, Dir3 w) {
  const Sh2 y = sh2_basis(w);
  return c[0] * y[0] + c[1] * y[1] + c[2] * y[2] + c[3] * y[3];
}

double sh2_flux(const Sh2& c) { return 2.0 * std::sqrt(math::kPi) * c[0]; }

Sh2 sh2_clamped_cosine(Dir3 n) {
  const double a0 = std::sqrt(math::kPi) / 2.0;
  const double a1 = std::sqrt(math::kPi / 3.0);
  return {a0, a1 * n.y, a1 * n.z, a1 * n.x};
}

double sh2_c10_in_normal_frame(const Sh2& c, Dir3 n) {
  // The paper's Euler-angle form, kept literally so the test against quadrature checks it and not
  // a shortcut; atan2 picks the quadrant that tan(alpha) = ny/nx leaves open.
  const double beta = std::acos(std::fmax(-1.0, std::fmin(1.0, n.z)));
  const double alpha = (n.x == 0.0 && n.y == 0.0) ? 0.0 : std::atan2(n.y, n.x);
  return std::sin(alpha) * std::sin(beta) * c[1] + std::cos(beta) * c[2] + std::cos(alpha) * std::sin(beta) * c[3];
}

double sh2_exit_factor(const Sh2& c, Dir3 n) {
  return 2.0 * (kY00 * c[0] + 0.5 * kY1 * sh2_c10_in_normal_frame(c, n));
}

}  // namespace brume::sslpv

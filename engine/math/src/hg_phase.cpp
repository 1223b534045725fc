// Henyey–Greenstein phase and its Legendre expansion (moments g^k).
#include "brume/math/hg_phase.hpp"

#include <cmath>

#include "brume/base/assert.hpp"
#include "brume/math/constants.hpp"

namespace brume::math {

double hg_phase(double g, double cos_theta) {
  BRUME_ASSERT(std::abs(g) < 1.0, "HG asymmetry must lie in (-1, 1)");
  const double denom = 1.0 + g * g - 2.0 * g * cos_theta;
  return (1.0 - g * g) * kInvFourPi / (denom * std::sqrt(denom));
}

double hg_legendre_phase(double g, int order, double cos_theta) {
  BRUME_ASSERT(order >= 0, "Legendre order must be non-negative");
  double sum = 1.0;  // k = 0 term
  double p_prev = 1.0;
  double p = cos_theta;
  double gk = 1.0;
  for (int k = 1; k <= order; ++k) {
    gk *= g;
    sum += (2.0 * k + 1.0) * gk * p;
    const double next = ((2.0 * k + 1.0) * cos_theta * p - k * p_prev) / (k + 1.0);
    p_prev = p;
    p = next;
  }
  return sum * kInvFourPi;
}

}  // namespace brume::math

// Legendre recurrence: (k+1) P_{k+1} = (2k+1) x P_k - k P_{k-1}.
#include "brume/math/legendre.hpp"

#include "brume/base/assert.hpp"

namespace brume::math {

double legendre_p(int k, double x) {
  BRUME_ASSERT(k >= 0, "Legendre order must be non-negative");
  if (k == 0) return 1.0;
  double p_prev = 1.0;
  double p = x;
  for (int n = 1; n < k; ++n) {
    const double next = ((2.0 * n + 1.0) * x * p - n * p_prev) / (n + 1.0);
    p_prev = p;
    p = next;
  }
  return p;
}

void legendre_p_all(double x, std::span<double> out) {
  if (out.empty()) return;
  out[0] = 1.0;
  if (out.size() == 1) return;
  out[1] = x;
  for (std::size_t n = 1; n + 1 < out.size(); ++n) {
    const double dn = static_cast<double>(n);
    out[n + 1] = ((2.0 * dn + 1.0) * x * out[n] - dn * out[n - 1]) / (dn + 1.0);
  }
}

}  // namespace brume::math

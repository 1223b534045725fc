// Gauss–Legendre nodes: Newton iteration on P_n from the Tricomi initial guess; weights from P_n'.
#include "brume/math/gauss_legendre.hpp"

#include <cmath>

#include "brume/base/assert.hpp"
#include "brume/math/constants.hpp"

namespace brume::math {

GaussLegendreRule gauss_legendre_rule(int n) {
  BRUME_ASSERT(n >= 1, "Gauss-Legendre rule needs n >= 1");
  GaussLegendreRule rule;
  const auto un = static_cast<std::size_t>(n);
  rule.nodes.resize(un);
  rule.weights.resize(un);
  const double dn = n;
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(kPi * (i + 0.75) / (dn + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 1; k < n; ++k) {
        const double p2 = ((2.0 * k + 1.0) * x * p1 - k * p0) / (k + 1.0);
        p0 = p1;
        p1 = p2;
      }
      dp = dn * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    rule.nodes[un - 1 - static_cast<std::size_t>(i)] = x;
    rule.nodes[static_cast<std::size_t>(i)] = -x;
    rule.weights[un - 1 - static_cast<std::size_t>(i)] = w;
    rule.weights[static_cast<std::size_t>(i)] = w;
  }
  return rule;
}

}  // namespace brume::math

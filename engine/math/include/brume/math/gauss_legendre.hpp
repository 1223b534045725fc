// Gauss–Legendre rules of any order on [-1, 1] (nodes by Newton on P_n), for fixed-cost quadrature.
#pragma once

#include <vector>

namespace brume::math {

struct GaussLegendreRule {
  std::vector<double> nodes;    // ascending, in (-1, 1)
  std::vector<double> weights;  // sum to 2
};

// Exact for polynomials of degree <= 2n-1. n >= 1.
[[nodiscard]] GaussLegendreRule gauss_legendre_rule(int n);

}  // namespace brume::math

// Legendre polynomials P_k(x) by the three-term recurrence (stable on [-1, 1] for every order used here).
#pragma once

#include <span>

namespace brume::math {

// P_k(x) for one k >= 0.
[[nodiscard]] double legendre_p(int k, double x);

// out[k] = P_k(x) for k = 0 .. out.size()-1 (one recurrence pass for all orders).
void legendre_p_all(double x, std::span<double> out);

}  // namespace brume::math

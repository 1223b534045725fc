// Quadrature for the translucent-BRDF tests, written independently of the module's closed forms:
// composite Gauss-Legendre in t = ln r, where the dipole's integrands are smooth and of bounded
// width over many decades of r.
#pragma once

#include <cmath>
#include <functional>

#include "brume/math/gauss_legendre.hpp"

namespace brume::translucent_brdf::quad {

// integral_{r0}^{r1} f(r) dr over [r0, r1] split into `panels` panels equal in ln r, 20 nodes each.
inline double integrate_log_r(const std::function<double(double)>& f, double r0, double r1, int panels = 400) {
  static const math::GaussLegendreRule gl = math::gauss_legendre_rule(20);
  const double t0 = std::log(r0), t1 = std::log(r1), h = (t1 - t0) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = t0 + p * h;
    for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
      const double t = a + 0.5 * h * (gl.nodes[i] + 1.0);
      const double r = std::exp(t);
      sum += 0.5 * h * gl.weights[i] * f(r) * r;  // dr = r dt
    }
  }
  return sum;
}

}  // namespace brume::translucent_brdf::quad

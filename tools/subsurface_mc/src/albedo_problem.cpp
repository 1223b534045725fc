// Chandrasekhar's H-function by fixed-point iteration of its nonlinear integral equation.
#include "brume/subsurface_mc/albedo_problem.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "brume/math/gauss_legendre.hpp"

namespace brume::subsurface_mc {

double chandrasekhar_h(double albedo, double mu) {
  // Nodes mu = t^2 on a Gauss-Legendre rule in t: H behaves like 1 + c mu ln mu near 0, which the
  // substitution makes smooth.
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(64);
  const std::size_t n = gl.nodes.size();
  std::vector<double> x(n), w(n), h(n, 1.0), next(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.5 * (gl.nodes[i] + 1.0);
    x[i] = t * t;
    w[i] = gl.weights[i] * t;  // 0.5 dt * 2t
  }
  auto integral = [&](double m) {
    double sum = 0.0;
    for (std::size_t j = 0; j < n; ++j) sum += w[j] * h[j] / (m + x[j]);
    return sum;
  };
  auto h_of = [&](double m) { return 1.0 / (1.0 - 0.5 * albedo * m * integral(m)); };
  // H = 1 / (1 - (albedo/2) mu integral_0^1 H(mu') / (mu + mu') dmu'), iterated from H = 1: it rises
  // monotonically to the fixed point, slowly as albedo -> 1.
  for (int it = 0; it < 100000; ++it) {
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      next[i] = h_of(x[i]);
      change = std::max(change, std::fabs(next[i] - h[i]));
    }
    h.swap(next);
    if (change < 1e-13) break;
  }
  return h_of(mu);
}

double isotropic_plane_albedo(double albedo, double mu0) {
  return 1.0 - chandrasekhar_h(albedo, mu0) * std::sqrt(1.0 - albedo);
}

}  // namespace brume::subsurface_mc

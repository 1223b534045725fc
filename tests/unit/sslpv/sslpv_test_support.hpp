// Quadrature on the sphere for the SSLPV tests, written here independently of the module: a
// Gauss-Legendre rule in mu = cos(theta) about a pole times a uniform rule in phi. Over the whole
// sphere (mu in [-1, 1]) with n_mu >= 2 and n_phi >= 3 it integrates every polynomial of degree <= 2
// in the direction exactly; over the hemisphere about the pole (mu in [0, 1]) likewise.
#pragma once

#include <cmath>
#include <vector>

#include "brume/math/constants.hpp"
#include "brume/math/gauss_legendre.hpp"
#include "brume/sslpv/sh2.hpp"

namespace brume::sslpv::test {

struct WeightedDir {
  Dir3 w;
  double weight;
};

inline Dir3 normalize(Dir3 a) {
  const double l = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return {a.x / l, a.y / l, a.z / l};
}

inline double dot(Dir3 a, Dir3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// A rule about `pole` (unit); hemisphere: only mu in [0, 1].
inline std::vector<WeightedDir> sphere_rule(Dir3 pole, int n_mu, int n_phi, bool hemisphere) {
  // Any tangent frame of the pole: Gram-Schmidt of the axis least aligned with it.
  Dir3 a = std::fabs(pole.x) < 0.6 ? Dir3{1, 0, 0} : Dir3{0, 1, 0};
  const double d = dot(a, pole);
  const Dir3 t1 = normalize({a.x - d * pole.x, a.y - d * pole.y, a.z - d * pole.z});
  const Dir3 t2{pole.y * t1.z - pole.z * t1.y, pole.z * t1.x - pole.x * t1.z, pole.x * t1.y - pole.y * t1.x};
  const math::GaussLegendreRule gl = math::gauss_legendre_rule(n_mu);
  std::vector<WeightedDir> out;
  for (std::size_t i = 0; i < gl.nodes.size(); ++i) {
    const double mu = hemisphere ? 0.5 * (gl.nodes[i] + 1.0) : gl.nodes[i];
    const double wmu = hemisphere ? 0.5 * gl.weights[i] : gl.weights[i];
    const double s = std::sqrt(1.0 - mu * mu);
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.25) * math::kTwoPi / n_phi;
      const double cp = std::cos(phi), sp = std::sin(phi);
      out.push_back({{mu * pole.x + s * (cp * t1.x + sp * t2.x), mu * pole.y + s * (cp * t1.y + sp * t2.y),
                      mu * pole.z + s * (cp * t1.z + sp * t2.z)},
                     wmu * math::kTwoPi / n_phi});
    }
  }
  return out;
}

// n roughly uniform unit directions (a Fibonacci spiral) plus the six axes and a few exact
// degenerate places (xy plane, the -x axis where atan2 jumps).
inline std::vector<Dir3> test_directions(int n) {
  std::vector<Dir3> d = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
                         normalize({1, 1, 0}), normalize({-1, -1e-300, 0}), normalize({-1, 1e-9, 0})};
  const double golden = math::kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1.0 - z * z);
    d.push_back({r * std::cos(golden * i), r * std::sin(golden * i), z});
  }
  return d;
}

}  // namespace brume::sslpv::test

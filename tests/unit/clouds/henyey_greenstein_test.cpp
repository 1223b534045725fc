// The HG phase function and its sampling over the whole range of g: the phase integrates to 1
// over the sphere and its mean cosine is g (quadrature); sampled cosines have mean g and second
// moment (1 + 2 g^2) / 3 (HG's Legendre coefficients g^l), and the CDF matches at fixed points.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/math/split_mix64.hpp"

using namespace brume::clouds;

namespace {

constexpr double kGs[] = {-0.95, -0.5, 0.0, 1e-7, 0.3, 0.85, 0.9, 0.99};

// int over mu in [-1, 1] of f(mu) 2 pi d mu, midpoints in theta (mu = -cos(pi t)): the nodes
// cluster at mu = +-1, where the peaks are.
template <class F>
double sphere_integral(F&& f) {
  const int n = 200000;
  double s = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) / n;  // mu from -1 to 1, denser at both ends
    const double mu = -std::cos(std::numbers::pi * t);
    const double dmu = std::numbers::pi * std::sin(std::numbers::pi * t) / n;
    s += f(mu) * 2.0 * std::numbers::pi * dmu;
  }
  return s;
}

}  // namespace

TEST_CASE("HG phase: normalised, mean cosine g, over the range of g", "[null]") {
  for (const double g : kGs) {
    const double norm = sphere_integral([&](double mu) { return hg_phase(g, mu); });
    const double mean = sphere_integral([&](double mu) { return mu * hg_phase(g, mu); });
    INFO("g = " << g);
    // The peak of g = 0.99 is ~1e-2 rad wide: 2e5 nodes in theta resolve it far below 1e-5.
    CHECK(std::abs(norm - 1.0) < 1e-5);
    CHECK(std::abs(mean - g) < 1e-5);
  }
}

TEST_CASE("HG sampling: sampled cosines have HG's first two moments and CDF", "[null]") {
  for (const double g : kGs) {
    brume::math::SplitMix64 rng(42);
    const int n = 400000;
    double m1 = 0.0, m2 = 0.0, below_zero = 0.0;
    int outside = 0;
    for (int i = 0; i < n; ++i) {
      const double mu = hg_sample_cos(g, rng.uniform_double());
      outside += (mu < -1.0 || mu > 1.0) ? 1 : 0;
      m1 += mu;
      m2 += mu * mu;
      below_zero += mu < 0.0 ? 1.0 : 0.0;
    }
    CHECK(outside == 0);
    m1 /= n;
    m2 /= n;
    below_zero /= n;
    // P(mu < 0) = int_{-1}^{0} 2 pi p d mu = (1 - g^2) / (2 g) (1 / sqrt(1 + g^2) - 1 / (1 + g)) (g != 0).
    const double p_back = std::abs(g) < 1e-6 ? 0.5 : (1.0 - g * g) / (2.0 * g) * (1.0 / std::sqrt(1.0 + g * g) - 1.0 / (1.0 + g));
    INFO("g = " << g << ": mean " << m1 << ", second moment " << m2 << ", P(mu < 0) " << below_zero);
    // Standard errors with n = 4e5: at most sqrt(1 / n) = 1.6e-3 for the moments; 5 of them.
    CHECK(std::abs(m1 - g) < 8e-3);
    CHECK(std::abs(m2 - (1.0 + 2.0 * g * g) / 3.0) < 8e-3);
    CHECK(std::abs(below_zero - p_back) < 4e-3);
  }
}

// dipole_sample_radius: the exact inverse of the radial CDF, and a histogram of its radii against
// 2 pi r Rd(r) / Rd_total integrated by quadrature over each bin.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "brume/translucent_brdf/dipole.hpp"
#include "translucent_brdf_test_support.hpp"

using namespace brume::translucent_brdf;

namespace {

constexpr double kPi = 3.14159265358979323846;

// u in [0, 1) from 53 random bits: the same sequence on every standard library.
double unit(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

const DipoleMaterial kMaterials[] = {{2.29, 0.003, 1.3}, {0.15, 0.19, 1.3}, {7.38, 0.0002, 1.3},
                                     {1.0, 0.0, 1.5},    {0.5, 0.5, 1.0},   {100.0, 1.0, 3.0}};

}  // namespace

TEST_CASE("dipole_sample_radius inverts the radial CDF over all of [0, 1)", "[null][translucent_brdf]") {
  const double us[] = {0.0, 1e-300, 1e-12, 1e-6, 0.01, 0.25, 0.5 - 1e-16, 0.5, 0.75, 0.99, 1.0 - 1e-9,
                       std::nextafter(1.0, 0.0)};
  for (const DipoleMaterial& m : kMaterials) {
    INFO("sigma_s' = " << m.sigma_s_prime << ", sigma_a = " << m.sigma_a << ", eta = " << m.eta);
    const DipoleCoefficients c = dipole_coefficients(m);
    const double total = dipole_rd_total(c);
    double prev = -1.0;
    for (double u : us) {
      INFO("u = " << u);
      const double r = dipole_sample_radius(c, u);
      CHECK(std::isfinite(r));
      CHECK(r >= prev);  // monotone in u
      prev = r;
      // The CDF's closed form carries ~1e-16 of the total in absolute error; so does the root.
      CHECK(std::fabs(dipole_rd_within(c, r) / total - u) < 1e-12);
    }
    CHECK(dipole_sample_radius(c, 0.0) == 0.0);
  }
}

TEST_CASE("Sampled radii follow 2 pi r Rd(r) / Rd_total (histogram against quadrature)", "[null][translucent_brdf]") {
  constexpr int kN = 100000;
  for (const DipoleMaterial& m : kMaterials) {
    INFO("sigma_s' = " << m.sigma_s_prime << ", sigma_a = " << m.sigma_a << ", eta = " << m.eta);
    const DipoleCoefficients c = dipole_coefficients(m);
    const double total = dipole_rd_total(c);
    // 30 bins equal in ln r from 0.01 zr to 100 zv, plus the two open ends.
    std::vector<double> edges{0.0};
    const double lo = 0.01 * c.zr, hi = 100.0 * c.zv;
    for (int i = 0; i <= 30; ++i) edges.push_back(lo * std::pow(hi / lo, i / 30.0));
    edges.push_back(std::numeric_limits<double>::infinity());
    std::vector<int> counts(edges.size() - 1, 0);
    std::mt19937_64 g(17);
    for (int i = 0; i < kN; ++i) {
      const double r = dipole_sample_radius(c, unit(g));
      std::size_t b = 0;
      while (!(r < edges[b + 1])) ++b;
      ++counts[b];
    }
    auto pdf = [&](double r) { return 2.0 * kPi * r * dipole_rd(c, r) / total; };
    double mass_sum = 0.0;
    for (std::size_t b = 0; b < counts.size(); ++b) {
      double p;
      if (b == 0)
        p = dipole_rd(c, 0.0) * kPi * lo * lo / total;  // Rd is flat below 0.01 zr to ~1e-4
      else if (b + 1 == counts.size())
        p = std::max(0.0, 1.0 - mass_sum);  // what the quadrature left; ~1e-8 of rounding below 0
      else
        p = quad::integrate_log_r(pdf, edges[b], edges[b + 1], 8);
      mass_sum += p;
      INFO("bin " << b << " [" << edges[b] << ", " << edges[b + 1] << "): expected " << kN * p << ", got " << counts[b]);
      // Binomial count: 5 standard deviations, plus one count for the bins of tiny mass.
      CHECK(std::fabs(counts[b] - kN * p) <= 5.0 * std::sqrt(kN * p * (1.0 - p)) + 1.0);
    }
  }
}

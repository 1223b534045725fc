// The low-density segment functions: Poisson weights against their moments (sum 1, mean D,
// variance D), the i-fold HG convolution against tests/data/reference/hg_convolution.json
// (an independent numerical convolution), the phase's bin integrals against its normalisation,
// and a uniform viewing cube against the closed form sum_{i>=1} e^{-D} (aD)^i / i! = e^{-D}(e^{aD} - 1).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_low_density.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::clouds;

TEST_CASE("Low density: Poisson weights sum to 1 with mean and variance D", "[null]") {
  for (const double D : {1e-8, 1e-3, 0.1, 1.0, 5.0, 30.0, 200.0}) {
    const auto n = static_cast<std::size_t>(D + 20.0 * std::sqrt(D) + 40.0);
    auto q = poisson_weights(D, n);
    REQUIRE(q.ok());
    double sum = 0.0, mean = 0.0, second = 0.0;
    for (std::size_t i = 0; i < q->size(); ++i) {
      const double x = static_cast<double>(i);
      sum += (*q)[i];
      mean += x * (*q)[i];
      second += x * x * (*q)[i];
    }
    const double var = second - mean * mean;
    std::printf("poisson D %g: sum - 1 = %.2e, mean / D - 1 = %.2e, variance / D - 1 = %.2e\n", D, sum - 1.0, mean / D - 1.0,
                var / D - 1.0);
    CHECK(std::abs(sum - 1.0) < 1e-12);
    CHECK(std::abs(mean / D - 1.0) < 1e-10);
    CHECK(std::abs(var / D - 1.0) < (D < 1e-6 ? 1e-4 : 1e-8));  // var = E[i^2] - D^2 cancels at tiny D
    // The first terms in closed form.
    CHECK((*q)[0] == Approx(std::exp(-D)).epsilon(1e-13));
    CHECK((*q)[1] == Approx(D * std::exp(-D)).epsilon(1e-13));
  }
  auto zero = poisson_weights(0.0, 3);
  REQUIRE(zero.ok());
  CHECK(*zero == std::vector<double>{1.0, 0.0, 0.0, 0.0});
  for (const double bad : {-1e-9, std::nan(""), std::numeric_limits<double>::infinity()}) {
    auto r = poisson_weights(bad, 3);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Catch::Contains("optical_depth"));
  }
}

TEST_CASE("Low density: the i-fold HG convolution matches the reference's numerical convolution", "[null]") {
  const auto ref = brume::test::load_reference("hg_convolution.json");
  const double g = ref["g"].get<double>();
  double worst = 0.0;
  std::size_t n = 0;
  for (const auto& [key, order] : {std::pair{"i2", std::size_t{2}}, std::pair{"i3", std::size_t{3}}}) {
    for (const auto& row : ref[key]) {
      auto v = hg_convolved(g, order, std::cos(row["theta"].get<double>()));
      REQUIRE(v.ok());
      const double expect = row["conv_numeric"].get<double>();
      worst = std::max(worst, std::abs(*v / expect - 1.0));
      ++n;
    }
  }
  for (const auto& row : ref["also_g0.5_i2"]) {
    auto v = hg_convolved(0.5, 2, std::cos(row["theta"].get<double>()));
    REQUIRE(v.ok());
    worst = std::max(worst, std::abs(*v / row["conv"].get<double>() - 1.0));
    ++n;
  }
  std::printf("hg convolution: %zu reference points, worst relative difference %.2e\n", n, worst);
  CHECK(n == 19);
  CHECK(worst < 1e-12);
  CHECK_THAT(hg_convolved(0.5, 0, 1.0).error().message, Catch::Contains("order: 0"));
  CHECK_THAT(hg_convolved(1.0, 2, 1.0).error().message, Catch::Contains("g: 1"));
  CHECK_THAT(hg_convolved(0.5, 2, 1.5).error().message, Catch::Contains("cos_theta"));
}

TEST_CASE("Low density: the phase's bin integrals sum to 1 and converge with the subcells", "[null]") {
  const glm::dvec3 dirs[] = {glm::dvec3(0, 0, 1), glm::normalize(glm::dvec3(1, 1, 1)), glm::normalize(glm::dvec3(0.3, -0.8, 0.52)),
                             glm::normalize(glm::dvec3(1.0, std::tan(std::numbers::pi / 8.0), 0.0))};  // a bin edge
  for (const double g : {-0.5, 0.0, 0.5, 0.85, 0.9 * 0.9}) {
    double worst12 = 0.0, worst36 = 0.0;
    for (const glm::dvec3& w : dirs) {
      double s12 = 0.0, s36 = 0.0;
      for (const double v : hg_bin_integrals(g, w, 12)) s12 += v;
      for (const double v : hg_bin_integrals(g, w, 36)) s36 += v;
      worst12 = std::max(worst12, std::abs(s12 - 1.0));
      worst36 = std::max(worst36, std::abs(s36 - 1.0));
    }
    std::printf("hg bin integrals g %.2f: |sum - 1| %.2e (12 subcells), %.2e (36)\n", g, worst12, worst36);
    if (g == 0.0) {
      CHECK(worst12 < 1e-12);  // exact solid angles
    } else {
      CHECK(worst12 < 2e-3);
      CHECK(worst36 <= worst12);
    }
  }
}

TEST_CASE("Low density: a uniform viewing cube gives e^{-D} (e^{aD} - 1) L", "[null]") {
  ViewingCube cube;
  cube.radiance.fill(2.5);
  const glm::dvec3 w = glm::normalize(glm::dvec3(0.2, -0.3, 0.9));
  for (const double D : {1e-6, 0.01, 0.3, 1.0, 4.0, 12.0}) {
    for (const double a : {0.0, 0.5, 0.9, 1.0}) {
      auto r = low_density_weights(D, a, 0.0, w);  // isotropic: every bin integral exact
      REQUIRE(r.ok());
      const double expect = std::exp(-D) * std::expm1(a * D);
      CHECK(r->scattered == Approx(expect).epsilon(2e-6).margin(1e-300));
      CHECK(apply_weights(*r, cube) == Approx(2.5 * expect).epsilon(2e-6).margin(1e-300));
    }
  }
  // Forward-peaked phase: the same total up to the bin quadrature of the sharpest order.
  auto r = low_density_weights(2.0, 0.99, 0.85, w);
  REQUIRE(r.ok());
  const double expect = std::exp(-2.0) * std::expm1(0.99 * 2.0);
  std::printf("low density g 0.85, D 2: %zu orders, cube / closed form - 1 = %.2e\n", r->orders,
              apply_weights(*r, cube) / (2.5 * expect) - 1.0);
  CHECK(apply_weights(*r, cube) == Approx(2.5 * expect).epsilon(2e-3));
  CHECK(r->orders >= 10);
}

TEST_CASE("Low density: a thin segment scatters once: a D p_g integrated over the lit bin", "[null]") {
  // Light only in the bin the eye looks along (forward scattering) and, separately, in the bin
  // opposite: the forward one is brighter by the phase's peak, and both are linear in D.
  const glm::dvec3 w = glm::normalize(glm::dvec3(0.1, 0.2, 1.0));
  const std::size_t ahead = bin_of(w), behind = bin_of(-w);
  const double D = 1e-4, a = 0.9, g = 0.85;
  auto r = low_density_weights(D, a, g, w);
  REQUIRE(r.ok());
  const auto once = hg_bin_integrals(g, w, LowDensitySettings{}.subcells);
  for (const std::size_t j : {ahead, behind}) {
    ViewingCube cube;
    cube.radiance[j] = 1.0;
    // Orders >= 2 add O(D^2) = 1e-8 relative to the first.
    CHECK(apply_weights(*r, cube) == Approx(a * D * std::exp(-D) * once[j]).epsilon(1e-3));
  }
  ViewingCube front, back;
  front.radiance[ahead] = 1.0;
  back.radiance[behind] = 1.0;
  CHECK(apply_weights(*r, front) > 50.0 * apply_weights(*r, back));
  auto zero = low_density_weights(0.0, a, g, w);
  REQUIRE(zero.ok());
  CHECK(zero->orders == 0);
  CHECK(apply_weights(*zero, front) == 0.0);
}

TEST_CASE("Low density: bad input is refused by name", "[null]") {
  const glm::dvec3 w(0, 0, 1);
  auto msg = [](const brume::Result<LowDensityWeights>& r) {
    REQUIRE_FALSE(r.ok());
    return r.error().message;
  };
  CHECK_THAT(msg(low_density_weights(-1.0, 0.9, 0.8, w)), Catch::Contains("optical_depth"));
  CHECK_THAT(msg(low_density_weights(1.0, 1.1, 0.8, w)), Catch::Contains("albedo"));
  CHECK_THAT(msg(low_density_weights(1.0, 0.9, -1.0, w)), Catch::Contains("g: -1"));
  CHECK_THAT(msg(low_density_weights(1.0, 0.9, 0.8, glm::dvec3(0, 0, 2))), Catch::Contains("travel"));
  LowDensitySettings s;
  s.tail_tolerance = 0.0;
  CHECK_THAT(msg(low_density_weights(1.0, 0.9, 0.8, w, s)), Catch::Contains("tail_tolerance"));
  s = {};
  s.max_order = 0;
  CHECK_THAT(msg(low_density_weights(1.0, 0.9, 0.8, w, s)), Catch::Contains("max_order"));
  s = {};
  s.subcells = 65;
  CHECK_THAT(msg(low_density_weights(1.0, 0.9, 0.8, w, s)), Catch::Contains("subcells"));
}

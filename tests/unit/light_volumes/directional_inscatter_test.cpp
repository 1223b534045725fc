// Directional-light in-scatter: the closed form against a brute-force integral in x, its limits and the entry-plane cut.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "brume/airlight/airlight_ray.hpp"
#include "brume/light_volumes/directional_inscatter.hpp"
#include "brume/math/adaptive_quadrature.hpp"
#include "brume/math/rng.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
constexpr double kInf = std::numeric_limits<double>::infinity();

namespace {

// ∫_a^b κt p E0 e^{−κt s(x)} e^{−κt x} [s(x) >= 0] dx straight from the model, by adaptive quadrature,
// with a break where s crosses 0; b = inf cut at e^{−60} of the eye-side attenuation.
double brute_force(const DirectionalLightRay& r, double g, double a, double b) {
  if (std::isinf(b)) b = a + 60.0 / r.kt;
  const double mu = glm::dot(r.dir, r.travel), s0 = glm::dot(r.eye - r.entry, r.travel);
  std::vector<double> br{a};
  if (mu != 0.0 && -s0 / mu > a && -s0 / mu < b) br.push_back(-s0 / mu);
  br.push_back(b);
  auto f = [&](double x, std::span<double, 1> out) {
    const double s = s0 + x * mu;
    out[0] = s < 0.0 ? 0.0
                     : r.kt * brume::airlight::phase_value(exact_hg(g), -mu) * r.irradiance * std::exp(-r.kt * (s + x));
  };
  brume::math::QuadratureOptions opt;
  opt.abs_tol = 0.0;
  opt.rel_tol = 1e-12;
  opt.max_intervals = 4000;
  return brume::math::integrate_adaptive_n<1>(f, std::span<const double>(br), opt).value[0];
}

}  // namespace

TEST_CASE("Directional in-scatter equals a brute-force integral, every direction, g from -0.9 to 0.9", "[null]") {
  // The closed form has only rounding: 1e-9 is the brute force's tolerance with margin.
  brume::math::Rng rng(4242);
  int cut = 0;
  for (double g : {-0.9, -0.3, 0.0, 0.5, 0.9})
    for (int i = 0; i < 30; ++i) {
      DirectionalLightRay r;
      r.eye = {rng.uniform(-5.0, 5.0), rng.uniform(-2.0, 6.0), rng.uniform(-5.0, 5.0)};
      r.dir = glm::normalize(glm::dvec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
      r.travel = glm::normalize(glm::dvec3(rng.uniform(-0.5, 0.5), -1.0, rng.uniform(-0.5, 0.5)));
      r.entry = {0.0, 8.0, 0.0};
      r.kt = std::exp(rng.uniform(std::log(0.01), std::log(2.0)));
      r.irradiance = rng.uniform(0.5, 5.0);
      const double a = rng.uniform(0.0, 4.0);
      const double b = i % 4 == 0 ? kInf : a + rng.uniform(0.0, 20.0);
      const double want = brute_force(r, g, a, b);
      const double got = directional_inscatter_interval(r, exact_hg(g), a, b);
      INFO("g " << g << " i " << i << " [" << a << ", " << b << "] want " << want);
      CHECK(std::abs(got - want) <= 1e-9 * want + 1e-300);
      const double s_b = glm::dot(r.eye + (std::isinf(b) ? 1e9 : b) * r.dir - r.entry, r.travel);
      cut += s_b < 0.0 ? 1 : 0;
    }
  CHECK(cut > 5);  // the entry-plane cut was exercised
}

TEST_CASE("Looking straight at the sun: k = 0 is the limit of k -> 0; looking away decays as 1/k", "[null]") {
  DirectionalLightRay r;
  r.eye = {0.0, 0.0, 0.0};
  r.travel = {0.0, -1.0, 0.0};
  r.entry = {0.0, 10.0, 0.0};  // the eye 10 m below the entry plane
  r.kt = 0.1;
  r.dir = {0.0, 1.0, 0.0};  // towards the sun: θ = 0, s(x) + x = 10 for every x up to the plane
  const double exact = r.kt * brume::airlight::phase_value(exact_hg(0.7), 1.0) * std::exp(-r.kt * 10.0) * 10.0;
  CHECK(directional_inscatter_interval(r, exact_hg(0.7), 0.0, kInf) == Approx(exact).epsilon(1e-14));
  const double eps = 1e-7;
  r.dir = glm::normalize(glm::dvec3(eps, 1.0, 0.0));
  CHECK(directional_inscatter_interval(r, exact_hg(0.7), 0.0, kInf) == Approx(exact).epsilon(1e-6));
  // Away from the sun (θ = π): s(x) = 10 + x, La = κt p(−1) E0 e^{−κt 10} / (2 κt).
  r.dir = {0.0, -1.0, 0.0};
  const double away = r.kt * brume::airlight::phase_value(exact_hg(0.7), -1.0) * std::exp(-r.kt * 10.0) / (2.0 * r.kt);
  CHECK(directional_inscatter_interval(r, exact_hg(0.7), 0.0, kInf) == Approx(away).epsilon(1e-14));
}

TEST_CASE("Directional: degenerate, additive, sums and antiderivative", "[null]") {
  DirectionalLightRay r;
  r.dir = glm::normalize(glm::dvec3(1.0, 0.2, 0.3));
  r.entry = {0.0, 30.0, 0.0};
  r.kt = 0.3;
  const auto ph = exact_hg(0.4);
  CHECK(directional_inscatter_interval(r, ph, 2.0, 2.0) == 0.0);
  const double ab = directional_inscatter_interval(r, ph, 1.0, 3.0), bc = directional_inscatter_interval(r, ph, 3.0, 7.0);
  CHECK(directional_inscatter_interval(r, ph, 1.0, 7.0) == Approx(ab + bc).epsilon(1e-13));
  const LitInterval lit[] = {{1.0, 3.0}, {3.0, 7.0}};
  CHECK(directional_inscatter(r, ph, lit) == Approx(ab + bc).epsilon(1e-13));
  CHECK(directional_antiderivative(r, ph, 7.0) - directional_antiderivative(r, ph, 1.0) == Approx(ab + bc).epsilon(1e-12));
  // The eye above the entry plane, looking up: every point is outside the medium.
  r.eye = {0.0, 40.0, 0.0};
  r.dir = {0.0, 1.0, 0.0};
  CHECK(directional_inscatter_interval(r, ph, 0.0, kInf) == 0.0);
}

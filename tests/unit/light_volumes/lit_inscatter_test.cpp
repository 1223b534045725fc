// Point-light in-scatter over lit intervals against lit_intervals.json, a brute-force integral in x, and its limits.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/light_volumes/sun_special_function.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/hg_phase.hpp"
#include "brume/math/rng.hpp"
#include "brume/test/reference_data.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
using brume::light_volumes::test::brute_force_point;
constexpr double kInf = std::numeric_limits<double>::infinity();

namespace {

glm::dvec3 vec3_of(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

double endpoint(const nlohmann::json& j) { return j.is_string() ? kInf : j.get<double>(); }

PointLightRay ray_of(const nlohmann::json& c) {
  return {glm::dvec3(0.0), glm::normalize(vec3_of(c.at("v"))), vec3_of(c.at("s")), c.at("kt").get<double>(),
          c.at("I0").get<double>()};
}

std::vector<LitInterval> lit_of(const nlohmann::json& c) {
  std::vector<LitInterval> lit;
  for (const auto& l : c.at("lit")) lit.push_back({endpoint(l.at(0)), endpoint(l.at(1))});
  return lit;
}

}  // namespace

TEST_CASE("Every case of lit_intervals.json: totals and segments, both paths, to 1e-9", "[null]") {
  // The file's two methods agree to ~1e-14; ours are quadratures at 1e-11 (airlight_exact) and
  // 1e-13 (Sun's F) relative: 1e-9 is far inside the 0.5% the frame needs and still fails on any
  // wrong prefactor, angle or interval bookkeeping. The file holds b = "inf", an interval from the
  // eye (viewer inside the volume), the light behind the viewer and a grazing ray near the light.
  const auto ref = brume::test::load_reference("lit_intervals.json");
  int n = 0, inf_cases = 0, eye_cases = 0;
  for (const auto& c : ref.at("cases")) {
    const PointLightRay ray = ray_of(c);
    const double g = c.at("g").get<double>();
    const auto lit = lit_of(c);
    REQUIRE(validate_lit_intervals(lit, "file").ok());
    INFO("case " << n << " " << c.at("name").get<std::string>());
    const double want = c.at("La_lit_total").get<double>();
    CHECK(std::abs(point_inscatter(ray, exact_hg(g), lit) - want) <= 1e-9 * want);
    std::size_t k = 0;
    for (const auto& seg : c.at("segments")) {
      const double a = endpoint(seg.at("a")), b = endpoint(seg.at("b"));
      const double seg_want = seg.at("La_mpmath").get<double>();
      INFO("segment " << k << " [" << a << ", " << b << "]");
      CHECK(std::abs(point_inscatter_interval(ray, exact_hg(g), a, b) - seg_want) <= 1e-9 * seg_want);
      if (g == 0.0) CHECK(std::abs(point_inscatter_interval_isotropic(ray, a, b) - seg_want) <= 1e-9 * seg_want);
      inf_cases += std::isinf(b) ? 1 : 0;
      eye_cases += a == 0.0 ? 1 : 0;
      ++k;
    }
    ++n;
  }
  CHECK(n == 6);
  CHECK(inf_cases > 0);
  CHECK(eye_cases > 0);
}

TEST_CASE("Sun et al.'s F(u, v) equals the file's F at every endpoint", "[null]") {
  // F_a, F_b are F(A1, ξ) with the file's own A1 and ξ: the special function alone, 1e-11 relative.
  const auto ref = brume::test::load_reference("lit_intervals.json");
  int checked = 0;
  for (const auto& c : ref.at("cases")) {
    const double u = c.at("A1").get<double>();
    for (const auto& seg : c.at("segments")) {
      if (!seg.contains("F_a")) continue;
      for (const char* side : {"a", "b"}) {
        const double xi = seg.at(std::string("xi_") + side).get<double>();
        const double want = seg.at(std::string("F_") + side).get<double>();
        INFO("u " << u << " xi " << xi);
        CHECK(std::abs(sun_f(u, xi) - want) <= 1e-11 * want);
        ++checked;
      }
    }
  }
  CHECK(checked >= 14);
}

TEST_CASE("F(u, v) limits: F(0, v) = v, F(u, 0) = 0, F(u, pi/2) for large u is 1/u (Laplace)", "[null]") {
  for (double v : {0.0, 0.3, 1.0, brume::math::kHalfPi}) CHECK(sun_f(0.0, v) == Approx(v).epsilon(1e-14));
  CHECK(sun_f(3.0, 0.0) == 0.0);
  // ∫_0^∞ e^{−u w} / (1 + w²) dw = 1/u − 2/u³ + 24/u⁵ − ...: at u = 200 the first three terms give 1e-12.
  const double u = 200.0;
  CHECK(sun_f(u, brume::math::kHalfPi) == Approx(1.0 / u - 2.0 / (u * u * u) + 24.0 / std::pow(u, 5)).epsilon(1e-10));
}

TEST_CASE("In-scatter over random intervals equals a brute-force integral in x, g from -0.9 to 0.9", "[null]") {
  // An independent integration variable and code (x, no angle form): 1e-8 relative bounds both
  // quadratures' tolerances with margin for the peaked g = 0.9 glows near the light.
  brume::math::Rng rng(1011);
  int n = 0;
  for (double g : {-0.9, -0.5, 0.0, 0.3, 0.5, 0.75, 0.9}) {
    for (int i = 0; i < 14; ++i) {
      PointLightRay ray;
      ray.eye = {rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)};
      ray.dir = glm::normalize(glm::dvec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
      ray.light = ray.eye + glm::dvec3(rng.uniform(-8.0, 8.0), rng.uniform(-8.0, 8.0), rng.uniform(-8.0, 8.0));
      ray.kt = std::exp(rng.uniform(std::log(0.01), std::log(2.0)));
      ray.intensity = rng.uniform(0.1, 20.0);
      // A first interval from the eye on every other ray, the last to infinity on every third.
      double x = (i % 2 == 0) ? 0.0 : rng.uniform(0.0, 2.0);
      std::vector<LitInterval> lit;
      for (int k = 0; k < 3; ++k) {
        const double b = (k == 2 && i % 3 == 0) ? kInf : x + rng.uniform(0.01, 6.0);
        lit.push_back({x, b});
        x = b + rng.uniform(0.0, 3.0);
      }
      double want = 0.0;
      for (const LitInterval& l : lit) want += brute_force_point(ray, exact_hg(g), l.a, l.b);
      INFO("g " << g << " ray " << i << " kt " << ray.kt);
      CHECK(std::abs(point_inscatter(ray, exact_hg(g), lit) - want) <= 1e-8 * want);
      if (g == 0.0) {
        double iso = 0.0, exact = 0.0;
        for (const LitInterval& l : lit) {
          iso += point_inscatter_interval_isotropic(ray, l.a, l.b);
          exact += point_inscatter_interval(ray, exact_hg(0.0), l.a, l.b);
        }
        CHECK(std::abs(iso - exact) <= 1e-9 * exact);  // Sun's F and airlight_exact: two methods, one number
      }
      ++n;
    }
  }
  CHECK(n == 98);
}

TEST_CASE("Degenerate and additive intervals: [a, a] is 0, [a, c] = [a, b] + [b, c]", "[null]") {
  brume::math::Rng rng(7);
  for (int i = 0; i < 20; ++i) {
    PointLightRay ray{glm::dvec3(0.0), glm::normalize(glm::dvec3(1.0, rng.uniform(-0.5, 0.5), 0.2)),
                      glm::dvec3(rng.uniform(-4.0, 6.0), rng.uniform(0.3, 2.0), 0.1), rng.uniform(0.02, 1.0), 2.0};
    const double g = rng.uniform(-0.9, 0.9);
    const double a = rng.uniform(0.0, 3.0), b = a + rng.uniform(0.0, 3.0), c = b + rng.uniform(0.0, 3.0);
    CHECK(point_inscatter_interval(ray, exact_hg(g), a, a) == 0.0);
    CHECK(point_inscatter_interval_isotropic(ray, a, a) == 0.0);
    const double whole = point_inscatter_interval(ray, exact_hg(g), a, c);
    const double parts = point_inscatter_interval(ray, exact_hg(g), a, b) + point_inscatter_interval(ray, exact_hg(g), b, c);
    CHECK(std::abs(whole - parts) <= 1e-9 * whole);
    const double tail = point_inscatter_interval(ray, exact_hg(g), c, kInf);
    CHECK(std::abs(point_inscatter_interval(ray, exact_hg(g), a, kInf) - (whole + tail)) <= 1e-9 * (whole + tail));
  }
}

TEST_CASE("The antiderivative: F(b) - F(a) over lit intervals equals the interval sum (the mesh's +F / -F)", "[null]") {
  const auto ref = brume::test::load_reference("lit_intervals.json");
  for (const auto& c : ref.at("cases")) {
    const PointLightRay ray = ray_of(c);
    const auto ph = exact_hg(c.at("g").get<double>());
    double sum = 0.0, scale = 0.0;
    for (const LitInterval& l : lit_of(c)) {
      const double fb = point_antiderivative(ray, ph, l.b), fa = point_antiderivative(ray, ph, l.a);
      sum += fb - fa;
      scale = std::max(scale, fb);
    }
    // Each F is good to ~1e-11 of itself: the difference to that times the largest F.
    INFO(c.at("name").get<std::string>());
    CHECK(std::abs(sum - c.at("La_lit_total").get<double>()) <= 1e-10 * scale);
    CHECK(point_antiderivative(ray, ph, 0.0) == 0.0);
  }
}

TEST_CASE("Light behind the viewer in dense fog: both paths agree with no cancellation", "[null]") {
  // Reference README item 4: A0 grows like e^{κt dsv} while F(A1, ξb) − F(A1, ξa) cancels. Both
  // paths factor e^{−κt (a + d(a))} out first, so they keep full precision; the brute force in x
  // is a third, independent check.
  for (double kd : {5.0, 15.0, 40.0})
    for (double gamma : {2.8, 3.1, 3.14}) {
      const double dsv = 2.0;
      PointLightRay ray{glm::dvec3(0.0), glm::dvec3(1, 0, 0), dsv * glm::dvec3(std::cos(gamma), std::sin(gamma), 0.0),
                        kd / dsv, 1.0};
      for (const LitInterval l : {LitInterval{0.0, 0.5}, LitInterval{0.3, 4.0}, LitInterval{1.0, kInf}}) {
        const double iso = point_inscatter_interval_isotropic(ray, l.a, l.b);
        const double exact = point_inscatter_interval(ray, exact_hg(0.0), l.a, l.b);
        const double brute = brute_force_point(ray, exact_hg(0.0), l.a, l.b);
        INFO("kt dsv " << kd << " gamma " << gamma << " [" << l.a << ", " << l.b << "] = " << brute);
        CHECK(brute > 0.0);
        CHECK(std::abs(iso - brute) <= 1e-8 * brute);
        CHECK(std::abs(exact - brute) <= 1e-8 * brute);
      }
    }
}

TEST_CASE("Light on the ray: the closed forms; +inf where a lit interval holds the light", "[null]") {
  // h = 0, light ahead at dsv: θ = 0, d = dsv − x, La[a, b] = κt p(1) I0 e^{−κt dsv} (1/(dsv − b) − 1/(dsv − a)).
  const double dsv = 5.0, kt = 0.2, g = 0.6;
  const PointLightRay ray{glm::dvec3(0.0), glm::dvec3(0, 0, -1), glm::dvec3(0, 0, -dsv), kt, 3.0};
  const double a = 1.0, b = 4.0;
  const double want = kt * brume::math::hg_phase(g, 1.0) * 3.0 * std::exp(-kt * dsv) * (1.0 / (dsv - b) - 1.0 / (dsv - a));
  CHECK(point_inscatter_interval(ray, exact_hg(g), a, b) == Approx(want).epsilon(1e-12));
  CHECK(point_inscatter_interval_isotropic(ray, a, b) ==
        Approx(want * brume::math::hg_phase(0.0, 1.0) / brume::math::hg_phase(g, 1.0)).epsilon(1e-12));
  CHECK(std::isinf(point_inscatter_interval(ray, exact_hg(g), 4.0, 6.0)));
  // Past the light it is behind every point: θ = π, finite.
  CHECK(std::isfinite(point_inscatter_interval(ray, exact_hg(g), 5.5, kInf)));
  CHECK(point_inscatter_interval(ray, exact_hg(g), 5.5, kInf) > 0.0);
}

TEST_CASE("No medium, no light, no interval: zero", "[null]") {
  PointLightRay ray{glm::dvec3(0.0), glm::dvec3(1, 0, 0), glm::dvec3(2, 1, 0), 0.0, 1.0};
  const LitInterval lit[] = {{0.0, kInf}};
  CHECK(point_inscatter(ray, exact_hg(0.5), lit) == 0.0);
  ray.kt = 0.3;
  ray.intensity = 0.0;
  CHECK(point_inscatter(ray, exact_hg(0.5), lit) == 0.0);
  ray.intensity = 1.0;
  CHECK(point_inscatter(ray, exact_hg(0.5), {}) == 0.0);
}

TEST_CASE("Ray and medium checks name the field", "[null]") {
  const PointLightRay good{glm::dvec3(0.0), glm::dvec3(1, 0, 0), glm::dvec3(2, 1, 0), 0.3, 1.0};
  CHECK(validate_point_light_ray(good, exact_hg(0.9), "c").ok());
  auto bad = good;
  bad.dir = glm::dvec3(2, 0, 0);
  CHECK(validate_point_light_ray(bad, exact_hg(0.0), "c").error().code == static_cast<int>(LightVolumesErrc::bad_ray));
  bad = good;
  bad.light.y = std::numeric_limits<double>::quiet_NaN();
  CHECK(validate_point_light_ray(bad, exact_hg(0.0), "c").error().code == static_cast<int>(LightVolumesErrc::bad_light));
  bad = good;
  bad.kt = -0.1;
  CHECK(validate_point_light_ray(bad, exact_hg(0.0), "c").error().code == brume::airlight::kErrBadExtinction);
  CHECK(validate_point_light_ray(good, exact_hg(1.0), "c").error().code == brume::airlight::kErrBadAsymmetry);
  bad = good;
  bad.intensity = -1.0;
  CHECK(validate_point_light_ray(bad, exact_hg(0.0), "c").error().code == brume::airlight::kErrBadIntensity);
}

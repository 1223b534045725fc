// airlight_exact (the double CPU reference) against the reference file, a brute-force ray integral, and its limits.
#include <catch2/catch.hpp>
#include <cmath>

#include "airlight_test_support.hpp"
#include "brume/airlight/airlight_exact.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/rng.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::airlight;
using brume::airlight::test::brute_force_airlight;
using brume::airlight::test::ray_of;

TEST_CASE("airlight_exact matches every reference case (isotropic and exact HG) to 1e-8", "[null]") {
  // The reference is ~1e-12 (two methods); our adaptive quadrature runs at 1e-11 relative.
  // 1e-8 leaves room for accumulated rounding of exp/tan in the hard cases, and is still
  // six orders below the 0.5% requirement.
  const auto ref = brume::test::load_reference("airlight_point_light.json");
  int n = 0, hard = 0;
  for (const auto& c : ref.at("cases")) {
    const AirlightPhase ph{PhaseMode::kExact, c.at("g").get<double>(), 0};
    const double la = airlight_exact(ray_of(c), ph);
    const double want = c.at("La");
    INFO("case " << n << ": " << c.dump() << " got " << la);
    CHECK(std::abs(la - want) <= 1e-8 * want);
    hard += c.value("hard_case", false) ? 1 : 0;
    ++n;
  }
  CHECK(n == 338);
  CHECK(hard > 0);  // the file does contain the cancellation cases of README item 4
}

TEST_CASE("airlight_exact equals a brute-force integral along the ray, exact and Legendre phases", "[null]") {
  // Different integration variable (x instead of τ) and independent code: 1e-7 relative bounds
  // both quadratures' tolerances (1e-10, 1e-11) with margin for the peaked g = 0.9 glows.
  brume::math::Rng rng(2024);
  for (int i = 0; i < 60; ++i) {
    AirlightRay r;
    r.dsv = std::exp(rng.uniform(std::log(0.2), std::log(30.0)));
    r.gamma = rng.uniform(0.02, brume::math::kPi - 0.02);
    r.kt = std::exp(rng.uniform(std::log(0.005), std::log(1.5)));
    r.length = rng.uniform() < 0.3 ? std::numeric_limits<double>::infinity() : rng.uniform(0.1, 40.0);
    r.intensity = rng.uniform(0.5, 10.0);
    const double g = rng.uniform(-0.5, 0.95);
    for (const AirlightPhase ph : {AirlightPhase{PhaseMode::kExact, g, 0}, AirlightPhase{PhaseMode::kLegendre, g, 5}}) {
      const double want = brute_force_airlight(r, ph);
      const double got = airlight_exact(r, ph);
      INFO("dsv " << r.dsv << " gamma " << r.gamma << " kt " << r.kt << " D " << r.length << " g " << g);
      CHECK(std::abs(got - want) <= 1e-7 * std::abs(want) + 1e-15);
    }
  }
}

TEST_CASE("Light behind the viewer in dense fog: no cancellation, matches brute force", "[null]") {
  // README item 4: γ → π, κt·dsv up to 40, where F(A1, ξ1) − F(A1, γ/2) cancels to ~e^{−2 κt dsv}
  // of its terms. The combined exponent keeps full relative precision: 1e-7 as above.
  for (double kd : {5.0, 15.0, 40.0})
    for (double gamma : {3.0, 3.1, 3.14}) {
      AirlightRay r{10.0, gamma, kd / 10.0, std::numeric_limits<double>::infinity(), 1.0};
      const AirlightPhase ph{PhaseMode::kExact, 0.5, 0};
      const double want = brute_force_airlight(r, ph);
      const double got = airlight_exact(r, ph);
      INFO("kt dsv " << kd << " gamma " << gamma << " want " << want);
      CHECK(want > 0.0);
      CHECK(std::abs(got - want) <= 1e-7 * want);
    }
}

TEST_CASE("Degenerate geometry gives finite, sensible airlight", "[null]") {
  const AirlightPhase iso{PhaseMode::kExact, 0.0, 0};
  const double inf = std::numeric_limits<double>::infinity();
  SECTION("light exactly on the view ray ahead (γ = 0, h = 0): finite, and the largest glow") {
    // A ray through a point light diverges like 1/h; h is regularised to BRUME_AIRLIGHT_MIN_DISTANCE,
    // so the value must be finite and exceed any ray passing 1 cm away.
    const double on = airlight_exact({5.0, 0.0, 0.1, inf, 1.0}, iso);
    const double near = airlight_exact({5.0, 0.002, 0.1, inf, 1.0}, iso);
    CHECK(std::isfinite(on));
    CHECK(on > near);
  }
  SECTION("light on the ray beyond the surface (γ = 0, D < dsv): equals the 1-D closed form") {
    // On the axis d = dsv − x, θ = 0: La = κt p(0) I0 ∫_0^D e^{−κt dsv} / (dsv − x)² dx
    //  = κt p(0) I0 e^{−κt dsv} (1/(dsv − D) − 1/dsv). h_min = 1 mm moves the light off-axis by 1e-3
    // of D's distance scale: relative effect ~(h/(dsv−D))² ~ 1e-6; tolerance 1e-5.
    const double dsv = 5.0, D = 3.0, kt = 0.1;
    const double want = kt * brume::math::kInvFourPi * std::exp(-kt * dsv) * (1.0 / (dsv - D) - 1.0 / dsv);
    CHECK(airlight_exact({dsv, 0.0, kt, D, 1.0}, iso) == Approx(want).epsilon(1e-5));
  }
  SECTION("viewer at the light (dsv = 0): finite and positive") {
    const double la = airlight_exact({0.0, 0.0, 0.2, inf, 1.0}, iso);
    CHECK(std::isfinite(la));
    CHECK(la > 0.0);
  }
  SECTION("no medium: κt = 0 gives exactly 0, and La/κt tends to the clear-air single-scatter integral") {
    CHECK(airlight_exact({3.0, 1.0, 0.0, inf, 1.0}, iso) == 0.0);
    // As κt → 0, La/κt → ∫_0^∞ p I0 / d² dx = p (π − γ)/h for isotropic p (closed form);
    // at κt = 1e-7 the exponentials deviate from 1 by ~κt·(path ~1e3 m) = 1e-4: tolerance 2e-4.
    const double dsv = 3.0, gamma = 1.0, kt = 1e-7;
    const double want = brume::math::kInvFourPi * (brume::math::kPi - gamma) / (dsv * std::sin(gamma));
    CHECK(airlight_exact({dsv, gamma, kt, inf, 1.0}, iso) / kt == Approx(want).epsilon(2e-4));
  }
}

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
using brume::airlight::test::brute_force_airlight_near;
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

TEST_CASE("The reference has no regularisation: rays a hair from the light match a high-precision quadrature", "[null]") {
  // La grows like 1/h as the ray passes closer to the light; the reference must follow it for
  // every h > 0 (the frame clamps h at 1 mm, which was 50% low at h = 5e-4 m and 99% at 1e-5 m).
  // brute_force_airlight_near integrates in y = x − t at 1e-13 with graded breakpoints: 1e-8.
  for (const double h : {1e-12, 1e-9, 1e-5, 5e-4, 1e-3, 1e-2})
    for (const double dsv : {0.5, 5.0})
      for (const bool behind : {false, true})  // closest approach ahead (t ≈ dsv) or the light behind the viewer
        for (const double d : {std::numeric_limits<double>::infinity(), 8.0, 2.0})
          for (const double g : {0.0, 0.8, -0.8}) {
            AirlightRay r;
            r.dsv = dsv;
            r.gamma = std::asin(h / dsv);
            if (behind) r.gamma = brume::math::kPi - r.gamma;
            r.kt = 0.3;
            r.length = d;
            r.intensity = 2.0;
            const AirlightPhase ph{PhaseMode::kExact, g, 0};
            const double want = brute_force_airlight_near(r, ph);
            const AirlightExact got = airlight_exact_detail(r, ph);
            INFO("h " << h << " dsv " << dsv << " gamma " << r.gamma << " D " << d << " g " << g << " want " << want);
            CHECK(got.converged);
            CHECK(std::abs(got.value - want) <= 1e-8 * want);
          }
}

TEST_CASE("On the axis through the light the reference is the 1-D closed form", "[null]") {
  const double inf = std::numeric_limits<double>::infinity();
  // 1-D quadrature of the axis integrand (d(x) = dsv ∓ x, θ = 0 or π): an independent check of
  // the closed forms the code uses, at 1e-12.
  auto axis_quadrature = [](double dsv, double kt, double d, bool ahead, const AirlightPhase& ph) {
    brume::math::QuadratureOptions o;
    o.abs_tol = 0.0;
    o.rel_tol = 1e-13;
    o.max_intervals = 4000;
    const double p = phase_value(ph, ahead ? 1.0 : -1.0);
    auto f = [&](double x, std::span<double, 1> out) {
      const double dist = ahead ? dsv - x : dsv + x;
      out[0] = kt * p * std::exp(-kt * (x + dist)) / (dist * dist);
    };
    const double end = std::isinf(d) ? 80.0 / kt : d;
    const std::array<double, 2> br = {0.0, end};
    return brume::math::integrate_adaptive_n<1>(f, std::span<const double>(br), o).value[0];
  };
  for (const double g : {0.0, 0.7, -0.7})
    for (const double kt : {0.01, 0.5, 3.0}) {
      const AirlightPhase ph{PhaseMode::kExact, g, 0};
      // γ = 0, the ray ends before the light (the frame path's h_min moved it off-axis: 1e-4 off).
      for (const double d : {0.5, 3.0, 4.9}) {
        const double want = axis_quadrature(5.0, kt, d, true, ph);
        INFO("gamma 0, kt " << kt << " g " << g << " D " << d);
        CHECK(std::abs(airlight_exact({5.0, 0.0, kt, d, 1.0}, ph) - want) <= 1e-10 * want);
      }
      // γ = π (and π in double, whose sine is 1.2e-16), finite and infinite rays.
      for (const double d : {0.5, 3.0, inf}) {
        const double want = axis_quadrature(5.0, kt, d, false, ph);
        INFO("gamma pi, kt " << kt << " g " << g << " D " << d);
        CHECK(std::abs(airlight_exact({5.0, brume::math::kPi, kt, d, 1.0}, ph) - want) <= 1e-10 * want);
      }
    }
  // The off-axis integral tends to the closed form: at γ = 1e-9 (h = 5e-9 m) they agree to ~(h/(dsv−D))².
  const AirlightPhase iso{PhaseMode::kExact, 0.0, 0};
  const double on_axis = airlight_exact({5.0, 0.0, 0.2, 3.0, 1.0}, iso);
  CHECK(std::abs(airlight_exact({5.0, 1e-9, 0.2, 3.0, 1.0}, iso) - on_axis) <= 1e-9 * on_axis);
  // Dense fog behind the viewer: κt dsv = 500 (e^{2 κt dsv} far beyond double range) stays finite.
  const double dense = airlight_exact({5.0, brume::math::kPi, 100.0, inf, 1.0}, iso);
  CHECK(dense > 0.0);
  CHECK(std::abs(dense - axis_quadrature(5.0, 100.0, inf, false, iso)) <= 1e-9 * dense);
}

TEST_CASE("A light on the ray segment is reported as +inf, never a finite number", "[null]") {
  const AirlightPhase iso{PhaseMode::kExact, 0.0, 0};
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(std::isinf(airlight_exact({5.0, 0.0, 0.1, inf, 1.0}, iso)));   // light ahead, ray to infinity
  CHECK(std::isinf(airlight_exact({5.0, 0.0, 0.1, 7.0, 1.0}, iso)));   // ray ends beyond the light
  CHECK(std::isinf(airlight_exact({5.0, 0.0, 0.1, 5.0, 1.0}, iso)));   // ray ends at the light
  CHECK(std::isinf(airlight_exact({0.0, 1.0, 0.1, inf, 1.0}, iso)));   // viewer at the light
  // Beside the segment it is finite however close: 1/h growth, no regularisation.
  const double near = airlight_exact({5.0, 1e-12, 0.1, inf, 1.0}, iso);
  CHECK(std::isfinite(near));
  CHECK(near > 1e9 * airlight_exact({5.0, 0.5, 0.1, inf, 1.0}, iso));
}

TEST_CASE("γ a hair outside [0, π] is clamped, not rejected", "[null]") {
  const AirlightPhase ph{PhaseMode::kExact, 0.5, 0};
  const double pi_up = std::nextafter(brume::math::kPi, 4.0);
  CHECK(airlight_exact({3.0, pi_up, 0.2, 10.0, 1.0}, ph) == airlight_exact({3.0, brume::math::kPi, 0.2, 10.0, 1.0}, ph));
  CHECK(airlight_exact({3.0, -0.0, 0.2, 2.0, 1.0}, ph) == airlight_exact({3.0, 0.0, 0.2, 2.0, 1.0}, ph));
  CHECK(airlight_exact({3.0, -1e-300, 0.2, 2.0, 1.0}, ph) == airlight_exact({3.0, 0.0, 0.2, 2.0, 1.0}, ph));
}

TEST_CASE("The adaptive quadrature reports when it did not converge", "[null]") {
  // One interval of Gauss–Kronrod cannot resolve a g = 0.95 glow 1 mm from the ray.
  const AirlightPhase ph{PhaseMode::kExact, 0.95, 0};
  const AirlightRay r{5.0, 2e-4, 0.3, std::numeric_limits<double>::infinity(), 1.0};
  CHECK_FALSE(airlight_exact_detail(r, ph, 1).converged);
  const AirlightExact full = airlight_exact_detail(r, ph);
  CHECK(full.converged);
  CHECK(full.abs_error <= 1e-10 * full.value);
  CHECK(airlight_exact(r, ph) == full.value);
}

TEST_CASE("The double fallback equals the reference where the frame uses it", "[null]") {
  // airlight_fallback is the double twin of the frame's fallback (light behind the viewer, light
  // beyond the ray's end: no peak inside the ray), 16 Gauss–Legendre nodes in ξ or in the
  // exponential map. Measured against airlight_exact over those geometries: < 1e-3; bound 2e-3
  // (the frame's 0.5% budget includes it).
  brume::math::Rng rng(99);
  int n = 0;
  for (int i = 0; i < 200; ++i) {
    AirlightRay r;
    r.dsv = std::exp(rng.uniform(std::log(0.5), std::log(30.0)));
    r.kt = std::exp(rng.uniform(std::log(0.01), std::log(4.0)));
    r.intensity = 1.0;
    const bool behind = i % 2 == 0;
    r.gamma = behind ? rng.uniform(brume::math::kHalfPi + 0.3, brume::math::kPi) : rng.uniform(0.05, 1.2);
    // Behind: any length. Ahead: the ray ends well before the closest approach.
    r.length = behind ? (rng.uniform() < 0.5 ? std::numeric_limits<double>::infinity() : rng.uniform(0.1, 30.0))
                      : rng.uniform(0.05, 0.7) * r.dsv * std::cos(r.gamma);
    const double g = rng.uniform(-0.95, 0.95);
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    const double want = airlight_exact(r, ph);
    INFO("dsv " << r.dsv << " gamma " << r.gamma << " kt " << r.kt << " D " << r.length << " g " << g);
    CHECK(std::abs(airlight_fallback(r, ph) - want) <= 2e-3 * want);
    ++n;
  }
  CHECK(n == 200);
}

TEST_CASE("The double fallback resolves a narrow phase peak at the ray's end", "[null]") {
  // Light behind the viewer, thin fog: the far end of the ray scatters at θ → π, where HG with
  // g = −0.95 peaks over δ ~ (1 − |g|)/√|g| = 0.05 rad; viewer just before a light ahead: θ → 0, the
  // g > 0 peak. Nodes uniform in ξ measured 0.68% (g = −0.95) on such rays; the map δ = w tan z
  // resolves the peak. Reference airlight_exact; bound 2e-3 as above, at g = ±0.9, ±0.95.
  brume::math::Rng rng(5);
  double worst = 0.0;
  for (const double g : {-0.95, -0.9, 0.9, 0.95}) {
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    for (int i = 0; i < 100; ++i) {
      AirlightRay r;
      r.dsv = std::exp(rng.uniform(std::log(0.05), std::log(20.0)));
      r.kt = std::exp(rng.uniform(std::log(1e-3), std::log(0.05)));
      r.intensity = 1.0;
      if (g < 0.0) {
        r.gamma = rng.uniform(brume::math::kHalfPi + 0.5, brume::math::kPi - 1e-3);
        r.length = rng.uniform() < 0.5 ? std::numeric_limits<double>::infinity()
                                       : std::exp(rng.uniform(std::log(1.0), std::log(100.0)));
      } else {
        r.gamma = rng.uniform(0.02, 0.3);
        r.length = rng.uniform(0.3, 0.9) * r.dsv * std::cos(r.gamma);
      }
      if (r.dsv * std::sin(r.gamma) < 2.0 * BRUME_AIRLIGHT_MIN_DISTANCE) continue;  // no regularisation in play
      const double want = airlight_exact(r, ph);
      const double got = airlight_fallback(r, ph);
      worst = std::max(worst, std::abs(got - want) / want);
      INFO("dsv " << r.dsv << " gamma " << r.gamma << " kt " << r.kt << " D " << r.length << " g " << g);
      CHECK(std::abs(got - want) <= 2e-3 * want);
    }
  }
  WARN("narrow-peak fallback: worst relative error " << worst);
}

TEST_CASE("Degenerate geometry gives finite, sensible airlight", "[null]") {
  const AirlightPhase iso{PhaseMode::kExact, 0.0, 0};
  const double inf = std::numeric_limits<double>::infinity();
  SECTION("no medium: κt = 0 gives exactly 0, and La/κt tends to the clear-air single-scatter integral") {
    CHECK(airlight_exact({3.0, 1.0, 0.0, inf, 1.0}, iso) == 0.0);
    // As κt → 0, La/κt → ∫_0^∞ p I0 / d² dx = p (π − γ)/h for isotropic p (closed form);
    // at κt = 1e-7 the exponentials deviate from 1 by ~κt·(path ~1e3 m) = 1e-4: tolerance 2e-4.
    const double dsv = 3.0, gamma = 1.0, kt = 1e-7;
    const double want = brume::math::kInvFourPi * (brume::math::kPi - gamma) / (dsv * std::sin(gamma));
    CHECK(airlight_exact({dsv, gamma, kt, inf, 1.0}, iso) / kt == Approx(want).epsilon(2e-4));
  }
}

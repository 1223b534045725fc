// Surface radiance: Lp,a (J functions and tables) against a brute-force hemisphere integral; clear-air limit.
#include <catch2/catch.hpp>
#include <cmath>

#include "airlight_test_support.hpp"
#include "brume/airlight/surface_radiance.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/rng.hpp"

using namespace brume::airlight;
using brume::airlight::test::brute_force_surface_airlight;

TEST_CASE("Lp,a equals the brute-force hemisphere integral of airlight onto the surface", "[null][slow]") {
  // The brute force integrates La (itself a brute-force ray integral, no regularisation, no tables)
  // over the hemisphere at 1e-7. The code under test uses fixed rules (1024 γ' nodes, 64 φ nodes)
  // whose measured error is < 1e-4 here; 5e-4 relative leaves margin and is 10x below the 0.5% goal.
  for (const double g : {0.0, 0.9})
    for (const double T : {0.1, 1.0, 5.0})
      for (const double theta : {0.0, 0.7, 1.4})
        for (const double n : {1.0, 20.0}) {
          const AirlightPhase ph{PhaseMode::kExact, g, 0};
          const double dsp = 2.0, kt = T / dsp;
          SurfaceSample s;
          s.dsp = dsp;
          s.cos_theta_s = s.cos_theta_r = std::cos(theta);
          s.kd = n == 1.0 ? 1.0 : 0.0;
          s.ks = n == 1.0 ? 0.0 : 1.0;
          s.n = n;
          const double got = surface_airlight_exact(s, kt, 1.0, ph);
          // Lp,a = I0 κt / d_sp · J and the brute force integrates La·cos^n directly: no J scaling.
          const double want = brute_force_surface_airlight(dsp, kt, theta, n, ph);
          INFO("g " << g << " T " << T << " theta " << theta << " n " << n << " want " << want);
          CHECK(std::abs(got - want) <= 5e-4 * want);
        }
  // Legendre mode (the J_k channels and weights): same bound, a few geometries.
  for (const double theta : {0.0, 0.9})
    for (const double n : {1.0, 20.0}) {
      const AirlightPhase ph{PhaseMode::kLegendre, 0.5, 5};
      const double dsp = 2.0, kt = 0.5;
      SurfaceSample s;
      s.dsp = dsp;
      s.cos_theta_s = s.cos_theta_r = std::cos(theta);
      s.kd = n == 1.0 ? 1.0 : 0.0;
      s.ks = n == 1.0 ? 0.0 : 1.0;
      s.n = n;
      const double want = brute_force_surface_airlight(dsp, kt, theta, n, ph);
      INFO("legendre theta " << theta << " n " << n << " want " << want);
      CHECK(std::abs(surface_airlight_exact(s, kt, 1.0, ph) - want) <= 5e-4 * std::abs(want));
    }
}

TEST_CASE("Lp,a beyond the tangent plane (θ > π/2) equals the brute-force hemisphere integral", "[null][slow]") {
  // A surface facing away from the light (θs > π/2) and a Phong lobe pointing away from it
  // (θs' > π/2) still receive airlight from the part of the hemisphere that sees the glow; the
  // brute force integrates it with the support (θ − π/2, θ + π/2) ∩ (0, π) of the ring. Same
  // 5e-4 bound as above; g = -0.6 puts the back-scatter peak into that part.
  for (const double g : {0.0, 0.6, -0.6})
    for (const double T : {0.3, 3.0})
      for (const double theta : {2.0, 2.6, 3.1})
        for (const double n : {1.0, 20.0}) {
          const AirlightPhase ph{PhaseMode::kExact, g, 0};
          const double dsp = 2.0, kt = T / dsp;
          SurfaceSample s;
          s.dsp = dsp;
          s.cos_theta_s = s.cos_theta_r = std::cos(theta);
          s.kd = n == 1.0 ? 1.0 : 0.0;
          s.ks = n == 1.0 ? 0.0 : 1.0;
          s.n = n;
          const double want = brute_force_surface_airlight(dsp, kt, theta, n, ph);
          INFO("g " << g << " T " << T << " theta " << theta << " n " << n << " want " << want);
          CHECK(want > 0.0);
          CHECK(std::abs(surface_airlight_exact(s, kt, 1.0, ph) - want) <= 5e-4 * want);
        }
}

TEST_CASE("Airlight onto a surface falls off smoothly past θ = π/2 instead of holding J(π/2)", "[null]") {
  // Isotropic scattering: the airlight arriving from direction ω decreases with the angle between
  // ω and the light direction, so J(T, θ, n) decreases strictly with θ over all of [0, π], and
  // J(π) > 0 (the hemisphere facing away still sees the medium lit around it).
  for (const double T : {0.05, 1.0, 10.0})
    for (const double n : {1.0, 8.0, 100.0}) {
      std::array<double, 1> prev{}, cur{};
      j_function_exact(T, 0.0, n, true, 0.0, prev);
      for (int k = 1; k <= 16; ++k) {
        const double theta = brume::math::kPi * k / 16.0;
        j_function_exact(T, theta, n, true, 0.0, cur);
        INFO("T " << T << " n " << n << " theta " << theta);
        CHECK(cur[0] < prev[0]);
        CHECK(cur[0] > 0.0);
        prev = cur;
      }
    }
}

TEST_CASE("Clear air: Lp reduces to plain inverse-square lighting", "[null]") {
  // κt = 0: no extinction and no in-scattering, so Lp = I0/d² (kd cos θs + ks cos^n θs') exactly.
  SurfaceSample s{3.0, 0.6, 0.8, 0.7, 0.3, 16.0};
  const double want = 2.0 / 9.0 * (0.7 * 0.6 + 0.3 * std::pow(0.8, 16.0));
  CHECK(surface_direct(s, 0.0, 2.0) == Approx(want).epsilon(1e-14));
  CHECK(surface_airlight_exact(s, 0.0, 2.0, AirlightPhase{}) == 0.0);
  // κt → 0: Lp,a vanishes linearly (∝ κt). J(T) = J(0) + O(T ln(1/T)) (the airlight's 1/h near the
  // light direction), T ≤ 3e-5 here, so the ratio at κt = 1e-6 and 1e-5 is 10 to within ~1e-3.
  const double a1 = surface_airlight_exact(s, 1e-6, 2.0, AirlightPhase{});
  const double a2 = surface_airlight_exact(s, 1e-5, 2.0, AirlightPhase{});
  CHECK(a1 > 0.0);
  CHECK(a2 / a1 == Approx(10.0).epsilon(1e-3));
}

TEST_CASE("J-table lookups reproduce the double Lp,a for θ in [0, π] (diffuse 1%, Phong at any n 2%)", "[null]") {
  // BRUME_AIRLIGHT_J_SIZE_A × _SIZE_B texels over T and θ ∈ [0, π], BRUME_AIRLIGHT_J_LAYERS
  // half-octave layers in n; cos θs and cos θs' uniform in [−1, 1], so about half the samples face
  // away from the light (before the tables covered θ > π/2 they returned J(π/2) there: 1.4× to
  // 7.5× too bright at θ = 2–3.1). Measured worst errors are in modules/airlight/README.md
  // ("Tables"); the bounds are those measurements with ~2x margin.
  const JTable table = build_j_table(BRUME_AIRLIGHT_J_SIZE_A, BRUME_AIRLIGHT_J_SIZE_B, BRUME_AIRLIGHT_J_LAYERS, true, 0.5);
  brume::math::Rng rng(3);
  const AirlightPhase ph{PhaseMode::kExact, 0.5, 0};
  int n_checked = 0;
  for (int i = 0; i < 240; ++i) {
    SurfaceSample s;
    s.dsp = std::exp(rng.uniform(std::log(0.05), std::log(50.0)));
    const double kt = std::exp(rng.uniform(std::log(1e-3), std::log(0.6)));
    s.cos_theta_s = rng.uniform(-1.0, 1.0);
    s.cos_theta_r = rng.uniform(-1.0, 1.0);
    s.n = std::exp(rng.uniform(0.0, std::log(256.0)));
    if (kt * s.dsp > 30.0) continue;
    for (int diffuse = 0; diffuse < 2; ++diffuse) {
      s.kd = diffuse ? 1.0 : 0.0;
      s.ks = diffuse ? 0.0 : 1.0;
      const double want = surface_airlight_exact(s, kt, 1.0, ph);
      const double got = surface_airlight_tabulated(s, kt, 1.0, ph, table);
      INFO("dsp " << s.dsp << " kt " << kt << " n " << s.n << " diffuse " << diffuse);
      INFO("cos theta " << s.cos_theta_s << " want " << want << " got " << got);
      CHECK(std::abs(got - want) <= (diffuse ? 1e-2 : 2e-2) * want);
    }
    ++n_checked;
  }
  CHECK(n_checked > 160);
}

// Tabulated airlight (float, the GL path's arithmetic) against the reference file and against airlight_exact.
#include <catch2/catch.hpp>
#include <cmath>

#include "airlight_test_support.hpp"
#include "brume/airlight/airlight_exact.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/rng.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::airlight;
using brume::airlight::test::frame_regularised;
using brume::airlight::test::ray_of;

namespace {
const HTable& exact_table(double g) {
  static const HTable t0 = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, true, 0.0);
  static const HTable t5 = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, true, 0.5);
  static const HTable t9 = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, true, 0.9);
  return g == 0.0 ? t0 : g == 0.5 ? t5 : t9;
}
const HTable& legendre_table() {
  static const HTable t = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, false, 0.0);
  return t;
}
}  // namespace

TEST_CASE("Tabulated airlight is within 0.5% of every reference case (isotropic and exact mode)", "[null]") {
  // The accuracy the tables are built for: 0.5% relative, or 1e-9 absolute for tiny values. Measured worst at
  // 512² is ~0.11% (bilinear error on the g = 0.9 forward peak); the hard cancellation cases go
  // through the fallback (16-node rule, measured < 1e-3).
  const auto ref = brume::test::load_reference("airlight_point_light.json");
  int n = 0, fallbacks_in_item4 = 0;
  double worst_ref = 0.0;
  for (const auto& c : ref.at("cases")) {
    const double g = c.at("g");
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    bool fb = false;
    const double la = airlight_tabulated(ray_of(c), ph, exact_table(g), &fb);
    const double want = c.at("La");
    if (want > 0.0) worst_ref = std::max(worst_ref, std::abs(la - want) / want);
    INFO("case " << n << ": " << c.dump() << " got " << la << " fallback " << fb);
    CHECK(std::abs(la - want) <= std::max(5e-3 * want, 1e-9));
    // README item 4 (light behind the viewer, κt·dsv >= 5): the table difference cancels there.
    const bool item4 = c.at("gamma").get<double>() >= 3.0 && c.at("kt").get<double>() * c.at("dsv").get<double>() >= 5.0;
    if (item4) {
      CHECK(fb);
      fallbacks_in_item4 += fb ? 1 : 0;
    }
    ++n;
  }
  CHECK(n == 338);
  CHECK(fallbacks_in_item4 >= 5);  // the file holds 5 such cases; each must take the fallback
  WARN("worst relative error over the reference cases " << worst_ref);
}

TEST_CASE("Legendre-mode tables reproduce the truncated-series airlight at g = 0 to 0.5%", "[null]") {
  // At g = 0 only H_0 has weight, so the Legendre table must give the isotropic reference cases
  // with the same 0.5% as the exact table.
  const auto ref = brume::test::load_reference("airlight_point_light.json");
  for (const auto& c : ref.at("cases")) {
    if (c.at("g").get<double>() != 0.0) continue;
    const double la = airlight_tabulated(ray_of(c), AirlightPhase{PhaseMode::kLegendre, 0.0, 7}, legendre_table());
    const double want = c.at("La");
    INFO(c.dump() << " got " << la);
    CHECK(std::abs(la - want) <= std::max(5e-3 * want, 1e-9));
  }
}

TEST_CASE("Tabulated airlight stays within 0.5% of airlight_exact over random rays", "[null]") {
  // Beyond the reference grid: log-uniform distances and densities, any angle, finite and infinite
  // rays, exact tables at g = 0 / 0.5 / 0.9. The bound is the same 0.5% (or 1e-9 absolute).
  brume::math::Rng rng(77);
  int worst_i = -1;
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    AirlightRay r;
    r.dsv = std::exp(rng.uniform(std::log(0.05), std::log(100.0)));
    r.gamma = rng.uniform(0.0, brume::math::kPi);
    r.kt = std::exp(rng.uniform(std::log(1e-4), std::log(3.0)));
    r.length = rng.uniform() < 0.3 ? std::numeric_limits<double>::infinity()
                                   : std::exp(rng.uniform(std::log(0.05), std::log(200.0)));
    const double g = std::array<double, 3>{0.0, 0.5, 0.9}[static_cast<std::size_t>(i % 3)];
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    // The frame regularises h < 1 mm (a documented cost, not table error): compare on that ray.
    const double want = airlight_exact(frame_regularised(r), ph);
    const double got = airlight_tabulated(r, ph, exact_table(g));
    const double err = std::abs(got - want) / std::max(want, 1e-300);
    if (std::abs(got - want) > 1e-9 && err > worst) {
      worst = err;
      worst_i = i;
    }
    INFO("dsv " << r.dsv << " gamma " << r.gamma << " kt " << r.kt << " D " << r.length << " g " << g << " want "
                << want << " got " << got);
    CHECK(std::abs(got - want) <= std::max(5e-3 * want, 1e-9));
  }
  WARN("worst relative error " << worst << " at ray " << worst_i);
}

TEST_CASE("No NaN or Inf from the tabulated path at the edges of the domain", "[null]") {
  // Sweeps every degenerate regime of the formulas at once: γ ∈ {0, π} (h = 0), dsv = 0 (viewer at
  // the light), D ∈ {0, tiny, huge, inf}, κt ∈ {0, 1e-12, 50}; the float output must be finite and >= 0.
  const double inf = std::numeric_limits<double>::infinity();
  int count = 0;
  for (double dsv : {0.0, 1e-9, 1e-3, 1.0, 1e3})
    for (double gamma : {0.0, 1e-7, 1.0, brume::math::kPi - 1e-7, brume::math::kPi})
      for (double kt : {0.0, 1e-12, 0.1, 50.0})
        for (double D : {0.0, 1e-6, 1.0, 1e4, 1e300, inf})
          for (double g : {0.0, 0.9}) {
            const AirlightRay r{dsv, gamma, kt, D, 1.0};
            const float e = airlight_tabulated(r, AirlightPhase{PhaseMode::kExact, g, 0}, exact_table(g));
            const float l = airlight_tabulated(r, AirlightPhase{PhaseMode::kLegendre, g, 7}, legendre_table());
            const double x = airlight_exact(r, AirlightPhase{PhaseMode::kExact, g, 0});
            INFO("dsv " << dsv << " gamma " << gamma << " kt " << kt << " D " << D << " g " << g);
            CHECK(std::isfinite(e));
            CHECK(std::isfinite(l));
            // The reference is exact: +inf where the light lies on the segment (γ = 0 with D >= dsv, or
            // dsv = 0), finite everywhere else; never NaN.
            const bool on_segment = kt > 0.0 && D > 0.0 && (dsv == 0.0 || (gamma == 0.0 && D >= dsv));
            CHECK(!std::isnan(x));
            CHECK(std::isfinite(x) != on_segment);
            CHECK(e >= 0.0f);
            CHECK(l >= 0.0f);
            ++count;
          }
  CHECK(count == 1200);
}

TEST_CASE("Legendre-mode tables reproduce the truncated-series airlight (g = 0.5, N = 7) over random rays", "[null]") {
  // Table error alone (both sides use the same truncated series). The weighted sum Σ w_k ΔG_k
  // amplifies the per-channel table error by Σ|w_k ΔG_k| / |Σ w_k ΔG_k|; at g = 0.5, N = 7 the
  // measured worst is 0.13%; the bound is the tables' design accuracy, 0.5%. Negative values are clamped by the tabulated
  // path, so the reference is clamped too.
  brume::math::Rng rng(78);
  double worst = 0.0;
  const AirlightPhase ph{PhaseMode::kLegendre, 0.5, 7};
  for (int i = 0; i < 1500; ++i) {
    AirlightRay r;
    r.dsv = std::exp(rng.uniform(std::log(0.05), std::log(100.0)));
    r.gamma = rng.uniform(0.0, brume::math::kPi);
    r.kt = std::exp(rng.uniform(std::log(1e-4), std::log(3.0)));
    r.length = rng.uniform() < 0.3 ? std::numeric_limits<double>::infinity()
                                   : std::exp(rng.uniform(std::log(0.05), std::log(200.0)));
    const double want = std::max(0.0, airlight_exact(frame_regularised(r), ph));
    const double got = airlight_tabulated(r, ph, legendre_table());
    if (std::abs(got - want) > 1e-9) worst = std::max(worst, std::abs(got - want) / want);
    INFO("dsv " << r.dsv << " gamma " << r.gamma << " kt " << r.kt << " D " << r.length << " want " << want);
    CHECK(std::abs(got - want) <= std::max(5e-3 * want, 1e-9));
  }
  WARN("worst relative error " << worst);
}

TEST_CASE("A ray length too large for a float is an infinite ray on the float path", "[null]") {
  // D = 1e300 cannot be converted to float (it would overflow); every length at or beyond
  // BRUME_AIRLIGHT_INF_LENGTH must give exactly the D = ∞ value, through the table and the fallback.
  const double inf = std::numeric_limits<double>::infinity();
  for (const double gamma : {0.3, 1.5, 2.9, 3.1})
    for (const double kt : {0.05, 5.0}) {
      const AirlightPhase ph{PhaseMode::kExact, 0.5, 0};
      bool fb_inf = false, fb_huge = false;
      const float want = airlight_tabulated({4.0, gamma, kt, inf, 1.0}, ph, exact_table(0.5), &fb_inf);
      for (const double d : {1e300, 1e40, static_cast<double>(BRUME_AIRLIGHT_INF_LENGTH)}) {
        INFO("gamma " << gamma << " kt " << kt << " D " << d);
        CHECK(airlight_tabulated({4.0, gamma, kt, d, 1.0}, ph, exact_table(0.5), &fb_huge) == want);
        CHECK(fb_huge == fb_inf);
      }
      CHECK(want > 0.0f);
    }
}

TEST_CASE("Exact-HG tables over random rays for g across (-1, 1), negative included", "[null][slow]") {
  // Sampler (the README's error map, brume-airlight-table-error h): dsv log-uniform in [0.05, 50] m,
  // γ uniform in [0, π], κt log-uniform in [1e-3, 2] /m, D = ∞ with probability 1/3 else
  // log-uniform in [0.01, 100] m; every third ray has κt·h forced below 0.05, where G changes like
  // u ln u and the back-scatter peak of g < 0 sits at the ray's far end. Reference: airlight_exact on
  // the frame's regularised ray. Requirement: 0.5% for every g in [−0.95, 0.95]. Measured worst over
  // the tool's 3000 rays 0.33% (g = 0.95), 0.30% (−0.95); uniform table rows and a fallback uniform
  // in ξ gave 1.37% (−0.95) and 0.94% (0.95). At g = ±0.99 (not required) a looser bound keeps the
  // measured 1.7% / 2.6% from regressing toward the 16–18% of the uniform rows.
  const std::array<std::pair<double, double>, 14> cases = {{{-0.99, 4e-2}, {-0.95, 5e-3}, {-0.9, 5e-3}, {-0.8, 5e-3},
                                                            {-0.6, 5e-3}, {-0.3, 5e-3}, {0.0, 5e-3}, {0.3, 5e-3},
                                                            {0.5, 5e-3}, {0.6, 5e-3}, {0.8, 5e-3}, {0.9, 5e-3},
                                                            {0.95, 5e-3}, {0.99, 4e-2}}};
  for (const auto& [g, bound] : cases) {
    const HTable table = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, true, g);
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    brume::math::Rng rng(11);
    double worst = 0.0;
    for (int i = 0; i < 1500; ++i) {
      AirlightRay r;
      r.dsv = std::exp(rng.uniform(std::log(0.05), std::log(50.0)));
      r.gamma = rng.uniform(0.0, brume::math::kPi);
      r.kt = std::exp(rng.uniform(std::log(1e-3), std::log(2.0)));
      if (i % 3 == 2) r.kt = std::min(r.kt, 0.05 * rng.uniform() / std::max(r.dsv * std::sin(r.gamma), 1e-3));
      r.length = rng.uniform() < 1.0 / 3.0 ? std::numeric_limits<double>::infinity()
                                           : std::exp(rng.uniform(std::log(0.01), std::log(100.0)));
      const double want = airlight_exact(frame_regularised(r), ph);
      if (!(want > 1e-30)) continue;
      const double got = airlight_tabulated(r, ph, table);
      worst = std::max(worst, std::abs(got - want) / want);
      INFO("g " << g << " dsv " << r.dsv << " gamma " << r.gamma << " kt " << r.kt << " D " << r.length);
      CHECK(std::abs(got - want) <= bound * want);
    }
    INFO("g " << g);
    WARN("g " << g << ": worst relative error " << worst);
  }
}

// The GL path (airlight_eval.comp through the RHI's GL device, tables as textures) against the reference file and the CPU.
#include <catch2/catch.hpp>
#include <cmath>

#include "airlight_eval.hpp"
#include "airlight_test_support.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/math/rng.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/test/gl_context.hpp"
#include "brume/test/reference_data.hpp"

using namespace brume::airlight;
using brume::airlight::test::ray_of;

namespace {

// The GL device over the suite's headless context (declared before the evaluators it outlives).
std::unique_ptr<brume::rhi::Device> gl_device() {
  auto device = brume::rhi::create_gl_device({});
  REQUIRE(device.ok());
  return std::move(*device);
}

std::vector<float> values(brume::Result<std::vector<float>> r) {
  if (!r.ok()) FAIL(r.error().message);
  return std::move(*r);
}

// Legendre H (512²) and J (64²×9), exact-HG tables for one g.
AirlightTables tables_for(double g, bool with_j) {
  AirlightTables t;
  t.h_legendre = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, false, 0.0);
  t.h_exact = build_h_table(BRUME_AIRLIGHT_H_SIZE_A, BRUME_AIRLIGHT_H_SIZE_B, true, g);
  if (with_j) {
    t.j_legendre = build_j_table(BRUME_AIRLIGHT_J_SIZE_A, BRUME_AIRLIGHT_J_SIZE_B, BRUME_AIRLIGHT_J_LAYERS, false, 0.0);
    t.j_exact = build_j_table(BRUME_AIRLIGHT_J_SIZE_A, BRUME_AIRLIGHT_J_SIZE_B, BRUME_AIRLIGHT_J_LAYERS, true, g);
  }
  return t;
}

}  // namespace

TEST_CASE("GL path: every reference case within 0.5% (exact mode, and Legendre mode at g = 0)", "[gl]") {
  // The bound the tables are built for: 0.5% relative or 1e-9 absolute. The CPU float path measures
  // 0.11% worst; llvmpipe's float transcendental functions and filtering add ~1e-6.
  const auto ref = brume::test::load_reference("airlight_point_light.json");
  const auto device = gl_device();
  for (const double g : {0.0, 0.5, 0.9}) {
    const AirlightTables t = tables_for(g, false);
    auto eval = AirlightEvaluator::create(*device, t);
    REQUIRE(eval.ok());
    std::vector<AirlightRay> rays;
    std::vector<double> want;
    for (const auto& c : ref.at("cases"))
      if (c.at("g").get<double>() == g) {
        rays.push_back(ray_of(c));
        want.push_back(c.at("La"));
      }
    REQUIRE(rays.size() > 100);
    const auto got = values(eval->airlight(rays, AirlightPhase{PhaseMode::kExact, g, 0}));
    for (std::size_t i = 0; i < rays.size(); ++i) {
      INFO("g " << g << " dsv " << rays[i].dsv << " gamma " << rays[i].gamma << " kt " << rays[i].kt << " D "
                << rays[i].length << " want " << want[i] << " got " << got[i]);
      CHECK(std::abs(got[i] - want[i]) <= std::max(5e-3 * want[i], 1e-9));
    }
    if (g == 0.0) {
      const auto leg = values(eval->airlight(rays, AirlightPhase{PhaseMode::kLegendre, 0.0, 7}));
      for (std::size_t i = 0; i < rays.size(); ++i) CHECK(std::abs(leg[i] - want[i]) <= std::max(5e-3 * want[i], 1e-9));
    }
  }
}

TEST_CASE("GL path agrees with the CPU float path on random rays in both phase modes", "[gl]") {
  // Same tables, same formulas, same filtering arithmetic, same fallback rule: only float rounding
  // of llvmpipe's sin/cos/atan/exp (GLSL allows a few ulp, more for atan) and the fallback's float
  // vs double sum differ. 2e-4 relative (or 1e-9 absolute) bounds that for exact HG and for N = 7;
  // at g = 0.9, N = 3 the truncated series is negative over much of the sphere (README item 8), La
  // is a difference of lobes and rounding is amplified: 5e-3 there, still far below that series'
  // own model error (tens of %, docs/airlight/legendre_error.md). A formula mismatch between
  // airlight_math.glsl and airlight_tabulated.cpp would show up as O(1) errors.
  const AirlightTables t = tables_for(0.9, false);
  const auto device = gl_device();
  auto eval = AirlightEvaluator::create(*device, t);
  REQUIRE(eval.ok());
  brume::math::Rng rng(5);
  std::vector<AirlightRay> rays;
  for (int i = 0; i < 2000; ++i) {
    AirlightRay r;
    r.dsv = std::exp(rng.uniform(std::log(0.05), std::log(100.0)));
    r.gamma = rng.uniform(0.0, 3.14159);
    r.kt = std::exp(rng.uniform(std::log(1e-4), std::log(3.0)));
    r.length = rng.uniform() < 0.3 ? std::numeric_limits<double>::infinity()
                                   : std::exp(rng.uniform(std::log(0.05), std::log(200.0)));
    rays.push_back(r);
  }
  const std::array<std::pair<AirlightPhase, float>, 3> cases = {
      std::pair{AirlightPhase{PhaseMode::kExact, 0.9, 0}, 2e-4f},
      std::pair{AirlightPhase{PhaseMode::kLegendre, 0.5, 7}, 2e-4f},
      std::pair{AirlightPhase{PhaseMode::kLegendre, 0.9, 3}, 5e-3f}};
  for (const auto& [ph, tol] : cases) {
    const auto gl = values(eval->airlight(rays, ph));
    float worst = 0.0f;
    const HTable& h = ph.mode == PhaseMode::kExact ? t.h_exact : t.h_legendre;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const float cpu = airlight_tabulated(rays[i], ph, h);
      INFO("mode " << static_cast<int>(ph.mode) << " g " << ph.g << " dsv " << rays[i].dsv << " gamma "
                   << rays[i].gamma << " kt " << rays[i].kt << " D " << rays[i].length << " gl " << gl[i] << " cpu " << cpu);
      CHECK(std::isfinite(gl[i]));
      CHECK(std::abs(gl[i] - cpu) <= std::max(tol * std::abs(cpu), 1e-9f));
      if (std::abs(gl[i] - cpu) > 1e-9f) worst = std::max(worst, std::abs(gl[i] - cpu) / std::abs(cpu));
    }
    WARN("GL vs CPU float, mode " << static_cast<int>(ph.mode) << " g " << ph.g << " N " << ph.order
                                  << ": worst relative " << worst);
  }
}

TEST_CASE("GL surface radiance agrees with the CPU float path", "[gl]") {
  // Lp = Lp,d + Lp,a through the J textures (trilinear incl. the log2 n layer axis). The CPU side
  // computes Lp,d in double; llvmpipe's float pow(cos, n) for n up to 300 and exp(−T) add up to
  // ~n·2^-21 relative (GLSL's pow = exp2(n log2 x) precision): 1e-3 bounds it.
  const AirlightTables t = tables_for(0.5, true);
  const auto device = gl_device();
  auto eval = AirlightEvaluator::create(*device, t);
  REQUIRE(eval.ok());
  brume::math::Rng rng(9);
  std::vector<SurfaceEvalSample> s;
  for (int i = 0; i < 1000; ++i) {
    SurfaceEvalSample e;
    e.surface.dsp = std::exp(rng.uniform(std::log(0.05), std::log(50.0)));
    e.surface.cos_theta_s = rng.uniform(-0.2, 1.0);
    e.surface.cos_theta_r = rng.uniform(-0.2, 1.0);
    e.surface.kd = rng.uniform(0.0, 1.0);
    e.surface.ks = rng.uniform(0.0, 1.0);
    e.surface.n = std::exp(rng.uniform(0.0, std::log(300.0)));
    e.kt = std::exp(rng.uniform(std::log(1e-3), std::log(2.0)));
    e.intensity = rng.uniform(0.5, 5.0);
    s.push_back(e);
  }
  for (const AirlightPhase ph : {AirlightPhase{PhaseMode::kExact, 0.5, 0}, AirlightPhase{PhaseMode::kLegendre, 0.5, 7}}) {
    const auto gl = values(eval->surface(s, ph));
    double worst = 0.0;
    const JTable& j = ph.mode == PhaseMode::kExact ? t.j_exact : t.j_legendre;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double cpu = surface_direct(s[i].surface, s[i].kt, s[i].intensity) +
                         surface_airlight_tabulated(s[i].surface, s[i].kt, s[i].intensity, ph, j);
      INFO("dsp " << s[i].surface.dsp << " kt " << s[i].kt << " n " << s[i].surface.n);
      CHECK(std::abs(gl[i] - cpu) <= std::max(1e-3 * std::abs(cpu), 1e-9));
      if (std::abs(gl[i] - cpu) > 1e-9) worst = std::max(worst, std::abs(gl[i] - cpu) / std::abs(cpu));
    }
    WARN("GL vs CPU surface, mode " << static_cast<int>(ph.mode) << ": worst relative " << worst);
  }
}

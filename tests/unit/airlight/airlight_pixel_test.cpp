// Whole-pixel radiance over several lights: clear-air limit, degenerate surfaces, tables against the double reference.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/surface_radiance.hpp"
#include "brume/math/rng.hpp"

using namespace brume::airlight;
using brume::math::DVec3;

namespace {
const AirlightTables& tables() {
  static const AirlightTables t = [] {
    AirlightTablesDesc d;
    d.exact = true;
    d.exact_g = 0.6;
    return build_airlight_tables(d);
  }();
  return t;
}

PixelInput floor_pixel(const DVec3& dir, double depth) {
  PixelInput p;
  p.view_dir = glm::normalize(dir);
  p.hit = true;
  p.depth = depth;
  p.normal = DVec3(0, 1, 0);
  p.kd = {0.5, 0.6, 0.7};
  p.ks = {0.2, 0.2, 0.2};
  p.phong_n = 12.0;
  return p;
}
}  // namespace

TEST_CASE("Clear air: the pixel is plain inverse-square Lambert + Phong lighting, summed over lights", "[null]") {
  // κt = 0: no attenuation, no airlight, so L = Σ I0/d² (kd cos θs + ks cos^n θs') — computed here
  // from the geometry by hand; both paths must agree (double: 1e-12; float path: 1e-6).
  const PixelInput px = floor_pixel(DVec3(0.3, -1.0, 0.2), 4.0);
  const std::vector<PointLightSample> lights = {{DVec3(2, 3, 1), {1, 2, 3}}, {DVec3(-1, 2, -2), {4, 4, 4}}};
  Medium m;
  const DVec3 p = px.eye + px.depth * px.view_dir;
  for (std::size_t c = 0; c < 3; ++c) {
    double want = 0.0;
    for (const auto& l : lights) {
      const DVec3 ld = l.position - p;
      const double d = glm::length(ld);
      const double cs = std::max(0.0, glm::dot(px.normal, ld / d));
      const double cr = std::max(0.0, glm::dot(glm::reflect(px.view_dir, px.normal), ld / d));
      want += l.intensity[c] / (d * d) * (px.kd[c] * cs + px.ks[c] * std::pow(cr, px.phong_n));
    }
    CHECK(pixel_radiance_exact(px, m, lights)[c] == Approx(want).epsilon(1e-12));
    CHECK(pixel_radiance_tabulated(px, m, lights, tables())[c] == Approx(want).epsilon(1e-6));
  }
}

TEST_CASE("Tabulated pixels agree with the double reference over random scenes (1%)", "[null]") {
  // L mixes La (tables: 0.5%), Lp,d (analytic) and Lp,a (J tables: 0.5% diffuse, 1.5% Phong), so
  // the pixel is within the largest, weighted by its share: 1% bounds it.
  brume::math::Rng rng(31);
  Medium m;
  m.kt = {0.02, 0.1, 0.4};
  m.phase = AirlightPhase{PhaseMode::kExact, 0.6, 0};
  for (int i = 0; i < 12; ++i) {
    std::vector<PointLightSample> lights;
    for (int k = 0; k < 3; ++k)
      lights.push_back({DVec3(rng.uniform(-8, 8), rng.uniform(0.5, 6), rng.uniform(-8, 8)), {1.0, 2.0, 3.0}});
    PixelInput px = floor_pixel(DVec3(rng.uniform(-1, 1), -rng.uniform(0.2, 1.0), rng.uniform(-1, 1)), 0.0);
    px.eye = DVec3(0, 2, 0);
    px.depth = 2.0 / -px.view_dir.y;  // hits the floor y = 0
    px.hit = rng.uniform() < 0.8;
    const auto want = pixel_radiance_exact(px, m, lights);
    const auto got = pixel_radiance_tabulated(px, m, lights, tables());
    for (std::size_t c = 0; c < 3; ++c) {
      INFO("scene " << i << " channel " << c << " hit " << px.hit);
      CHECK(std::abs(got[c] - want[c]) <= 1e-2 * want[c]);
    }
  }
}

TEST_CASE("Surface at the light and other degenerate surface samples stay finite", "[null]") {
  // d_sp → 0 is regularised to BRUME_AIRLIGHT_MIN_DISTANCE; cosines outside [0, 1] are clamped.
  const AirlightPhase ph{PhaseMode::kExact, 0.6, 0};
  for (double dsp : {0.0, 1e-9, 1e-3, 5.0})
    for (double kt : {0.0, 1e-12, 0.3, 50.0})
      for (double c : {-1.0, 0.0, 1.0})
        for (double n : {1.0, 256.0, 1000.0}) {
          const SurfaceSample s{dsp, c, c, 0.5, 0.5, n};
          const double d = surface_direct(s, kt, 1.0);
          const double a = surface_airlight_exact(s, kt, 1.0, ph);
          const float t = surface_airlight_tabulated(s, kt, 1.0, ph, tables().j_exact);
          INFO("dsp " << dsp << " kt " << kt << " cos " << c << " n " << n);
          CHECK((std::isfinite(d) && d >= 0.0));
          CHECK((std::isfinite(a) && a >= 0.0));
          CHECK((std::isfinite(t) && t >= 0.0f));
        }
}

TEST_CASE("A scattering albedo scales the in-scattered terms and leaves the direct term", "[null]") {
  // Single scattering is linear in σs = albedo·κt at fixed κt: L(a) = Lp,d e^{−κt d} + a (La + e^{−κt d} Lp,a).
  // Three albedos must therefore lie on one line (exact up to rounding: 1e-12 relative).
  const PixelInput px = floor_pixel(DVec3(0.2, -1.0, 0.4), 3.0);
  const std::vector<PointLightSample> lights = {{DVec3(1, 2, 1), {1, 1, 1}}};
  Medium m;
  m.kt = {0.3, 0.3, 0.3};
  m.phase = AirlightPhase{PhaseMode::kExact, 0.6, 0};
  std::array<double, 3> l{};
  for (std::size_t i = 0; i < 3; ++i) {
    m.albedo = {0.5 * static_cast<double>(i), 0.0, 0.0};
    l[i] = pixel_radiance_exact(px, m, lights)[0];
  }
  CHECK(l[1] > l[0]);
  CHECK(l[2] - l[1] == Approx(l[1] - l[0]).epsilon(1e-12));
}

TEST_CASE("The frame's stages sum to the single-pass pixel: T (Lp,d + surface airlight) + in-scatter", "[null]") {
  // The composed frame writes Lp,d (core lighting, attenuated light to surface), adds albedo Lp,a
  // (pixel_surface_airlight_tabulated, surfaces stage), then T(d) SceneColor + albedo La
  // (pixel_inscatter_tabulated, media stage). Composed here with Lp,d written out by hand from
  // Eq. 10 (I e^{-kt d_sp} / d_sp^2 (kd cos θs + ks cos^n θs')), it must equal
  // pixel_radiance_tabulated for surfaces and sky (T = 0, no surface) alike, coloured media, both
  // phase modes: float rounding only (1e-5 relative).
  brume::math::Rng rng(31);
  const std::vector<PointLightSample> lights = {
      {DVec3(2, 3, 1), {1, 2, 3}}, {DVec3(-1, 2, -2), {4, 4, 4}}, {DVec3(0.5, 0.8, -6), {2, 1, 0.5}}};
  const AirlightTables& t = tables();  // Legendre and exact (g = 0.6) tables
  for (const bool exact : {true, false}) {
    Medium m;
    m.kt = {0.05, 0.12, 0.3};
    m.albedo = {0.9, 0.7, 0.5};
    m.phase = exact ? AirlightPhase{PhaseMode::kExact, 0.6, 0} : AirlightPhase{PhaseMode::kLegendre, 0.6, 7};
    int sky = 0;
    for (int i = 0; i < 200; ++i) {
      PixelInput px = floor_pixel(DVec3(rng.uniform(-1, 1), rng.uniform(-1, -0.05), rng.uniform(-1, 1)),
                                  rng.uniform(0.5, 20.0));
      if (i % 4 == 3) {
        px.hit = false;  // sky: the ray runs to infinity
        ++sky;
      }
      const auto whole = pixel_radiance_tabulated(px, m, lights, t);
      const auto surface = pixel_surface_airlight_tabulated(px, m, lights, t);
      const auto inscatter = pixel_inscatter_tabulated(px, m, lights, t);
      for (std::size_t c = 0; c < 3; ++c) {
        double direct = 0.0;
        if (px.hit) {
          const DVec3 p = px.eye + px.depth * px.view_dir;
          const DVec3 r = glm::reflect(px.view_dir, px.normal);
          for (const auto& l : lights) {
            const DVec3 to_l = l.position - p;
            const double dsp = glm::length(to_l);
            const DVec3 ld = to_l / dsp;
            direct += l.intensity[c] * std::exp(-m.kt[c] * dsp) / (dsp * dsp) *
                      (px.kd[c] * std::max(0.0, glm::dot(px.normal, ld)) +
                       px.ks[c] * std::pow(std::max(0.0, glm::dot(r, ld)), px.phong_n));
          }
        }
        const double transmittance = px.hit ? std::exp(-m.kt[c] * px.depth) : 0.0;
        const double composed = transmittance * (direct + surface[c]) + inscatter[c];
        INFO("exact " << exact << " pixel " << i << " channel " << c << " hit " << px.hit);
        CHECK(composed == Approx(whole[c]).epsilon(1e-5).margin(1e-12));
        if (!px.hit) CHECK(surface[c] == 0.0f);
      }
    }
    CHECK(sky == 50);
  }
}

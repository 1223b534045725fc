// Benchmarks of the airlight module: analytic pixel vs ray marching at matched error (4 lights), table build.
//
// Matched error (measured on 1000 pixels of this scene's distribution, 4 lights each, exact HG
// g = 0.7, κt = 0.1/m, rays 1–30 m, lights 1–20 m away): the tabulated analytic La has relative
// error mean 1.3e-5, p99 5e-5, max 7e-5 against airlight_exact; a midpoint ray march needs
// 1024 samples to match that mean (5.4e-6) and p99 (3.7e-5); its max is still 2.2e-3 there
// (2048 samples: 1.7e-5). So the march runs at kMarchSamples = 1024.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/airlight_tables.hpp"
#include "brume/airlight/surface_radiance.hpp"
#include "brume/math/hg_phase.hpp"
#include "brume/math/rng.hpp"
#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
#include "brume/jobs/job_system.hpp"
#endif

namespace {

using namespace brume::airlight;
using brume::math::DVec3;

constexpr int kMarchSamples = 1024;
constexpr int kPixels = 64;

struct Scene {
  std::vector<PixelInput> pixels;
  std::vector<PointLightSample> lights;
  Medium medium;
  AirlightTables tables;
};

const Scene& scene() {
  static const Scene s = [] {
    Scene sc;
    brume::math::Rng rng(123);
    for (int i = 0; i < 4; ++i) {
      const DVec3 dir = glm::normalize(DVec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
      sc.lights.push_back({dir * rng.uniform(1.0, 20.0), {2.0, 1.5, 1.0}});
    }
    for (int i = 0; i < kPixels; ++i) {
      PixelInput p;
      p.view_dir = glm::normalize(DVec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
      p.hit = true;
      p.depth = rng.uniform(1.0, 30.0);
      p.normal = -p.view_dir;
      p.kd = {0.6, 0.6, 0.6};
      p.ks = {0.3, 0.3, 0.3};
      p.phong_n = 20.0;
      sc.pixels.push_back(p);
    }
    sc.medium.kt = {0.05, 0.1, 0.2};
    sc.medium.phase = AirlightPhase{PhaseMode::kExact, 0.7, 0};
    AirlightTablesDesc d;
    d.legendre = false;
    d.exact = true;
    d.exact_g = 0.7;
    sc.tables = build_airlight_tables(d);
    return sc;
  }();
  return s;
}

// Midpoint ray march of the single-scattering integral along the view ray, per light and channel,
// plus the same direct surface term as the analytic pixel (the march has no Lp,a: it does less).
std::array<double, 3> march_pixel(const PixelInput& px, const Medium& m, const std::vector<PointLightSample>& lights) {
  std::array<double, 3> la{}, lp{};
  const double dx = px.depth / kMarchSamples;
  for (const auto& l : lights) {
    for (int i = 0; i < kMarchSamples; ++i) {
      const DVec3 p = px.eye + ((i + 0.5) * dx) * px.view_dir;
      const DVec3 to_p = p - l.position;
      const double d2 = glm::dot(to_p, to_p);
      const double d = std::sqrt(d2);
      const double ph = brume::math::hg_phase(m.phase.g, glm::dot(to_p / d, -px.view_dir));
      const double x = (i + 0.5) * dx;
      for (std::size_t c = 0; c < 3; ++c)
        la[c] += m.kt[c] * ph * l.intensity[c] * std::exp(-m.kt[c] * (d + x)) / d2 * dx;
    }
    const DVec3 hitp = px.eye + px.depth * px.view_dir;
    const DVec3 lv = l.position - hitp;
    SurfaceSample s;
    s.dsp = glm::length(lv);
    s.cos_theta_s = glm::dot(px.normal, lv / s.dsp);
    s.cos_theta_r = glm::dot(glm::reflect(px.view_dir, px.normal), lv / s.dsp);
    s.kd = px.kd[0];
    s.ks = px.ks[0];
    s.n = px.phong_n;
    for (std::size_t c = 0; c < 3; ++c) lp[c] += surface_direct(s, m.kt[c], l.intensity[c]);
  }
  std::array<double, 3> out{};
  for (std::size_t c = 0; c < 3; ++c) out[c] = std::exp(-m.kt[c] * px.depth) * lp[c] + la[c];
  return out;
}

void airlight_pixel_4lights(benchmark::State& state) {
  const Scene& s = scene();
  for (auto _ : state)
    for (const auto& px : s.pixels) benchmark::DoNotOptimize(pixel_radiance_tabulated(px, s.medium, s.lights, s.tables));
  state.SetItemsProcessed(state.iterations() * kPixels);
}
BENCHMARK(airlight_pixel_4lights)->Name("airlight/cpu/pixel/4lights");

void airlight_raymarch_4lights(benchmark::State& state) {
  const Scene& s = scene();
  for (auto _ : state)
    for (const auto& px : s.pixels) benchmark::DoNotOptimize(march_pixel(px, s.medium, s.lights));
  state.SetItemsProcessed(state.iterations() * kPixels);
}
BENCHMARK(airlight_raymarch_4lights)->Name("airlight/cpu/raymarch/4lights");

#if defined(BRUME_AIRLIGHT_HAVE_JOBS)
void airlight_tables_build(benchmark::State& state) {
  brume::jobs::JobSystem js(brume::jobs::JobSystemDesc{1, false});  // caller + 1 worker = 2 threads
  AirlightTablesDesc d;  // defaults: H 512², J 64²×17, Legendre ...
  d.exact = true;        // ... and the exact-HG set: all tables
  d.exact_g = 0.7;
  for (auto _ : state) benchmark::DoNotOptimize(build_airlight_tables(d, job_parallel_for(js)));
}
BENCHMARK(airlight_tables_build)->Name("airlight/tables/build")->Unit(benchmark::kMillisecond)->Iterations(3);
#endif

}  // namespace

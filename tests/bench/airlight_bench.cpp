// Benchmarks of the airlight module: analytic pixel vs a ray march at matched error (4 lights), table build.
//
// The matched sample count is measured, not assumed: on the first use, calibration() evaluates La
// (per pixel and channel, summed over the 4 lights) on kErrorPixels pixels of this scene's
// distribution three ways: airlight_exact (double, the reference), the tabulated analytic path,
// and the midpoint march at N samples per light. The matched count is the smallest N (to 16
// samples: powers of two from 64 bracket it, bisection refines) whose mean AND p99 relative errors
// are both at or below the analytic path's. The march then runs
// at that N; `airlight/cpu/ratio/4lights` times both on the same 64 pixels in one loop and reports
// march / analytic as the counter `ratio`. The calibration is printed once to stderr.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <vector>

#include "brume/airlight/airlight_exact.hpp"
#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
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

constexpr int kPixels = 64;         // timed
constexpr int kErrorPixels = 512;   // calibration (the first kPixels are the timed ones)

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
    for (int i = 0; i < kErrorPixels; ++i) {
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
// `la_only` leaves the surface term out (the calibration compares La alone).
std::array<double, 3> march_pixel(const PixelInput& px, const Medium& m, const std::vector<PointLightSample>& lights,
                                  int samples, bool la_only = false) {
  std::array<double, 3> la{}, lp{};
  const double dx = px.depth / samples;
  for (const auto& l : lights) {
    for (int i = 0; i < samples; ++i) {
      const DVec3 p = px.eye + ((i + 0.5) * dx) * px.view_dir;
      const DVec3 to_p = p - l.position;
      const double d2 = glm::dot(to_p, to_p);
      const double d = std::sqrt(d2);
      const double ph = brume::math::hg_phase(m.phase.g, glm::dot(to_p / d, -px.view_dir));
      const double x = (i + 0.5) * dx;
      for (std::size_t c = 0; c < 3; ++c)
        la[c] += m.kt[c] * ph * l.intensity[c] * std::exp(-m.kt[c] * (d + x)) / d2 * dx;
    }
    if (la_only) continue;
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
  if (la_only) return la;
  std::array<double, 3> out{};
  for (std::size_t c = 0; c < 3; ++c) out[c] = std::exp(-m.kt[c] * px.depth) * lp[c] + la[c];
  return out;
}

struct ErrorSummary {
  double mean = 0.0, p99 = 0.0;
};

ErrorSummary summarise(std::vector<double> e) {
  std::sort(e.begin(), e.end());
  ErrorSummary s;
  for (double x : e) s.mean += x;
  s.mean /= static_cast<double>(e.size());
  s.p99 = e[static_cast<std::size_t>(0.99 * static_cast<double>(e.size() - 1))];
  return s;
}

struct Calibration {
  ErrorSummary analytic;
  int matched = 0;
  ErrorSummary march;  // at the matched count
};

// La of one pixel per channel (summed over the lights) from the reference, the tables and the march.
const Calibration& calibration() {
  static const Calibration c = [] {
    const Scene& s = scene();
    std::vector<std::array<double, 3>> ref(s.pixels.size());
    std::vector<double> e_analytic;
    for (std::size_t p = 0; p < s.pixels.size(); ++p) {
      const PixelInput& px = s.pixels[p];
      std::array<double, 3> tab{};
      for (const auto& l : s.lights) {
        const DVec3 to_light = l.position - px.eye;
        AirlightRay r;
        r.dsv = glm::length(to_light);
        r.gamma = std::acos(std::clamp(glm::dot(px.view_dir, to_light) / r.dsv, -1.0, 1.0));
        r.length = px.depth;
        for (std::size_t ch = 0; ch < 3; ++ch) {
          r.kt = s.medium.kt[ch];
          r.intensity = l.intensity[ch];
          ref[p][ch] += airlight_exact(r, s.medium.phase);
          tab[ch] += airlight_tabulated(r, s.medium.phase, s.tables.h_exact);
        }
      }
      for (std::size_t ch = 0; ch < 3; ++ch) e_analytic.push_back(std::abs(tab[ch] - ref[p][ch]) / ref[p][ch]);
    }
    Calibration cal;
    cal.analytic = summarise(e_analytic);
    std::fprintf(stderr, "airlight bench calibration (%zu pixels x 3 channels, La of 4 lights):\n", s.pixels.size());
    std::fprintf(stderr, "  analytic (tables): mean %.3g, p99 %.3g\n", cal.analytic.mean, cal.analytic.p99);
    auto march_errors = [&](int n) {
      std::vector<double> e;
      for (std::size_t p = 0; p < s.pixels.size(); ++p) {
        const auto la = march_pixel(s.pixels[p], s.medium, s.lights, n, true);
        for (std::size_t ch = 0; ch < 3; ++ch) e.push_back(std::abs(la[ch] - ref[p][ch]) / ref[p][ch]);
      }
      return summarise(e);
    };
    auto matches = [&](const ErrorSummary& m) { return m.mean <= cal.analytic.mean && m.p99 <= cal.analytic.p99; };
    // Powers of two bracket the count, then bisection to 16 samples (the march error falls like 1/N²,
    // so a factor-2 grid would overstate the matched count by up to 2x).
    int lo = 0, hi = 0;
    for (int n = 64; n <= 8192; n *= 2) {
      const ErrorSummary m = march_errors(n);
      std::fprintf(stderr, "  march %5d samples: mean %.3g, p99 %.3g\n", n, m.mean, m.p99);
      if (matches(m)) {
        hi = n;
        cal.march = m;
        break;
      }
      lo = n;
    }
    if (hi == 0) {
      hi = 8192;  // not matched within the sweep: the largest
      cal.march = march_errors(hi);
    }
    while (hi - lo > 16) {
      const int mid = (lo + hi) / 32 * 16;
      const ErrorSummary m = march_errors(mid);
      std::fprintf(stderr, "  march %5d samples: mean %.3g, p99 %.3g\n", mid, m.mean, m.p99);
      if (matches(m)) {
        hi = mid;
        cal.march = m;
      } else {
        lo = mid;
      }
    }
    cal.matched = hi;
    std::fprintf(stderr, "  matched count (smallest N with mean and p99 both <= analytic): %d\n", cal.matched);
    return cal;
  }();
  return c;
}

void airlight_pixel_4lights(benchmark::State& state) {
  const Scene& s = scene();
  for (auto _ : state)
    for (int p = 0; p < kPixels; ++p)
      benchmark::DoNotOptimize(pixel_radiance_tabulated(s.pixels[static_cast<std::size_t>(p)], s.medium, s.lights, s.tables));
  state.SetItemsProcessed(state.iterations() * kPixels);
}
BENCHMARK(airlight_pixel_4lights)->Name("airlight/cpu/pixel/4lights");

void airlight_raymarch_4lights(benchmark::State& state) {
  const Scene& s = scene();
  const int n = calibration().matched;
  for (auto _ : state)
    for (int p = 0; p < kPixels; ++p)
      benchmark::DoNotOptimize(march_pixel(s.pixels[static_cast<std::size_t>(p)], s.medium, s.lights, n));
  state.SetItemsProcessed(state.iterations() * kPixels);
  state.counters["samples"] = n;
}
BENCHMARK(airlight_raymarch_4lights)->Name("airlight/cpu/raymarch/4lights");

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Both paths on the same 64 pixels, alternating inside one loop; each timed in this thread's CPU
// time, which other processes' load (two cores shared with builds) inflates far less than wall time.
// `ratio` = march time / analytic time at the matched count.
void airlight_ratio_4lights(benchmark::State& state) {
  const Scene& s = scene();
  const Calibration& cal = calibration();
  double t_analytic = 0.0, t_march = 0.0;
  for (auto _ : state) {
    // One untimed pass first: the march evicts the tables (2.4 MB) from the caches, and a frame runs
    // its pixels back to back with the tables warm, as airlight/cpu/pixel does.
    for (int p = 0; p < kPixels; ++p)
      benchmark::DoNotOptimize(pixel_radiance_tabulated(s.pixels[static_cast<std::size_t>(p)], s.medium, s.lights, s.tables));
    const double t0 = thread_cpu_seconds();
    for (int p = 0; p < kPixels; ++p)
      benchmark::DoNotOptimize(pixel_radiance_tabulated(s.pixels[static_cast<std::size_t>(p)], s.medium, s.lights, s.tables));
    const double t1 = thread_cpu_seconds();
    for (int p = 0; p < kPixels; ++p)
      benchmark::DoNotOptimize(march_pixel(s.pixels[static_cast<std::size_t>(p)], s.medium, s.lights, cal.matched));
    const double t2 = thread_cpu_seconds();
    t_analytic += t1 - t0;
    t_march += t2 - t1;
  }
  const double it = static_cast<double>(state.iterations());
  state.counters["analytic_us"] = 1e6 * t_analytic / it;
  state.counters["march_us"] = 1e6 * t_march / it;
  state.counters["ratio"] = t_march / t_analytic;
  state.counters["samples"] = cal.matched;
  state.counters["err_mean_analytic"] = cal.analytic.mean;
  state.counters["err_p99_analytic"] = cal.analytic.p99;
  state.counters["err_mean_march"] = cal.march.mean;
  state.counters["err_p99_march"] = cal.march.p99;
}
BENCHMARK(airlight_ratio_4lights)->Name("airlight/cpu/ratio/4lights")->Unit(benchmark::kMillisecond);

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

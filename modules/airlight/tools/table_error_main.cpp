// brume-airlight-table-error: measured error of the H and J tables against the double reference, as Markdown.
//
//   brume-airlight-table-error j [SIZE_B]        J tables over θ ∈ [0, π] (exact HG, g = 0 and 0.6)
//   brume-airlight-table-error h [--size A B] [G ...]   exact-mode H tables: La over random rays per g
//
// Every sample is drawn by a seeded math::Rng, so a run is reproducible; the figures in
// modules/airlight/README.md are this tool's output (the command is given beside each).
// J sampler: d_sp log-uniform in [0.05, 50] m, κt log-uniform in [1e-3, 0.6] /m (T <= 30 kept),
// cos θ uniform in [−1, 1] (so half the samples face away from the light), Phong n log-uniform in [1, 256].
// H sampler: the one of airlight_tabulated_test.cpp ("random rays"): dsv log-uniform in [0.05, 50] m,
// γ uniform in [0, π], κt log-uniform in [1e-3, 2] /m, D = ∞ with probability 1/3 else log-uniform in
// [0.01, 100] m; plus the same with κt·h forced below 0.05 (the small-u rows where the back-scatter
// peak of g < 0 sits at the ray's far end).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "brume/airlight/airlight_exact.hpp"
#include "brume/airlight/airlight_tabulated.hpp"
#include "brume/airlight/surface_radiance.hpp"
#include "brume/math/constants.hpp"
#include "brume/math/rng.hpp"

using namespace brume;
using namespace brume::airlight;

namespace {

struct ErrorStats {
  std::vector<double> e;
  void add(double got, double want) { e.push_back(std::abs(got - want) / std::max(std::abs(want), 1e-300)); }
  [[nodiscard]] double mean() const {
    double s = 0;
    for (double x : e) s += x;
    return e.empty() ? 0.0 : s / static_cast<double>(e.size());
  }
  [[nodiscard]] double quantile(double q) const {
    if (e.empty()) return 0.0;
    std::vector<double> v = e;
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  }
  [[nodiscard]] double worst() const { return e.empty() ? 0.0 : *std::max_element(e.begin(), e.end()); }
};

double log_uniform(math::Rng& rng, double lo, double hi) { return std::exp(rng.uniform(std::log(lo), std::log(hi))); }

int run_j(int size_b) {
  std::printf("J tables %dx%dx%d (b = theta/pi), exact HG\n\n", BRUME_AIRLIGHT_J_SIZE_A, size_b, BRUME_AIRLIGHT_J_LAYERS);
  std::printf("| g | term | theta range | samples | mean | p99 | worst |\n|---|---|---|---|---|---|---|\n");
  for (const double g : {0.0, 0.6}) {
    const JTable table = build_j_table(BRUME_AIRLIGHT_J_SIZE_A, size_b, BRUME_AIRLIGHT_J_LAYERS, true, g);
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    math::Rng rng(7);
    std::array<std::array<ErrorStats, 2>, 2> st;  // [diffuse][front/back]
    for (int i = 0; i < 400; ++i) {
      SurfaceSample s;
      s.dsp = log_uniform(rng, 0.05, 50.0);
      const double kt = log_uniform(rng, 1e-3, 0.6);
      const double c = rng.uniform(-1.0, 1.0);
      s.n = log_uniform(rng, 1.0, 256.0);
      if (kt * s.dsp > 30.0) continue;
      s.cos_theta_s = s.cos_theta_r = c;
      for (int diffuse = 0; diffuse < 2; ++diffuse) {
        s.kd = diffuse ? 1.0 : 0.0;
        s.ks = diffuse ? 0.0 : 1.0;
        const double want = surface_airlight_exact(s, kt, 1.0, ph);
        const double got = surface_airlight_tabulated(s, kt, 1.0, ph, table);
        st[static_cast<std::size_t>(diffuse)][c < 0.0 ? 1 : 0].add(got, want);
      }
    }
    for (int d = 1; d >= 0; --d)
      for (int half = 0; half < 2; ++half) {
        const ErrorStats& e = st[static_cast<std::size_t>(d)][static_cast<std::size_t>(half)];
        std::printf("| %.1f | %s | %s | %zu | %.3g%% | %.3g%% | %.3g%% |\n", g, d ? "diffuse" : "Phong",
                    half ? "(pi/2, pi]" : "[0, pi/2]", e.e.size(), 100 * e.mean(), 100 * e.quantile(0.99),
                    100 * e.worst());
      }
  }
  return 0;
}

AirlightRay random_ray(math::Rng& rng, bool small_u) {
  AirlightRay r;
  r.dsv = log_uniform(rng, 0.05, 50.0);
  r.gamma = rng.uniform(0.0, math::kPi);
  r.kt = log_uniform(rng, 1e-3, 2.0);
  if (small_u) r.kt = std::min(r.kt, 0.05 * rng.uniform() / std::max(r.dsv * std::sin(r.gamma), 1e-3));
  r.length = rng.uniform() < 1.0 / 3.0 ? std::numeric_limits<double>::infinity() : log_uniform(rng, 0.01, 100.0);
  r.intensity = 1.0;
  return r;
}

// The ray the frame evaluates: h below BRUME_AIRLIGHT_MIN_DISTANCE moved out to it, t kept (its documented
// regularisation, not table error), so the reference is taken on that ray.
AirlightRay frame_ray(AirlightRay r) {
  const double h = r.dsv * std::sin(r.gamma), t = r.dsv * std::cos(r.gamma);
  if (h >= BRUME_AIRLIGHT_MIN_DISTANCE) return r;
  r.dsv = std::hypot(BRUME_AIRLIGHT_MIN_DISTANCE, t);
  r.gamma = std::atan2(BRUME_AIRLIGHT_MIN_DISTANCE, t);
  return r;
}

int run_h(const std::vector<double>& gs, int size_a, int size_b) {
  std::printf("Exact-mode H tables %dx%d, La over random rays (tabulated float vs airlight_exact)\n\n", size_a,
              size_b);
  std::printf("| g | rays | mean | p99 | worst | worst, kt h < 0.05 | worst, table | worst, fallback (rays) |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const double g : gs) {
    const HTable table = build_h_table(size_a, size_b, true, g);
    const AirlightPhase ph{PhaseMode::kExact, g, 0};
    math::Rng rng(11);
    ErrorStats all, small, table_only, fallback;
    AirlightRay worst_ray;
    double worst_err = -1.0;
    bool worst_fb = false;
    for (int i = 0; i < 3000; ++i) {
      const bool small_u = i % 3 == 2;
      const AirlightRay r = random_ray(rng, small_u);
      const double want = airlight_exact(frame_ray(r), ph);
      if (!(want > 1e-30)) continue;
      bool fb = false;
      const double got = airlight_tabulated(r, ph, table, &fb);
      all.add(got, want);
      if (all.e.back() > worst_err) {
        worst_err = all.e.back();
        worst_ray = r;
        worst_fb = fb;
      }
      if (small_u) small.add(got, want);
      (fb ? fallback : table_only).add(got, want);
    }
    std::printf("| %.2f | %zu | %.3g%% | %.3g%% | %.3g%% | %.3g%% | %.3g%% | %.3g%% (%zu) |\n", g, all.e.size(),
                100 * all.mean(), 100 * all.quantile(0.99), 100 * all.worst(), 100 * small.worst(),
                100 * table_only.worst(), 100 * fallback.worst(), fallback.e.size());
    const HLookup wl = h_lookup(worst_ray);
    std::fprintf(stderr, "g = %.2f worst %.3g%% (%s): dsv %.6g m, gamma %.6g, kt %.6g /m, D %.6g m; u %.3g, b0 %.6f, bd %.6f\n",
                 g, 100 * worst_err, worst_fb ? "fallback" : "table", worst_ray.dsv, worst_ray.gamma, worst_ray.kt,
                 worst_ray.length, static_cast<double>(wl.u), static_cast<double>(wl.b0), static_cast<double>(wl.bd));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "j") {
    const int size_b = argc > 2 ? std::atoi(argv[2]) : BRUME_AIRLIGHT_J_SIZE_B;
    if (size_b < 2) {
      std::fprintf(stderr, "brume-airlight-table-error: SIZE_B = %s must be an integer >= 2\n", argv[2]);
      return 2;
    }
    return run_j(size_b);
  }
  if (mode == "h") {
    std::vector<double> gs;
    int size_a = BRUME_AIRLIGHT_H_SIZE_A, size_b = BRUME_AIRLIGHT_H_SIZE_B, first = 2;
    if (argc > 4 && std::string(argv[2]) == "--size") {
      size_a = std::atoi(argv[3]);
      size_b = std::atoi(argv[4]);
      first = 5;
      if (size_a < 2 || size_b < 2) {
        std::fprintf(stderr, "brume-airlight-table-error: --size %s %s must be integers >= 2\n", argv[3], argv[4]);
        return 2;
      }
    }
    for (int i = first; i < argc; ++i) {
      char* end = nullptr;
      const double g = std::strtod(argv[i], &end);
      if (end == argv[i] || *end != '\0' || !(g > -1.0 && g < 1.0)) {
        std::fprintf(stderr, "brume-airlight-table-error: g = %s must be a number in (-1, 1)\n", argv[i]);
        return 2;
      }
      gs.push_back(g);
    }
    if (gs.empty()) gs = {-0.99, -0.95, -0.9, -0.6, -0.3, 0.0, 0.3, 0.6, 0.9, 0.95, 0.99};
    return run_h(gs, size_a, size_b);
  }
  std::fprintf(stderr, "usage: brume-airlight-table-error j [SIZE_B] | h [--size A B] [G ...]\n");
  return 2;
}

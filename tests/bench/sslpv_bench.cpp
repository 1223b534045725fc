// Benchmarks of the SSLPV CPU kernel (brume_sslpv): propagation of a full grid and point-light
// injection of an RSM.
//
// sslpv/propagate/<n>^3/32steps/threads:<t>: 32 gather steps of one colour channel over an n^3
// grid whose every cell holds light (a random physical intensity), homogeneous medium
// (sigma_t 1/m, sigma_s' 0.5, g 0.3, 1 cm cells), accumulation after the first 2 grids. t = 1 is the
// serial baseline in the same process; t = 2 runs the z-slices through a JobSystem with one worker
// besides the caller (CI's 2 cores). Counters: ns per cell-step and the flop rate, counting the
// sparse kernel's 6 neighbours x (6 multiply-adds + 4 multiplies) = 60 flops-as-ops per cell-step.
// sslpv/inject/256^2: 65536 texels of a spot light on a sphere into a 32^3 grid (Fresnel, Snell,
// SH of each virtual point light).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/math/split_mix64.hpp"
#include "brume/sslpv/lpv_injection.hpp"
#include "brume/sslpv/lpv_propagator.hpp"

namespace {

using namespace brume::sslpv;

LpvPropagator make_propagator(std::uint32_t n) {
  const GridDims d{n, n, n};
  auto m = LpvMedium::homogeneous(d, {1.0, 0.5, 0.3}, 0.01);
  auto p = LpvPropagator::create(std::move(*m));
  return std::move(*p);
}

void fill(LpvGrid& g) {
  brume::math::SplitMix64 rng(1);
  const GridDims d = g.dims();
  for (std::uint32_t z = 0; z < d.nz; ++z)
    for (std::uint32_t y = 0; y < d.ny; ++y)
      for (std::uint32_t x = 0; x < d.nx; ++x) {
        const float c0 = rng.uniform(0.1f, 1.0f);
        g.at(0, x, y, z) = c0;
        for (int k = 1; k < 4; ++k) g.at(k, x, y, z) = c0 * rng.uniform(-0.5f, 0.5f);
      }
}

template <std::uint32_t n>
void propagate(benchmark::State& state) {
  const auto threads = static_cast<std::uint32_t>(state.range(0));
  constexpr std::uint32_t kSteps = 32;
  std::unique_ptr<brume::jobs::JobSystem> js;
  brume::jobs::ParallelFor pf;
  if (threads > 1) {
    js = std::make_unique<brume::jobs::JobSystem>(brume::jobs::JobSystemDesc{threads - 1, false});
    pf = brume::jobs::ParallelFor(*js);
  }
  LpvPropagator p = make_propagator(n);
  LpvGrid injected(p.dims());
  fill(injected);
  for (auto _ : state) {
    state.PauseTiming();
    p.current() = injected;
    p.reset_steps();
    state.ResumeTiming();
    p.run(kSteps, pf);
    benchmark::DoNotOptimize(p.accumulated().data(0));
  }
  const double cell_steps = static_cast<double>(n) * n * n * kSteps;
  state.counters["ns_per_cell_step"] = benchmark::Counter(
      cell_steps * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["Gflop/s"] = benchmark::Counter(cell_steps * 60.0 * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

void inject(benchmark::State& state) {
  // A sphere of radius 0.15 m at the centre of a 32^3 grid of 1 cm cells, lit by a light 1 m above:
  // texel (i, j) is where the ray through it meets the sphere (only the lit cap, so every texel hits).
  const GridDims d{32, 32, 32};
  const Dir3 c{0.16, 0.16, 0.16};
  const Dir3 light{0.16, 1.16, 0.16};
  constexpr int kN = 256;
  std::vector<RsmTexel> texels;
  texels.reserve(kN * kN);
  const double r = 0.15;
  const double t = 0.99 * r / std::sqrt(1.0 - r * r);  // the cap's half-angle, just inside the silhouette
  for (int j = 0; j < kN; ++j)
    for (int i = 0; i < kN; ++i) {
      const double u = (2.0 * (i + 0.5) / kN - 1.0) * t, v = (2.0 * (j + 0.5) / kN - 1.0) * t;
      const double l = std::sqrt(1.0 + u * u + v * v);
      const Dir3 w{u / l, -1.0 / l, v / l};
      // |light + s w - c| = r, the nearer root.
      const Dir3 o{light.x - c.x, light.y - c.y, light.z - c.z};
      const double b = o.x * w.x + o.y * w.y + o.z * w.z;
      const double disc = b * b - (o.x * o.x + o.y * o.y + o.z * o.z - r * r);
      const double s = disc > 0.0 ? -b - std::sqrt(disc) : 1.0;
      const Dir3 p{light.x + s * w.x, light.y + s * w.y, light.z + s * w.z};
      const Dir3 nrm{(p.x - c.x) / r, (p.y - c.y) / r, (p.z - c.z) / r};
      const double nl = std::sqrt(nrm.x * nrm.x + nrm.y * nrm.y + nrm.z * nrm.z);
      texels.push_back({p, {nrm.x / nl, nrm.y / nl, nrm.z / nl}, 1e-4});
    }
  LpvGrid g(d);
  for (auto _ : state) {
    auto st = inject_point_light(g, {{0, 0, 0}, 0.01}, light, 1.4, texels);
    benchmark::DoNotOptimize(st);
  }
  state.counters["ns_per_texel"] = benchmark::Counter(
      kN * kN * 1e-9, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_TEMPLATE(propagate, 32)->Name("sslpv/propagate/32^3/32steps")->ArgName("threads")->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(propagate, 64)->Name("sslpv/propagate/64^3/32steps")->ArgName("threads")->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(inject)->Name("sslpv/inject/256^2")->Unit(benchmark::kMillisecond);

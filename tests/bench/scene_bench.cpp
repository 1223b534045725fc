// Benchmarks of engine/scene: building the pavilion, sampling its camera path, polygonising the slime.
#include <benchmark/benchmark.h>

#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/slime.hpp"

namespace {

void build_pavilion(benchmark::State& state) {
  for (auto _ : state) {
    auto s = brume::scene::build_pavilion(1);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(build_pavilion)->Name("scene/pavilion/build")->Unit(benchmark::kMillisecond);

void sample_pavilion_path(benchmark::State& state) {
  const brume::scene::CameraPathSampler sampler(brume::scene::pavilion_camera_path());
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sampler.sample(t));
    t = t > 36.0 ? 0.0 : t + 1.0 / 60.0;
  }
}
BENCHMARK(sample_pavilion_path)->Name("scene/camera_path/sample");

// One frame of the slime: sample the metaball field on the default 64^3 grid and polygonise it.
void polygonise_slime(benchmark::State& state) {
  const brume::scene::SlimeField field(1);
  int frame = 0;
  std::size_t triangles = 0;
  for (auto _ : state) {
    auto p = brume::scene::polygonise_slime(field, frame++ / 60.0);
    triangles = p.triangle_count();
    benchmark::DoNotOptimize(p);
  }
  state.counters["triangles"] = static_cast<double>(triangles);
}
BENCHMARK(polygonise_slime)->Name("scene/slime/polygonise")->Unit(benchmark::kMillisecond);

}  // namespace

// Benchmarks of engine/assets: loading the pavilion from an in-memory .glb (parse, checks, decode).
#include <benchmark/benchmark.h>

#include "brume/assets/gltf_loader.hpp"
#include "brume/assets/gltf_writer.hpp"
#include "brume/scene/pavilion.hpp"

namespace {

void load_glb_pavilion(benchmark::State& state) {
  const auto glb = brume::assets::write_glb(brume::scene::build_pavilion(1));
  if (!glb.ok()) {
    state.SkipWithError(glb.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    auto scene = brume::assets::load_gltf_from_memory(*glb, "pavilion.glb", {});
    benchmark::DoNotOptimize(scene);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(glb->size()));
}
BENCHMARK(load_glb_pavilion)->Name("assets/load_glb/pavilion")->Unit(benchmark::kMillisecond);

void load_glb_pavilion_draco(benchmark::State& state) {
  brume::assets::GlbWriteOptions opt;
  opt.draco = true;
  opt.draco_position_bits = 14;
  opt.draco_attribute_bits = 10;
  const auto glb = brume::assets::write_glb(brume::scene::build_pavilion(1), opt);
  if (!glb.ok()) {
    state.SkipWithError(glb.error().message.c_str());
    return;
  }
  for (auto _ : state) {
    auto scene = brume::assets::load_gltf_from_memory(*glb, "pavilion-draco.glb", {});
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(load_glb_pavilion_draco)->Name("assets/load_glb/pavilion_draco")->Unit(benchmark::kMillisecond);

}  // namespace

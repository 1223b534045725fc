// Benchmark of the null device's CPU rasteriser: a whole core frame (G-buffer, lighting, tone map) of the pavilion.
//
// workers:0 (everything on the calling thread) is the baseline the other thread counts are read
// against in the same process; the frame's pixels are identical for every count.
#include <benchmark/benchmark.h>

#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/pavilion.hpp"

namespace {

using namespace brume;

void null_raster_pavilion(benchmark::State& state) {
  constexpr std::uint32_t kW = 320, kH = 180;
  const auto workers = static_cast<std::uint32_t>(state.range(0));
  jobs::JobSystem jobs({.worker_threads = workers});
  auto device = rhi::create_null_device({.jobs = workers == 0 ? nullptr : &jobs, .record_trace = false});
  const scene::SceneData s = scene::build_pavilion(1);
  render::GpuScene gpu;
  if (!gpu.upload(*device, s).ok()) return state.SkipWithError("scene upload failed");
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  if (!inst.ok()) return state.SkipWithError("spawn_scene failed");
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = kW, .height = kH});
  if (!renderer.ok()) return state.SkipWithError("Renderer::create failed");
  render::FrameView view;
  if (!render::update_world_transforms(registry).ok() ||
      !render::extract_frame(registry, {inst->camera, kW, kH, 0, 0.0}, view).ok())
    return state.SkipWithError("extract failed");
  for (auto _ : state) {
    if (!(*renderer)->render(registry, view).ok()) return state.SkipWithError("render failed");
  }
  state.SetItemsProcessed(state.iterations() * kW * kH);  // pixels per second
}
BENCHMARK(null_raster_pavilion)
    ->Name("rhi/null/raster/pavilion/320x180")
    ->ArgName("workers")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

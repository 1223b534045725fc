// Benchmarks of the light tiles: the CPU cull kernel (256 point + 32 spot lights) against the
// brute-force per-pixel loop it replaces, at 320x180 and 1280x720.
//
// `render/lights/cull/256/<size>` runs light_cull_kernel over the whole dispatch (one thread: the
// null device's chunks are independent); `render/lights/brute/256/<size>` tests every light's cull
// sphere at every drawn pixel (the per-pixel loop a shader without lists runs just to find its
// lights). `render/lights/cull/256/ratio/<size>` times both in one loop, in thread CPU time, and
// reports brute / cull as the counter `ratio`.
#include <benchmark/benchmark.h>

#include <cstring>
#include <ctime>
#include <string>
#include <tuple>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "brume/math/rng.hpp"
#include "brume/render/light_cull.hpp"

namespace {

using namespace brume;

struct Frame {
  render::CameraView camera;
  std::vector<float> depth;
  std::vector<glm::vec3> world;  // per pixel, for the brute-force loop
  render::LightBufferData lights;
  render::LightCullBlock block{};
  std::vector<std::byte> light_bytes, grid_bytes;
};

// A floor seen from 2 m up (sky above the horizon) under 256 point + 32 spot lights.
Frame make_frame(std::uint32_t w, std::uint32_t h) {
  Frame f;
  render::CameraView& c = f.camera;
  c.width = w;
  c.height = h;
  c.near_m = 0.1f;
  c.far_m = 200.0f;
  c.position_m = glm::vec3(0.0f, 2.0f, 8.0f);
  c.view = glm::lookAt(c.position_m, glm::vec3(0.0f, 0.0f, -10.0f), glm::vec3(0, 1, 0));
  c.proj = glm::perspective(1.0f, static_cast<float>(w) / static_cast<float>(h), c.near_m, c.far_m);
  c.view_proj = c.proj * c.view;
  c.inv_view_proj = glm::inverse(c.view_proj);
  f.depth.assign(std::size_t{w} * h, 1.0f);
  f.world.assign(std::size_t{w} * h, glm::vec3(0.0f));
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(w) * 2 - 1;
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(h) * 2 - 1;
      const glm::vec4 q = c.inv_view_proj * glm::vec4(u, v, 1, 1);
      const glm::vec3 d = glm::normalize(glm::vec3(q) / q.w - c.position_m);
      if (d.y >= -1e-3f) continue;
      const glm::vec3 p = c.position_m + (-c.position_m.y / d.y) * d;
      if (glm::length(p - c.position_m) > 150.0f) continue;
      const glm::vec4 clip = c.view_proj * glm::vec4(p, 1.0f);
      f.depth[std::size_t{y} * w + x] = 0.5f * (clip.z / clip.w) + 0.5f;
      f.world[std::size_t{y} * w + x] = p;
    }
  math::Rng rng(5);
  render::FrameView view;
  view.camera = c;
  const auto r = [&](double lo, double hi) { return static_cast<float>(rng.uniform(lo, hi)); };
  for (int i = 0; i < 256; ++i) {
    view.point_lights.position_m.emplace_back(r(-12, 12), r(0.2, 3), r(-30, 6));
    view.point_lights.intensity_w_per_sr.emplace_back(r(0, 0.5), r(0, 0.5), r(0, 0.5));
    view.point_lights.range_m.push_back(0.0f);
    view.point_lights.shadow.push_back({});
  }
  for (int i = 0; i < 32; ++i) {
    view.spot_lights.position_m.emplace_back(r(-12, 12), r(1, 4), r(-30, 6));
    view.spot_lights.direction.emplace_back(0.0f, -1.0f, 0.0f);
    view.spot_lights.intensity_w_per_sr.emplace_back(r(0, 2), r(0, 2), r(0, 2));
    view.spot_lights.range_m.push_back(0.0f);
    view.spot_lights.cos_inner.push_back(0.9f);
    view.spot_lights.cos_outer.push_back(0.7f);
    view.spot_lights.shadow.push_back({});
  }
  render::LightRecordsDesc d;
  d.cutoffs.irradiance_cutoff_w_per_m2 = 0.02f;
  f.lights = render::build_light_records(view, d);
  f.block = render::light_cull_block(c, static_cast<std::uint32_t>(f.lights.local_lights()), false);
  f.light_bytes.resize(render::light_buffer_bytes(f.lights.records.size()));
  std::memcpy(f.light_bytes.data(), &f.lights.header, sizeof(f.lights.header));
  std::memcpy(f.light_bytes.data() + 16, f.lights.records.data(), f.lights.records.size() * sizeof(render::LightRecord));
  f.grid_bytes.resize(render::light_grid_bytes(f.block.grid.x, f.block.grid.y, f.block.grid.w));
  return f;
}

void run_cull(Frame& f) {
  static const rhi::CpuKernel kernel = render::light_cull_kernel();
  rhi::KernelBindings b;
  b.storage_buffers[BRUME_SSBO_LIGHTS] = f.light_bytes;
  b.storage_buffers[BRUME_SSBO_LIGHT_GRID] = f.grid_bytes;
  b.uniform_buffers[BRUME_UBO_PASS] = std::as_bytes(std::span(&f.block, 1));
  b.textures[BRUME_TEX_GBUFFER_DEPTH] = {rhi::Format::depth32f, f.camera.width, f.camera.height, 1,
                                         std::as_writable_bytes(std::span(f.depth))};
  rhi::KernelGrid g;
  g.group_count = {f.block.grid.x, f.block.grid.y, 1};
  g.local_size = {16, 16, 1};
  g.global_size = {f.block.grid.x * 16, f.block.grid.y * 16, 1};
  g.invocation_count = g.global_size.x * g.global_size.y;
  kernel({b, g}, 0, g.invocation_count);
  benchmark::DoNotOptimize(f.grid_bytes.data());
}

// Every light's sphere at every drawn pixel: how many pixel-light pairs touch.
std::size_t run_brute(const Frame& f) {
  std::size_t hits = 0;
  const std::size_t local = f.lights.local_lights();
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (f.depth[i] >= 1.0f) continue;
    for (std::size_t k = 0; k < local; ++k) {
      const render::LightRecord& l = f.lights.records[k];
      const glm::vec3 d = glm::vec3(l.position_range) - f.world[i];
      hits += glm::dot(d, d) < l.cone_cull.w * l.cone_cull.w;
    }
  }
  benchmark::DoNotOptimize(hits);
  return hits;
}

double thread_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void lights_cull(benchmark::State& state, std::uint32_t w, std::uint32_t h) {
  Frame f = make_frame(w, h);
  for (auto _ : state) run_cull(f);
  state.SetItemsProcessed(state.iterations() * std::int64_t{f.block.grid.x} * f.block.grid.y);  // tiles per second
}

void lights_brute(benchmark::State& state, std::uint32_t w, std::uint32_t h) {
  const Frame f = make_frame(w, h);
  for (auto _ : state) run_brute(f);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(f.depth.size()));  // pixels per second
}

void lights_ratio(benchmark::State& state, std::uint32_t w, std::uint32_t h) {
  Frame f = make_frame(w, h);
  double cull_s = 0.0, brute_s = 0.0;
  for (auto _ : state) {
    const double t0 = thread_seconds();
    run_cull(f);
    const double t1 = thread_seconds();
    run_brute(f);
    const double t2 = thread_seconds();
    cull_s += t1 - t0;
    brute_s += t2 - t1;
  }
  state.counters["ratio"] = cull_s > 0.0 ? brute_s / cull_s : 0.0;
}

// Registered by hand so the names end in the size.
const bool kRegistered = [] {
  for (const auto& [w, h, name] : {std::tuple{320u, 180u, "320x180"}, std::tuple{1280u, 720u, "1280x720"}}) {
    const std::string size(name);
    const std::uint32_t bw = w, bh = h;
    benchmark::RegisterBenchmark(("render/lights/cull/256/" + size).c_str(),
                                 [bw, bh](benchmark::State& st) { lights_cull(st, bw, bh); })
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("render/lights/brute/256/" + size).c_str(),
                                 [bw, bh](benchmark::State& st) { lights_brute(st, bw, bh); })
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("render/lights/cull/256/ratio/" + size).c_str(),
                                 [bw, bh](benchmark::State& st) { lights_ratio(st, bw, bh); })
        ->Unit(benchmark::kMicrosecond);
  }
  return true;
}();

}  // namespace

// Benchmarks of the light volumes' CPU reference: mesh build vs shadow-map size, Σ F over lit intervals vs a ray march per ray.
//
// light_volumes/cpu/mesh_build/R: build_light_volume_mesh of an R x R spot face with random
// occluders (R = 256 .. 2048). light_volumes/cpu/inscatter: one ray's La from its lit intervals
// (already found; the GPU finds them by rasterising the mesh) at g = 0.5, exact HG.
// light_volumes/cpu/raymarch/N: the same ray marched against the nearest-texel map with N samples.
// light_volumes/cpu/matched_march/R: calibration on an R x R map, not a timing of its own. Over 256 rays across the
// cone, the reference is the nearest-texel march at 65536 samples (the shadow map as the lighting
// reads it); the counters are the light volumes' mean relative error against it (lv_err, the mesh's
// texel-scale edges) and the smallest power-of-two N whose march has a mean error at or below it
// (matched_samples); the loop times that march per ray.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/light_volumes/shadow_march.hpp"
#include "brume/math/rng.hpp"

namespace {

using namespace brume::light_volumes;

struct Setup {
  ShadowFace face;
  PointLightRay ray;
  std::vector<LitInterval> lit;
};

ShadowFace random_face(std::uint32_t r) {
  const glm::vec3 pos(0.0f, 3.0f, 0.0f), dir(0.05f, -1.0f, 0.1f);
  const glm::mat4 vp = glm::perspective(2.0f * std::atan(0.7f), 1.0f, 0.05f, 14.0f) *
                       glm::lookAt(pos, pos + glm::normalize(dir), glm::vec3(0, 1, 0));
  brume::math::Rng rng(7);  // the same occluders (in fractions of the map) at every resolution
  std::vector<float> depth(std::size_t{r} * r, 1.0f);
  for (int q = 0; q < 12; ++q) {
    const auto x0 = static_cast<std::uint32_t>(rng.uniform(0.0, r * 0.9)), y0 = static_cast<std::uint32_t>(rng.uniform(0.0, r * 0.9));
    const auto w = static_cast<std::uint32_t>(rng.uniform(r * 0.05, r * 0.3));
    const auto h = static_cast<std::uint32_t>(rng.uniform(r * 0.05, r * 0.3));
    const auto z = static_cast<float>(rng.uniform(0.990, 0.999));
    for (std::uint32_t y = y0; y < std::min(r, y0 + h); ++y)
      for (std::uint32_t x = x0; x < std::min(r, x0 + w); ++x) depth[std::size_t{y} * r + x] = std::min(depth[std::size_t{y} * r + x], z);
  }
  return *make_shadow_face(vp, r, depth, false, glm::dvec3(pos), "bench");
}

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.face = random_face(64);
    out.ray.light = glm::dvec3(0.0, 3.0, 0.0);
    out.ray.kt = 0.15;
    out.ray.intensity = 10.0;
    // The first of a fixed set of rays across the cone, 2 .. 8 m below the light, that crosses at
    // least two shadows (three lit intervals): a god-ray pixel, not an empty one.
    const LightVolumeMesh mesh = build_light_volume_mesh(out.face);
    for (int k = 0; k < 64 && out.lit.size() < 3; ++k) {
      out.ray.eye = glm::dvec3(-7.0, -2.0 - 0.1 * (k % 8), -1.0 + 0.25 * (k / 8));
      out.ray.dir = glm::normalize(glm::dvec3(1.0, -0.02 * (k % 5), 0.01 * (k % 3)));
      out.lit = lit_intervals(mesh, out.ray.eye, out.ray.dir, 25.0);
    }
    return out;
  }();
  return s;
}

void BM_mesh_build(benchmark::State& state) {
  const ShadowFace face = random_face(static_cast<std::uint32_t>(state.range(0)));
  for (auto _ : state) {
    LightVolumeMesh m = build_light_volume_mesh(face);
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(2 * (state.range(0) - 1) * (state.range(0) - 1));
}
BENCHMARK(BM_mesh_build)->Name("light_volumes/cpu/mesh_build")->Arg(256)->Arg(512)->Arg(1024)->Arg(2048)
    ->Unit(benchmark::kMillisecond);

void BM_inscatter(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(point_inscatter(s.ray, exact_hg(0.5), s.lit));
  state.counters["intervals"] = static_cast<double>(s.lit.size());
}
BENCHMARK(BM_inscatter)->Name("light_volumes/cpu/inscatter")->Unit(benchmark::kMicrosecond);

void BM_raymarch(benchmark::State& state) {
  const Setup& s = setup();
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state)
    benchmark::DoNotOptimize(march_point_inscatter(s.ray, exact_hg(0.5), s.face, ShadowReading::kTexel, 25.0, n));
}
BENCHMARK(BM_raymarch)->Name("light_volumes/cpu/raymarch")->Arg(32)->Arg(128)->Arg(400)->Arg(4096)
    ->Unit(benchmark::kMicrosecond);

struct Calibration {
  std::vector<PointLightRay> rays;
  double lv_err = 0.0;
  int matched = 0;
};

Calibration calibrate(std::uint32_t res) {
  Calibration out;
  Setup s = setup();
  s.face = random_face(res);
  const LightVolumeMesh mesh = build_light_volume_mesh(s.face);
  brume::math::Rng rng(256);
  std::vector<double> ref, lv;
  while (out.rays.size() < 256) {
    PointLightRay r = s.ray;
    r.eye = glm::dvec3(rng.uniform(-9.0, -6.0), rng.uniform(-5.0, 2.0), rng.uniform(-3.0, 3.0));
    r.dir = glm::normalize(glm::dvec3(0.0, rng.uniform(-5.0, 0.0), rng.uniform(-1.0, 1.0)) - r.eye);
    const double want = march_point_inscatter(r, exact_hg(0.5), s.face, ShadowReading::kTexel, 25.0, 65536);
    if (!(want > 0.0)) continue;
    out.rays.push_back(r);
    ref.push_back(want);
    lv.push_back(point_inscatter(r, exact_hg(0.5), lit_intervals(mesh, r.eye, r.dir, 25.0)));
  }
  for (std::size_t i = 0; i < ref.size(); ++i) out.lv_err += std::abs(lv[i] - ref[i]) / ref[i] / static_cast<double>(ref.size());
  for (int n = 8; n <= 65536 && out.matched == 0; n *= 2) {
    double err = 0.0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      err += std::abs(march_point_inscatter(out.rays[i], exact_hg(0.5), s.face, ShadowReading::kTexel, 25.0, n) - ref[i]) /
             ref[i] / static_cast<double>(ref.size());
    if (err <= out.lv_err) out.matched = n;
  }
  return out;
}

void BM_matched_march(benchmark::State& state) {
  const auto res = static_cast<std::uint32_t>(state.range(0));
  const Calibration c = calibrate(res);
  Setup s = setup();
  s.face = random_face(res);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        march_point_inscatter(c.rays[i], exact_hg(0.5), s.face, ShadowReading::kTexel, 25.0, c.matched));
    i = (i + 1) % c.rays.size();
  }
  state.counters["lv_err"] = c.lv_err;
  state.counters["matched_samples"] = c.matched;
}
BENCHMARK(BM_matched_march)->Name("light_volumes/cpu/matched_march")->Arg(64)->Arg(256)->Unit(benchmark::kMicrosecond);

}  // namespace

// translucent_brdf/gl/...: TranslucentBrdfModule on GL (llvmpipe here) over a flat translucent floor
// (the GL test's frame: zr 2.7..3.8 cm, 1/sigma_tr 6..9 cm) under a lamp 25 cm above it, 1.2 m from
// the eye.
//
// Equal error. The reference Lsm is the naive gather at its widest square (64 px either side) over
// the 0.2 m square around the frame's centre (four LpvVolume boxes hand the rest to SSLPV, so the
// reference costs seconds, not minutes); the error of a setting is its mean relative difference
// from the reference there, all three channels. The importance gather at the default 16 samples
// per channel sets the target; the naive gather runs at the smallest half-width of 4, 6, ... 64
// px whose error is no larger. Both are then timed over the whole 640x360 floor; counters:
// error, half_width_px (naive), lsm_gpu_ms (translucent-brdf-multiple's timer query).
// translucent_brdf/gl/passes/WxH: each pass's GPU ms at the default settings.
// translucent_brdf/gl/triangles/N/640x360: a marble torus of N triangles (the paper's Table 2
// counts); each pass's GPU ms, and the growth of G-buffer + module cost from N = 2886 against the
// paper's fps growth (62 fps at 2886 triangles, 45 at 871414), when 2886 ran first in the process.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/scene/mesh_ops.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"
#include "gl_bench_device.hpp"

namespace {

using namespace brume;
using translucent_brdf::GatherMode;

scene::SceneData floor_scene() {
  scene::SceneData s;
  scene::Material m;
  m.name = "floor";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.roughness_factor = 0.5f;
  m.metallic_factor = 0.0f;
  scene::TranslucentMaterial t;
  t.sigma_s_reduced_per_m = {25.0f, 30.0f, 35.0f};
  t.sigma_a_per_m = {1.5f, 2.0f, 2.5f};
  t.ior = 1.3f;
  m.translucent = t;
  s.materials.push_back(m);
  scene::Primitive p;
  p.positions = {{-3, 0, -3}, {3, 0, -3}, {3, 0, 3}, {-3, 0, 3}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  p.material = 0;
  s.meshes.push_back({"floor", {p}});
  scene::Node floor;
  floor.name = "floor";
  floor.mesh = 0;
  s.nodes.push_back(floor);
  s.lights.push_back({"lamp", scene::PointLight{glm::vec3(0.6f, 0.5f, 0.4f), 0.0f, {}}});
  scene::Node ln;
  ln.name = "lamp";
  ln.light = 0;
  ln.local.translation_m = glm::vec3(0.15f, 0.25f, -0.9f);
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  return s;
}

struct TbrdfGlWorld {
  bench::GlBenchDevice gl;
  std::unique_ptr<jobs::JobSystem> jobs;
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  translucent_brdf::TranslucentBrdfModule* module = nullptr;
  render::FrameView view;
  std::uint32_t width = 0, height = 0;
  std::uint64_t frame = 0;
  std::string error;

  void init(std::uint32_t w, std::uint32_t h) {
    init(w, h, floor_scene(), {0.0, 1.2, 0.0}, {0.0, 0.0, -1.0});
  }

  void init(std::uint32_t w, std::uint32_t h, scene::SceneData world, glm::dvec3 eye, glm::dvec3 target) {
    width = w;
    height = h;
    auto d = bench::create_gl_bench_device();
    if (!d) {
      error = d.error().message;
      return;
    }
    gl = std::move(d).value();
    jobs = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    scene = std::move(world);
    if (auto s = gpu.upload(*gl.device, scene); !s) error = s.error().message;
    auto inst_r = render::spawn_scene(scene, registry);
    if (!inst_r) {
      error = inst_r.error().message;
      return;
    }
    inst = *inst_r;
    auto r = render::Renderer::create(*gl.device, *jobs, gpu, {.width = w, .height = h});
    if (!r) {
      error = r.error().message;
      return;
    }
    renderer = std::move(r).value();
    auto m = std::make_unique<translucent_brdf::TranslucentBrdfModule>();
    module = m.get();
    if (auto s = renderer->add_module(std::move(m)); !s) error = s.error().message;
    auto& tr = registry.get<scene::Transform>(inst.camera);
    tr.translation_m = glm::vec3(eye);
    tr.rotation = glm::quat(scene::look_at_rotation(eye, target));
  }

  void render_once() {
    (void)render::update_world_transforms(registry);
    (void)render::extract_frame(registry, {inst.camera, width, height, frame, 0.0}, view);
    if (auto s = renderer->render(registry, view); !s) error = s.error().message;
    gl.device->finish();
    ++frame;
  }

  void set(GatherMode g, int half_width, translucent_brdf::DebugView v) {
    translucent_brdf::TranslucentBrdfSettings s = module->settings();
    s.gather = g;
    s.naive_radius_px = half_width;
    s.view = v;
    if (auto st = module->set_settings(s); !st) error = st.error().message;
  }

  std::vector<float> read_scene_color() {
    const auto* color = renderer->graph().blackboard().find<render::SceneColor>();
    auto bytes = gl.device->read_texture(render::texture_of(renderer->graph().resource(color->color).backend_id));
    std::vector<float> out(std::size_t{width} * height * 4);
    if (!bytes || bytes->size() != out.size() * 4) {
      error = "SceneColor is not rgba32f";
      return out;
    }
    std::memcpy(out.data(), bytes->data(), bytes->size());
    return out;
  }
};

struct EqualError {
  double importance_error = 0.0;
  double naive_error = 0.0;
  int half_width = 0;
};

TbrdfGlWorld* world_640() {
  static TbrdfGlWorld* w = [] {
    auto* g = new TbrdfGlWorld();  // lives for the process: the GL context must outlive every benchmark
    g->init(640, 360);
    return g;
  }();
  return w;
}

// Once per process: the reference, the importance gather's error, the naive half-width that matches it.
const EqualError& equal_error() {
  static EqualError e = [] {
    EqualError out;
    TbrdfGlWorld* w = world_640();
    if (!w->error.empty()) return out;
    std::vector<ecs::Entity> boxes;
    const scene::LpvVolume b[] = {{{-4, -1, -4}, {-0.1f, 1, 4}, {32, 32, 32}, 8},
                                  {{0.1f, -1, -4}, {4, 1, 4}, {32, 32, 32}, 8},
                                  {{-4, -1, -4}, {4, 1, -1.1f}, {32, 32, 32}, 8},
                                  {{-4, -1, -0.9f}, {4, 1, 4}, {32, 32, 32}, 8}};
    for (const auto& v : b) {
      boxes.push_back(w->registry.create());
      w->registry.emplace<scene::LpvVolume>(boxes.back(), v);
    }
    auto lsm = [&](GatherMode g, int half_width) {
      w->set(g, half_width, translucent_brdf::DebugView::multiple);
      w->render_once();
      return w->read_scene_color();
    };
    const std::vector<float> ref = lsm(GatherMode::naive, BRUME_TBRDF_MAX_NAIVE_RADIUS_PX);
    const std::vector<float> base = [&] {
      w->set(GatherMode::importance, 1, translucent_brdf::DebugView::phong);
      w->render_once();
      return w->read_scene_color();
    }();
    auto error_of = [&](const std::vector<float>& img) {
      double sum = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < img.size(); ++i) {
        if (i % 4 == 3 || ref[i] == base[i]) continue;  // passed through: not the module's pixel
        sum += std::abs(static_cast<double>(img[i]) - ref[i]) / std::max(static_cast<double>(ref[i]), 1e-12);
        ++n;
      }
      return n > 0 ? sum / n : 0.0;
    };
    out.importance_error = error_of(lsm(GatherMode::importance, 1));
    for (int r = 4; r <= BRUME_TBRDF_MAX_NAIVE_RADIUS_PX; r += 2) {
      out.half_width = r;
      out.naive_error = error_of(lsm(GatherMode::naive, r));
      if (out.naive_error <= out.importance_error) break;
    }
    for (ecs::Entity box : boxes) w->registry.destroy(box);
    w->set(GatherMode::importance, BRUME_TBRDF_DEFAULT_NAIVE_RADIUS_PX, translucent_brdf::DebugView::full);
    return out;
  }();
  return e;
}

void run_gather(benchmark::State& state, GatherMode g) {
  TbrdfGlWorld* w = world_640();
  const EqualError& e = equal_error();
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  w->set(g, g == GatherMode::naive ? e.half_width : BRUME_TBRDF_DEFAULT_NAIVE_RADIUS_PX, translucent_brdf::DebugView::full);
  for (int i = 0; i < 3; ++i) w->render_once();
  double ms = 0.0;
  int n = 0;
  for (auto _ : state) {
    w->render_once();
    if (const auto t = bench::prefixed_gpu_ms(*w->renderer, "translucent-brdf-multiple", 1)) {
      ms += *t;
      ++n;
    }
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  state.counters["error"] = g == GatherMode::naive ? e.naive_error : e.importance_error;
  if (g == GatherMode::naive) state.counters["half_width_px"] = e.half_width;
  if (n > 0) state.counters["lsm_gpu_ms"] = ms / n;
}

void BM_importance(benchmark::State& state) { run_gather(state, GatherMode::importance); }
void BM_naive(benchmark::State& state) { run_gather(state, GatherMode::naive); }

void run_passes(benchmark::State& state, std::uint32_t w_px, std::uint32_t h_px) {
  static TbrdfGlWorld* big = nullptr;
  TbrdfGlWorld* w = w_px == 640 ? world_640() : big;
  if (w == nullptr) {
    big = new TbrdfGlWorld();  // lives for the process, as world_640
    big->init(w_px, h_px);
    w = big;
  }
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  w->set(GatherMode::importance, BRUME_TBRDF_DEFAULT_NAIVE_RADIUS_PX, translucent_brdf::DebugView::full);
  for (int i = 0; i < 3; ++i) w->render_once();
  // Every translucent-brdf pass the frame has (thickness and transmission only while lambda3 > 0).
  std::map<std::string, double> ms;
  int n = 0;
  for (auto _ : state) {
    w->render_once();
    const graph::FrameTimings* t = w->renderer->timings(w->renderer->graph().frame() - 2);
    if (t == nullptr) continue;
    std::map<std::string, double> frame;
    for (const auto& p : t->passes)
      if (p.gpu_ms && p.name.rfind("translucent-brdf-", 0) == 0) frame[p.name.substr(17)] += *p.gpu_ms;
    if (!frame.contains("multiple")) continue;
    for (const auto& [name, v] : frame) ms[name] += v;
    ++n;
  }
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  for (const auto& [name, v] : ms) state.counters[name + "_gpu_ms"] = v / n;
}

void BM_passes_640(benchmark::State& state) { run_passes(state, 640, 360); }
void BM_passes_1280(benchmark::State& state) { run_passes(state, 1280, 720); }

// Stand-ins for the paper's Table 2 models (Dinosaur 2886, Sphere 19800, Bunny 69451, Dragon 871414
// triangles): a bumpy torus of `minor` x `major` quads, 2 minor major triangles, of the same size on
// screen and the same material at every count, so that only the triangle count changes. Marble,
// 3 cm across, seen from 11 cm under a lamp.
scene::SceneData torus_scene(int minor, int major) {
  scene::SceneData s;
  scene::Material m;
  m.name = "torus";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.roughness_factor = 0.4f;
  m.metallic_factor = 0.0f;
  scene::TranslucentMaterial t;
  t.sigma_s_reduced_per_m = {2190.0f, 2620.0f, 3000.0f};  // Jensen et al. 2001 marble, 1/mm -> 1/m
  t.sigma_a_per_m = {2.1f, 4.1f, 7.1f};
  t.ior = 1.5f;
  m.translucent = t;
  s.materials.push_back(m);
  scene::Primitive p;
  constexpr float kTwoPi = 6.2831853f, kMajorR = 0.03f, kMinorR = 0.011f;
  for (int j = 0; j < major; ++j)
    for (int i = 0; i < minor; ++i) {
      const float u = kTwoPi * static_cast<float>(j) / static_cast<float>(major);
      const float v = kTwoPi * static_cast<float>(i) / static_cast<float>(minor);
      // Bumps that every count resolves (7 x 3 periods): the silhouette is the same at 2.9K and 871K.
      const float r = kMinorR * (1.0f + 0.15f * std::sin(7.0f * u) * std::sin(3.0f * v));
      const float ring = kMajorR + r * std::cos(v);
      p.positions.emplace_back(ring * std::cos(u), r * std::sin(v), ring * std::sin(u));
    }
  const auto vertex = [&](int j, int i) {
    return static_cast<std::uint32_t>((j % major) * minor + (i % minor));
  };
  for (int j = 0; j < major; ++j)
    for (int i = 0; i < minor; ++i) {
      const std::uint32_t a = vertex(j, i), b = vertex(j + 1, i), c = vertex(j + 1, i + 1), d = vertex(j, i + 1);
      p.indices.insert(p.indices.end(), {a, c, b, a, d, c});
    }
  scene::compute_normals(p);
  p.material = 0;
  s.meshes.push_back({"torus", {p}});
  scene::Node n;
  n.name = "torus";
  n.mesh = 0;
  s.nodes.push_back(n);
  s.lights.push_back({"lamp", scene::PointLight{glm::vec3(0.004f), 0.0f, {}}});
  scene::Node ln;
  ln.name = "lamp";
  ln.light = 0;
  ln.local.translation_m = glm::vec3(0.04f, 0.08f, 0.06f);
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{0.9f, 0.005f, 10.0f, 0.0f});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  s.sky = scene::Sky{{0.02f, 0.02f, 0.025f}, {0.01f, 0.01f, 0.012f}};
  return s;
}

struct TriangleCase {
  int paper_triangles;
  int minor, major;  // 2 minor major within 0.1% of paper_triangles
  double paper_fps;  // Table 2, GTX 465
};

constexpr TriangleCase kTriangleCases[] = {
    {2886, 19, 76, 62.0}, {19800, 60, 165, 55.0}, {69451, 97, 358, 50.0}, {871414, 399, 1092, 45.0}};

// Per frame, summed over the measured frames: the G-buffer and every translucent-brdf pass.
struct TriangleCost {
  double gbuffer_ms = 0.0;
  double module_ms = 0.0;
};
std::optional<TriangleCost> g_triangles_baseline;  // the 2886-triangle case of this process

// One world per case for the process, as world_640 (each benchmark calls this once per trial),
// made current and warmed up.
TbrdfGlWorld* triangle_world(const TriangleCase& tc) {
  static std::map<int, std::unique_ptr<TbrdfGlWorld>> worlds;
  auto& slot = worlds[tc.paper_triangles];
  if (!slot) {
    slot = std::make_unique<TbrdfGlWorld>();
    slot->init(640, 360, torus_scene(tc.minor, tc.major), {0.0, 0.075, 0.08}, {0.0, 0.0, 0.0});
    if (slot->gl.ctx) slot->gl.ctx->make_current();
    for (int i = 0; i < 3 && slot->error.empty(); ++i) slot->render_once();
  }
  if (slot->gl.ctx) slot->gl.ctx->make_current();
  return slot.get();
}

// One frame of `w`; adds the GPU ms of its passes (the frame two before: timer queries arrive late)
// to `pass_ms` and `cost`. False while those times are not in.
bool time_triangle_frame(TbrdfGlWorld& w, std::map<std::string, double>& pass_ms, TriangleCost& cost) {
  w.render_once();
  const graph::FrameTimings* t = w.renderer->timings(w.renderer->graph().frame() - 2);
  if (t == nullptr) return false;
  std::map<std::string, double> frame;
  for (const auto& p : t->passes)
    if (p.gpu_ms) frame[p.name] += *p.gpu_ms;
  if (!frame.contains("scene-gbuffer") || !frame.contains("translucent-brdf-multiple")) return false;
  for (const auto& [name, ms] : frame) {
    pass_ms[name] += ms;
    if (name == "scene-gbuffer") cost.gbuffer_ms += ms;
    if (name.rfind("translucent-brdf-", 0) == 0) cost.module_ms += ms;
  }
  return true;
}

void run_triangles(benchmark::State& state, const TriangleCase& tc) {
  TbrdfGlWorld* w = triangle_world(tc);
  if (!w->error.empty()) {
    state.SkipWithError(w->error.c_str());
    return;
  }
  std::map<std::string, double> pass_ms;
  TriangleCost cost;
  int n = 0;
  for (auto _ : state)
    if (time_triangle_frame(*w, pass_ms, cost)) ++n;
  if (!w->error.empty()) state.SkipWithError(w->error.c_str());
  const std::size_t triangles = w->scene.meshes[0].primitives[0].triangle_count();
  state.counters["triangles"] = static_cast<double>(triangles);
  if (n == 0) return;
  for (const auto& [name, ms] : pass_ms) state.counters[name + "_gpu_ms"] = ms / n;
  cost.gbuffer_ms /= n;
  cost.module_ms /= n;
  state.counters["gbuffer+module_gpu_ms"] = cost.gbuffer_ms + cost.module_ms;
  if (tc.paper_triangles == kTriangleCases[0].paper_triangles) g_triangles_baseline = cost;
  if (g_triangles_baseline && tc.paper_triangles != kTriangleCases[0].paper_triangles) {
    // Growth of a frame's cost from the smallest model: ours over the passes that see triangles or
    // pixels of the module, the paper's from its whole-frame fps (1/fps).
    const double ours = (cost.gbuffer_ms + cost.module_ms) / (g_triangles_baseline->gbuffer_ms + g_triangles_baseline->module_ms);
    const double paper = kTriangleCases[0].paper_fps / tc.paper_fps;
    state.counters["growth_vs_2886"] = ours;
    state.counters["gbuffer_growth_vs_2886"] = cost.gbuffer_ms / g_triangles_baseline->gbuffer_ms;
    state.counters["module_growth_vs_2886"] = cost.module_ms / g_triangles_baseline->module_ms;
    state.counters["paper_growth_vs_2886"] = paper;
    state.counters["growth_over_paper"] = ours / paper;
  }
}

}  // namespace

BENCHMARK(BM_importance)->Name("translucent_brdf/gl/importance/640x360")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_naive)->Name("translucent_brdf/gl/naive/640x360")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_passes_640)->Name("translucent_brdf/gl/passes/640x360")->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_passes_1280)->Name("translucent_brdf/gl/passes/1280x720")->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
// The four cases in turn, one frame each per iteration, so that the shared machine's load falls on
// all of them alike: the growth figures of this one are the ones to quote.
void BM_triangles_interleaved(benchmark::State& state) {
  constexpr int kCases = 4;
  TbrdfGlWorld* worlds[kCases];
  for (int c = 0; c < kCases; ++c) {
    worlds[c] = triangle_world(kTriangleCases[c]);
    if (!worlds[c]->error.empty()) {
      state.SkipWithError(worlds[c]->error.c_str());
      return;
    }
  }
  std::map<std::string, double> pass_ms[kCases];
  TriangleCost cost[kCases];
  int n[kCases] = {0, 0, 0, 0};
  for (auto _ : state)
    for (int c = 0; c < kCases; ++c) {
      worlds[c]->gl.ctx->make_current();
      if (time_triangle_frame(*worlds[c], pass_ms[c], cost[c])) ++n[c];
    }
  for (int c = 0; c < kCases; ++c)
    if (n[c] == 0) return;
  const auto total = [&](int c) { return (cost[c].gbuffer_ms + cost[c].module_ms) / n[c]; };
  for (int c = 0; c < kCases; ++c) {
    const std::string tag = std::to_string(kTriangleCases[c].paper_triangles);
    state.counters[tag + "_gbuffer_gpu_ms"] = cost[c].gbuffer_ms / n[c];
    state.counters[tag + "_module_gpu_ms"] = cost[c].module_ms / n[c];
    for (const auto& [name, ms] : pass_ms[c])
      if (name.rfind("translucent-brdf-", 0) == 0) state.counters[tag + "_" + name.substr(17) + "_gpu_ms"] = ms / n[c];
    if (c == 0) continue;
    const double ours = total(c) / total(0);
    const double paper = kTriangleCases[0].paper_fps / kTriangleCases[c].paper_fps;
    state.counters[tag + "_growth"] = ours;
    state.counters[tag + "_paper_growth"] = paper;
    state.counters[tag + "_growth_over_paper"] = ours / paper;
  }
}

BENCHMARK_CAPTURE(run_triangles, 2886, kTriangleCases[0])
    ->Name("translucent_brdf/gl/triangles/2886/640x360")->Unit(benchmark::kMillisecond)->MinTime(5.0)->UseRealTime();
BENCHMARK_CAPTURE(run_triangles, 19800, kTriangleCases[1])
    ->Name("translucent_brdf/gl/triangles/19800/640x360")->Unit(benchmark::kMillisecond)->MinTime(5.0)->UseRealTime();
BENCHMARK_CAPTURE(run_triangles, 69451, kTriangleCases[2])
    ->Name("translucent_brdf/gl/triangles/69451/640x360")->Unit(benchmark::kMillisecond)->MinTime(5.0)->UseRealTime();
BENCHMARK_CAPTURE(run_triangles, 871414, kTriangleCases[3])
    ->Name("translucent_brdf/gl/triangles/871414/640x360")->Unit(benchmark::kMillisecond)->MinTime(5.0)->UseRealTime();
BENCHMARK(BM_triangles_interleaved)
    ->Name("translucent_brdf/gl/triangles/interleaved/640x360")->Unit(benchmark::kMillisecond)->Iterations(8)->UseRealTime();

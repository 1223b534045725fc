// Benchmarks of the clouds' diffusion solve on the cloudscape scene's 100 x 80 x 60 density grid
// (40 x 20 x 40 m voxels, kappa = 0.05/m at density 1, albedo 0.99, g 0.85), 2 threads.
//
// The source is the first-scattered light of a sun straight overhead (irradiance 1, Beer's law
// down each column): Q0 = kappa a E / (4 pi), Q1 = g Q0 (0, -1, 0). The reduced-incident-radiance
// step of the pipeline (96 direction bins) replaces it later; the matrix, which is what the
// solvers' speed depends on, is already the cloud's.
//
// Voxels thinner than optical depth 0.1 across their smallest edge (kappa < 0.005/m, density
// < 0.1: the fBm's soft fringes) are clear air for the diffusion solve: the diffusion
// approximation needs many scatterings per voxel, and the pipeline's final gather treats such
// low-density segments by the Poisson-weighted phase convolutions instead (Max et al.'s
// threshold T). Without the threshold D = 1 / (3 sigma_tr) spans six decades across the fringe;
// .../all_voxels measures that case.
//
// clouds/diffusion/multigrid/100x80x60: hierarchy setup + the default cycles to a 1e-6 relative
// residual, per iteration. Counters: cycles, the mean and last convergence factor per cycle.
// clouds/diffusion/gauss_seidel/100x80x60: red-black sweeps, capped at kGaussSeidelCap; the sweep
// count to 1e-6 is extrapolated from the convergence rate per sweep over the last quarter of the
// run (rate_change: its relative change against the quarter before, small when asymptotic).
#include <benchmark/benchmark.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <numbers>
#include <variant>
#include <vector>

#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_clear_air.hpp"
#include "brume/clouds/cloud_diffusion.hpp"
#include "brume/clouds/cloud_cube_field.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/incident_radiance.hpp"
#include "brume/clouds/multigrid.hpp"
#include "brume/clouds/red_black_gauss_seidel.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/scene_data.hpp"

namespace {

using namespace brume::clouds;

constexpr double kTolerance = 1e-6;
constexpr std::uint32_t kGaussSeidelCap = 3000;
constexpr double kThinVoxelExtinction = 0.1 / 20.0;  // optical depth 0.1 across a 20 m edge

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

DiffusionSystem make_cloudscape_system(double empty_extinction) {
  const brume::scene::DensityGrid grid = brume::scene::cloud_density_grid(1);
  CloudDiffusionInput in;
  in.size = {grid.size[0], grid.size[1], grid.size[2]};
  for (std::size_t a = 0; a < 3; ++a) in.spacing[a] = brume::scene::kCloudCellM[a];
  in.albedo = 0.99;
  in.g = 0.85;
  in.empty_extinction = empty_extinction;
  const std::size_t n = grid.values.size();
  in.extinction.resize(n);
  in.q0.assign(n, 0.0f);
  in.q1.assign(n, glm::vec3(0.0f));
  const double kappa_max = 0.05;
  for (std::size_t p = 0; p < n; ++p) in.extinction[p] = static_cast<float>(kappa_max * grid.values[p]);
  for (std::uint32_t z = 0; z < grid.size[2]; ++z)
    for (std::uint32_t x = 0; x < grid.size[0]; ++x) {
      double tau = 0.0;  // optical depth from the top of the grid to the voxel's top face
      for (std::uint32_t y = grid.size[1]; y-- > 0;) {
        const std::size_t p = grid.index(x, y, z);
        const double kappa = in.extinction[p];
        const double E = std::exp(-(tau + 0.5 * kappa * in.spacing[1]));
        const double q0 = kappa * in.albedo * E / (4.0 * std::numbers::pi);
        in.q0[p] = static_cast<float>(q0);
        in.q1[p] = glm::vec3(0.0f, static_cast<float>(-in.g * q0), 0.0f);
        tau += kappa * in.spacing[1];
      }
    }
  return assemble_cloud_diffusion(in);
}

const DiffusionSystem& cloudscape_system() {
  static const DiffusionSystem system = make_cloudscape_system(kThinVoxelExtinction);
  return system;
}
const DiffusionSystem& cloudscape_system_all_voxels() {
  static const DiffusionSystem system = make_cloudscape_system(0.0);
  return system;
}

// workers = 0: no job system at all, everything on the calling thread (its CPU time is the work).
void run_multigrid(benchmark::State& state, const DiffusionSystem& s, std::uint32_t max_cycles, std::uint32_t workers,
                   const MultigridSettings& settings = {}) {
  brume::jobs::JobSystem js({.worker_threads = workers});
  brume::jobs::JobSystem* jobs = workers > 0 ? &js : nullptr;
  SolveReport report;
  std::size_t levels = 0;
  double setup_ms = 0.0, solve_ms = 0.0, setup_cpu_ms = 0.0, solve_cpu_ms = 0.0;
  for (auto _ : state) {
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    auto mg = Multigrid::build(s, settings);
    if (!mg) {
      state.SkipWithError(mg.error().message.c_str());
      return;
    }
    const double c1 = thread_cpu_ms();
    const auto t1 = std::chrono::steady_clock::now();
    levels = mg->level_count();
    report = mg->solve({.tolerance = kTolerance, .max_iterations = max_cycles}, jobs);
    benchmark::DoNotOptimize(report.phi.data());
    setup_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    solve_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    setup_cpu_ms += c1 - c0;
    solve_cpu_ms += thread_cpu_ms() - c1;
  }
  // Wall time of the hierarchy build and of the cycles, and the calling thread's CPU time of each
  // (with workers = 0 the whole work).
  state.counters["setup_ms"] = benchmark::Counter(setup_ms, benchmark::Counter::kAvgIterations);
  state.counters["solve_ms"] = benchmark::Counter(solve_ms, benchmark::Counter::kAvgIterations);
  state.counters["setup_cpu_ms"] = benchmark::Counter(setup_cpu_ms, benchmark::Counter::kAvgIterations);
  state.counters["solve_cpu_ms"] = benchmark::Counter(solve_cpu_ms, benchmark::Counter::kAvgIterations);
  const auto& h = report.residual_history;
  state.counters["cycles"] = report.iterations;
  state.counters["work_sweeps"] = report.work_sweeps;  // fine-grid sweep equivalents (solve_report.hpp)
  state.counters["levels"] = static_cast<double>(levels);
  state.counters["residual"] = report.residual();
  state.counters["factor_mean"] = std::pow(h.back() / h.front(), 1.0 / report.iterations);
  state.counters["factor_last"] = h.size() >= 2 ? h[h.size() - 1] / h[h.size() - 2] : 0.0;
  state.counters["unknowns"] = static_cast<double>(std::count(s.active.begin(), s.active.end(), std::uint8_t{1}));
  if (!report.converged) state.SkipWithError("multigrid did not reach 1e-6");
}

void clouds_diffusion_multigrid(benchmark::State& state) { run_multigrid(state, cloudscape_system(), 100, 1); }
BENCHMARK(clouds_diffusion_multigrid)->Name("clouds/diffusion/multigrid/100x80x60")->Unit(benchmark::kMillisecond);
void clouds_diffusion_multigrid_serial(benchmark::State& state) { run_multigrid(state, cloudscape_system(), 100, 0); }
BENCHMARK(clouds_diffusion_multigrid_serial)
    ->Name("clouds/diffusion/multigrid/100x80x60/serial")
    ->Unit(benchmark::kMillisecond);
// The default cycle against plain (omega = 1) Gauss-Seidel smoothing, V(2,2) and V(1,1), in the
// same process: what over-relaxation and the sweep counts buy.
void clouds_diffusion_multigrid_serial_plain_v22(benchmark::State& state) {
  MultigridSettings v22;
  v22.pre_smooth = 2;
  v22.post_smooth = 2;
  v22.relaxation = 1.0;
  run_multigrid(state, cloudscape_system(), 100, 0, v22);
}
BENCHMARK(clouds_diffusion_multigrid_serial_plain_v22)
    ->Name("clouds/diffusion/multigrid/100x80x60/serial/plain_v22")
    ->Unit(benchmark::kMillisecond);
void clouds_diffusion_multigrid_serial_v11(benchmark::State& state) {
  MultigridSettings v11;
  v11.pre_smooth = 1;
  v11.post_smooth = 1;
  run_multigrid(state, cloudscape_system(), 100, 0, v11);
}
BENCHMARK(clouds_diffusion_multigrid_serial_v11)
    ->Name("clouds/diffusion/multigrid/100x80x60/serial/v11")
    ->Unit(benchmark::kMillisecond);
void clouds_diffusion_multigrid_serial_v22(benchmark::State& state) {
  MultigridSettings v22;
  v22.pre_smooth = 2;
  v22.post_smooth = 2;
  run_multigrid(state, cloudscape_system(), 100, 0, v22);
}
BENCHMARK(clouds_diffusion_multigrid_serial_v22)
    ->Name("clouds/diffusion/multigrid/100x80x60/serial/v22")
    ->Unit(benchmark::kMillisecond);

void clouds_diffusion_multigrid_all_voxels(benchmark::State& state) {
  run_multigrid(state, cloudscape_system_all_voxels(), 400, 1);
}
BENCHMARK(clouds_diffusion_multigrid_all_voxels)
    ->Name("clouds/diffusion/multigrid/100x80x60/all_voxels")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

void run_gauss_seidel(benchmark::State& state, std::uint32_t workers) {
  const DiffusionSystem& s = cloudscape_system();
  brume::jobs::JobSystem js({.worker_threads = workers});
  brume::jobs::JobSystem* jobs = workers > 0 ? &js : nullptr;
  SolveReport report;
  double seconds = 0.0;
  double cpu_ms = 0.0;
  for (auto _ : state) {
    const double c0 = thread_cpu_ms();
    const auto t0 = std::chrono::steady_clock::now();
    report = solve_gauss_seidel(s, {.tolerance = kTolerance, .max_iterations = kGaussSeidelCap, .check_every = 100}, jobs);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_ms = thread_cpu_ms() - c0;
    benchmark::DoNotOptimize(report.phi.data());
  }
  // History: one entry every 100 sweeps. Rates per sweep over the last two quarters.
  const auto& h = report.residual_history;
  const std::size_t n = h.size() - 1, q = n / 4;
  const double sweeps_per_entry = 100.0;
  const double rate_last = std::pow(h[n] / h[n - q], 1.0 / (sweeps_per_entry * static_cast<double>(q)));
  const double rate_before = std::pow(h[n - q] / h[n - 2 * q], 1.0 / (sweeps_per_entry * static_cast<double>(q)));
  const double remaining = report.converged ? 0.0 : std::log(kTolerance / h[n]) / std::log(rate_last);
  const double sweeps_to_tol = report.iterations + remaining;
  state.counters["sweeps_run"] = report.iterations;
  state.counters["residual_reached"] = h[n];
  state.counters["rate_per_sweep"] = rate_last;
  state.counters["rate_change"] = std::abs(rate_last - rate_before) / (1.0 - rate_last);
  state.counters["sweeps_to_1e-6"] = sweeps_to_tol;
  state.counters["seconds_to_1e-6"] = seconds * sweeps_to_tol / report.iterations;
  state.counters["cpu_ms_to_1e-6"] = cpu_ms * sweeps_to_tol / report.iterations;
  // Work in fine-grid sweep equivalents (solve_report.hpp): sweeps plus one residual per 100;
  // extrapolated like the sweeps when the cap stops the run first.
  const double gs_work = report.work_sweeps * sweeps_to_tol / report.iterations;
  state.counters["work_sweeps_to_1e-6"] = gs_work;
  // What a 1e-6 residual means for each solver: the max error against a 1e-11 multigrid solution,
  // relative to its max (untimed).
  auto mg = Multigrid::build(s);
  if (!mg) return;
  const SolveReport tight = mg->solve({.tolerance = 1e-11, .max_iterations = 200}, jobs);
  const SolveReport mg6 = mg->solve({.tolerance = kTolerance, .max_iterations = 100}, jobs);
  double peak = 0.0, err_gs = 0.0, err_mg = 0.0;
  for (std::size_t p = 0; p < tight.phi.size(); ++p) {
    peak = std::max(peak, std::abs(tight.phi[p]));
    err_gs = std::max(err_gs, std::abs(report.phi[p] - tight.phi[p]));
    err_mg = std::max(err_mg, std::abs(mg6.phi[p] - tight.phi[p]));
  }
  state.counters["gs_error_at_1e-6"] = err_gs / peak;
  // The default multigrid's count for the same system and tolerance: the work ratio, independent of the load.
  state.counters["mg_work_sweeps"] = mg6.work_sweeps;
  state.counters["work_ratio"] = gs_work / mg6.work_sweeps;
  state.counters["mg_error_at_1e-6"] = err_mg / peak;
}
void clouds_diffusion_gauss_seidel(benchmark::State& state) { run_gauss_seidel(state, 1); }
BENCHMARK(clouds_diffusion_gauss_seidel)
    ->Name("clouds/diffusion/gauss_seidel/100x80x60")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
void clouds_diffusion_gauss_seidel_serial(benchmark::State& state) { run_gauss_seidel(state, 0); }
BENCHMARK(clouds_diffusion_gauss_seidel_serial)
    ->Name("clouds/diffusion/gauss_seidel/100x80x60/serial")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// The cloudscape's cloud, sun (green channel) and first camera keyframe.
struct CloudscapeSetup {
  CloudMedium medium;
  CloudLighting lighting;
  CloudCamera camera;
};

bool cloudscape_setup(benchmark::State& state, CloudscapeSetup& out) {
  const brume::scene::SceneData scene = brume::scene::build_cloudscape(1);
  auto medium = medium_from_scene(scene.cloud_volumes[0], scene.grids[0]);
  if (!medium.ok() || !scene.sky) {
    state.SkipWithError("the cloudscape has no valid cloud or sky");
    return false;
  }
  const brume::scene::Node* sun = nullptr;
  const brume::scene::Node* cam = nullptr;
  for (const auto& n : scene.nodes) {
    if (n.light >= 0 && !sun) sun = &n;
    if (n.camera >= 0 && !cam) cam = &n;
  }
  const auto* light = sun ? std::get_if<brume::scene::DirectionalLight>(&scene.lights[static_cast<std::size_t>(sun->light)].value) : nullptr;
  if (!light || !cam) {
    state.SkipWithError("the cloudscape has no directional sun or no camera");
    return false;
  }
  const glm::dvec3 travel = glm::normalize(glm::dvec3(sun->local.rotation * glm::vec3(0.0f, 0.0f, -1.0f)));
  auto lighting = lighting_channel(*light, travel, *scene.sky, 1);
  if (!lighting.ok()) {
    state.SkipWithError(lighting.error().message.c_str());
    return false;
  }
  out.medium = std::move(medium.value());
  out.lighting = *lighting;
  out.camera.position_m = glm::dvec3(cam->local.translation_m);
  out.camera.forward = glm::normalize(glm::dvec3(cam->local.rotation * glm::vec3(0.0f, 0.0f, -1.0f)));
  out.camera.vertical_fov_rad = scene.cameras[static_cast<std::size_t>(cam->camera)].vertical_fov_rad;
  out.camera.width = 480;
  out.camera.height = 360;
  return true;
}

// clouds/incident/100x80x60: step 2 alone on the cloudscape (the sun and 96 sky bins), on 2
// threads (wall) and serial (the calling thread's CPU time is the whole work: cpu_ms).
void run_incident(benchmark::State& state, std::uint32_t workers) {
  CloudscapeSetup setup;
  if (!cloudscape_setup(state, setup)) return;
  brume::jobs::JobSystem js({.worker_threads = workers});
  const brume::jobs::ParallelFor parallel = workers ? brume::jobs::ParallelFor(js) : brume::jobs::ParallelFor();
  double cpu = 0.0;
  for (auto _ : state) {
    const double c0 = thread_cpu_ms();
    auto r = compute_incident_radiance(setup.medium, setup.lighting, IncidentRadianceSettings{}, parallel);
    cpu += thread_cpu_ms() - c0;
    if (!r.ok()) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(r->q0.data());
  }
  state.counters["cpu_ms"] = benchmark::Counter(cpu, benchmark::Counter::kAvgIterations);
}
void clouds_incident(benchmark::State& state) { run_incident(state, 1); }
BENCHMARK(clouds_incident)->Name("clouds/incident/100x80x60")->Unit(benchmark::kMillisecond)->Iterations(1);
void clouds_incident_serial(benchmark::State& state) { run_incident(state, 0); }
BENCHMARK(clouds_incident_serial)->Name("clouds/incident/100x80x60/serial")->Unit(benchmark::kMillisecond)->Iterations(1);

// clouds/pipeline/100x80x60/480x360: the whole CPU pipeline on the cloudscape for one colour
// channel (green; the medium is grey, so each channel is the same work): the bake (incident
// radiance over the sun and 96 sky bins, assembly, multigrid to 1e-8) and one gather at 480 x 360
// from the scene's first camera keyframe. Counters: each stage's wall time (ms) and the cycles.
void clouds_pipeline(benchmark::State& state) {
  CloudscapeSetup setup;
  if (!cloudscape_setup(state, setup)) return;
  brume::jobs::JobSystem js({.worker_threads = 1});
  double incident = 0.0, assemble = 0.0, solve = 0.0, gather = 0.0, cycles = 0.0;
  for (auto _ : state) {
    auto bake = bake_cloud(setup.medium, setup.lighting, CloudBakeSettings{}, &js);
    if (!bake.ok()) {
      state.SkipWithError(bake.error().message.c_str());
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto img = gather_cloud(setup.medium, setup.lighting, *bake, setup.camera, GatherSettings{}, brume::jobs::ParallelFor(js));
    gather += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    benchmark::DoNotOptimize(img.ok());
    incident += bake->timings.incident_ms;
    assemble += bake->timings.assemble_ms;
    solve += bake->timings.solve_ms;
    cycles = bake->cycles;
  }
  state.counters["incident_ms"] = benchmark::Counter(incident, benchmark::Counter::kAvgIterations);
  state.counters["assemble_ms"] = benchmark::Counter(assemble, benchmark::Counter::kAvgIterations);
  state.counters["solve_ms"] = benchmark::Counter(solve, benchmark::Counter::kAvgIterations);
  state.counters["gather_ms"] = benchmark::Counter(gather, benchmark::Counter::kAvgIterations);
  state.counters["cycles"] = cycles;
}
BENCHMARK(clouds_pipeline)->Name("clouds/pipeline/100x80x60/480x360")->Unit(benchmark::kMillisecond)->Iterations(1);

// clouds/cube_field/100x80x60/stride<N>: the low-density segments' cube field on the cloudscape
// (one channel, one bake before timing, 2 threads): probes every N voxels, 1 x 1 rays per bin,
// SH to band 4. Counters: the probes rendered (those next to thin voxels) of all, and ms per probe.
void run_cube_field(benchmark::State& state, int stride) {
  CloudscapeSetup setup;
  if (!cloudscape_setup(state, setup)) return;
  brume::jobs::JobSystem js({.worker_threads = 1});
  auto bake = bake_cloud(setup.medium, setup.lighting, CloudBakeSettings{}, &js);
  if (!bake.ok()) {
    state.SkipWithError(bake.error().message.c_str());
    return;
  }
  const GatherFields f = gather_fields(setup.medium, setup.lighting, *bake);
  CubeFieldSettings fs;
  fs.probe_stride = stride;
  fs.max_probes = 0;
  double rendered = 0.0, all = 0.0;
  for (auto _ : state) {
    auto field = build_cube_field(f, std::span<const CloudLighting>(&setup.lighting, 1), GatherSettings{}, fs,
                                  brume::jobs::ParallelFor(js));
    if (!field.ok()) {
      state.SkipWithError(field.error().message.c_str());
      return;
    }
    rendered = static_cast<double>(field->probes_rendered);
    all = static_cast<double>(field->probe_count());
    benchmark::DoNotOptimize(field->coefficients.data());
  }
  state.counters["probes_rendered"] = rendered;
  state.counters["probes"] = all;
}
void clouds_cube_field_4(benchmark::State& state) { run_cube_field(state, 4); }
BENCHMARK(clouds_cube_field_4)->Name("clouds/cube_field/100x80x60/stride4")->Unit(benchmark::kMillisecond)->Iterations(1);
void clouds_cube_field_8(benchmark::State& state) { run_cube_field(state, 8); }
BENCHMARK(clouds_cube_field_8)->Name("clouds/cube_field/100x80x60/stride8")->Unit(benchmark::kMillisecond)->Iterations(1);

// clouds/clear_air/25x20x15: one clear-air iteration of the three colour channels on the cloudscape
// coarsened 4 x 4 x 4 (every 4th voxel, 4x the spacing; 2 threads), from the first solves baked
// once before timing. Per benchmark iteration, alternately: each channel iterated on its own (a
// viewing cube per border voxel per channel: iterate_clear_air) and the three together (one cube
// per border voxel for all: iterate_clear_air_channels). Counters: each one's wall ms, their ratio
// per_channel / shared, the border voxels. clouds/clear_air/100x80x60/shared: the full grid, the
// three together only (each channel on its own took over 10 minutes there).
void run_clear_air(benchmark::State& state, std::uint32_t step, bool with_per_channel) {
  CloudscapeSetup setup;
  if (!cloudscape_setup(state, setup)) return;
  const brume::scene::SceneData scene = brume::scene::build_cloudscape(1);
  const CloudMedium& fine = setup.medium;
  CloudMedium m = fine;
  m.size = {fine.size[0] / step, fine.size[1] / step, fine.size[2] / step};
  m.spacing_m = fine.spacing_m * static_cast<double>(step);
  m.extinction.assign(m.voxel_count(), 0.0f);
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x) m.extinction[m.index(x, y, z)] = fine.extinction[fine.index(step * x, step * y, step * z)];
  const brume::scene::Node* sun = nullptr;
  for (const auto& n : scene.nodes)
    if (n.light >= 0 && !sun) sun = &n;
  const auto* light = std::get_if<brume::scene::DirectionalLight>(&scene.lights[static_cast<std::size_t>(sun->light)].value);
  const glm::dvec3 travel = glm::normalize(glm::dvec3(sun->local.rotation * glm::vec3(0.0f, 0.0f, -1.0f)));
  std::array<CloudLighting, 3> l{};
  for (std::size_t c = 0; c < 3; ++c) {
    auto lc = lighting_channel(*light, travel, *scene.sky, static_cast<int>(c));
    if (!lc.ok()) {
      state.SkipWithError(lc.error().message.c_str());
      return;
    }
    l[c] = *lc;
  }
  CloudBakeSettings s;
  s.clear_air_iterations = 1;
  auto incident = compute_incident_radiance_channels(transport_medium(m, s), l, s.incident, {});
  if (!incident.ok()) {
    state.SkipWithError(incident.error().message.c_str());
    return;
  }
  std::vector<IncidentRadiance> direct = *incident;
  std::vector<CloudBake> first;
  for (std::size_t c = 0; c < 3; ++c) {
    auto b = bake_cloud_from_incident(m, (*incident)[c], s, nullptr);
    if (!b.ok()) {
      state.SkipWithError(b.error().message.c_str());
      return;
    }
    first.push_back(std::move(*b));
  }
  brume::jobs::JobSystem js({.worker_threads = 1});
  double per_channel = 0.0, shared = 0.0;
  std::size_t border = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t c = 0; with_per_channel && c < 3; ++c) {
      auto b = iterate_clear_air(m, l[c], direct[c], first[c], s, &js);
      benchmark::DoNotOptimize(b.ok());
    }
    const auto t1 = std::chrono::steady_clock::now();
    auto joint = iterate_clear_air_channels(m, l, direct, first, s, &js);
    const auto t2 = std::chrono::steady_clock::now();
    if (!joint.ok()) {
      state.SkipWithError(joint.error().message.c_str());
      return;
    }
    border = (*joint)[0].border_voxels;
    per_channel += std::chrono::duration<double, std::milli>(t1 - t0).count();
    shared += std::chrono::duration<double, std::milli>(t2 - t1).count();
  }
  if (with_per_channel) state.counters["per_channel_ms"] = benchmark::Counter(per_channel, benchmark::Counter::kAvgIterations);
  state.counters["shared_ms"] = benchmark::Counter(shared, benchmark::Counter::kAvgIterations);
  if (with_per_channel) state.counters["ratio"] = shared > 0.0 ? per_channel / shared : 0.0;
  state.counters["border_voxels"] = static_cast<double>(border);
}
void clouds_clear_air_coarse(benchmark::State& state) { run_clear_air(state, 4, true); }
BENCHMARK(clouds_clear_air_coarse)->Name("clouds/clear_air/25x20x15")->Unit(benchmark::kMillisecond)->Iterations(3);
void clouds_clear_air_full(benchmark::State& state) { run_clear_air(state, 1, false); }
BENCHMARK(clouds_clear_air_full)->Name("clouds/clear_air/100x80x60/shared")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

// brume-clouds-mc: the clouds' Monte Carlo ground truth and the pipeline's comparison against it.
//
//   brume-clouds-mc trace --size small|tiny --spp N [--seed S] [--threads N] --out FILE.json
//     path-traces ground_truth_scene.hpp's scene (all orders, sun + sky) into FILE.json; --light sun
//     or sky keeps only that light (the other set to 0), which compare then reads from the file
//   brume-clouds-mc compare --mc FILE.json [--threads N] [--png FILE.png] [--empty-optical-depth X]
//     runs the pipeline (bake + gather) on the same scene and prints, per stage, its error
//     against the ground truth as one JSON line; --png writes MC / pipeline panels side by side;
//     --empty-optical-depth sets the bake's clear-air threshold, --marshak-a the boundary's A,
//     --clear-air N the clear-air iterations (0, 1, 2), --delta-eddington 0|1 the forward-peak
//     scaling (defaults CloudBakeSettings'); --dump writes the pipeline's images (single, single +
//     diffusion, view transmittance, per pixel) and the cloud-pixel mask as JSON for inspection;
//     --border 1 adds the border correction (the gather's low-density segments) as a stage
// The multiple scattering alone (pipeline: the diffusion's in-scattering, single + diffusion minus
// single; MC: its orders >= 2) is compared too, over all cloud pixels, over the thin ones (view
// transmittance >= 0.05: edges) and the opaque ones, to say where the diffusion loses light.
// Exit 0 done, 1 bad input or failure (the message names it), 2 bad arguments.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/cloud_path_tracer.hpp"
#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "ground_truth_scene.hpp"

namespace {

using namespace brume::clouds;

constexpr const char* kUsage =
    "usage: brume-clouds-mc trace --size small|tiny --spp N [--seed S] [--threads N] [--light all|sun|sky] --out FILE.json\n"
    "       brume-clouds-mc compare --mc FILE.json [--threads N] [--png FILE.png] [--empty-optical-depth X] [--marshak-a A] [--clear-air N] [--delta-eddington 0|1] [--border 0|1] [--dump FILE.json]\n";

struct Args {
  std::string command, size = "small", out, mc, png, dump, light = "all";
  std::uint32_t spp = 0, threads = 2;
  std::uint64_t seed = 1;
  double empty_optical_depth = CloudBakeSettings{}.empty_optical_depth;
  double marshak_A = CloudBakeSettings{}.marshak_A;
  std::uint32_t clear_air = CloudBakeSettings{}.clear_air_iterations;
  bool delta_eddington = CloudBakeSettings{}.delta_eddington;
  bool border = false;
};

bool parse_number(std::string_view s, std::uint64_t& v) {
  if (s.empty()) return false;
  v = 0;
  for (const char c : s) {
    if (c < '0' || c > '9' || v > (~0ull - 9) / 10) return false;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  return true;
}

bool parse_real(std::string_view s, double& v) {
  const std::string text(s);
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x) || x < 0.0) return false;
  v = x;
  return true;
}

bool parse_args(const std::vector<std::string_view>& a, Args& out) {
  if (a.empty() || (a[0] != "trace" && a[0] != "compare")) return false;
  out.command = a[0];
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (i + 1 >= a.size()) return false;
    const std::string_view k = a[i], v = a[++i];
    std::uint64_t n = 0;
    if (k == "--size") out.size = v;
    else if (k == "--out") out.out = v;
    else if (k == "--mc") out.mc = v;
    else if (k == "--png") out.png = v;
    else if (k == "--dump") out.dump = v;
    else if (k == "--light" && (v == "all" || v == "sun" || v == "sky")) out.light = v;
    else if (k == "--seed" && parse_number(v, n)) out.seed = n;
    else if (k == "--empty-optical-depth" && parse_real(v, out.empty_optical_depth)) {}
    else if (k == "--marshak-a" && parse_real(v, out.marshak_A)) {}
    else if (k == "--clear-air" && parse_number(v, n) && n <= 2) out.clear_air = static_cast<std::uint32_t>(n);
    else if (k == "--delta-eddington" && parse_number(v, n) && n <= 1) out.delta_eddington = n == 1;
    else if (k == "--border" && parse_number(v, n) && n <= 1) out.border = n == 1;
    else if (k == "--spp" && parse_number(v, n) && n >= 1 && n <= (1u << 20)) out.spp = static_cast<std::uint32_t>(n);
    else if (k == "--threads" && parse_number(v, n) && n >= 1 && n <= 64) out.threads = static_cast<std::uint32_t>(n);
    else return false;
  }
  if (out.command == "trace") return out.spp > 0 && !out.out.empty();
  return !out.mc.empty();
}

constexpr std::uint32_t kSuper = 4;

// Box-averages a gather at kSuper x kSuper rays per pixel down to the camera's pixels.
CloudImage downsample(const CloudImage& fine, const CloudCamera& camera) {
  CloudImage out;
  out.width = camera.width;
  out.height = camera.height;
  out.radiance.assign(static_cast<std::size_t>(out.width) * out.height, 0.0f);
  out.transmittance.assign(out.radiance.size(), 0.0f);
  const float w = 1.0f / static_cast<float>(kSuper * kSuper);
  for (std::uint32_t y = 0; y < fine.height; ++y)
    for (std::uint32_t x = 0; x < fine.width; ++x) {
      const std::size_t f = static_cast<std::size_t>(y) * fine.width + x;
      const std::size_t c = static_cast<std::size_t>(y / kSuper) * out.width + x / kSuper;
      out.radiance[c] += w * fine.radiance[f];
      out.transmittance[c] += w * fine.transmittance[f];
    }
  return out;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Keeps only the named light of the scene ("all": both).
void keep_light(const std::string& light, CloudLighting& l) {
  if (light == "sun") l.sky_zenith = l.sky_horizon = 0.0;
  if (light == "sky") l.sun_irradiance = 0.0;
}

int trace(const Args& a) {
  ground_truth::Scene scene;
  if (!ground_truth::make_scene(a.size, scene)) {
    std::cerr << "brume-clouds-mc: --size: " << a.size << " (must be small or tiny)\n";
    return 2;
  }
  keep_light(a.light, scene.lighting);
  brume::jobs::JobSystem js({.worker_threads = a.threads - 1});
  PathTracerSettings s;
  s.samples_per_pixel = a.spp;
  s.seed = a.seed;
  const auto t0 = std::chrono::steady_clock::now();
  auto img = path_trace_cloud(scene.medium, scene.lighting, scene.camera, s, brume::jobs::ParallelFor(js));
  if (!img.ok()) {
    std::cerr << "brume-clouds-mc: " << img.error().message << "\n";
    return 1;
  }
  const double secs = seconds_since(t0);
  nlohmann::json j;
  j["tool"] = "brume-clouds-mc trace";
  j["size"] = a.size;
  j["light"] = a.light;
  j["samples_per_pixel"] = a.spp;
  j["seed"] = a.seed;
  j["width"] = img->width;
  j["height"] = img->height;
  j["seconds"] = secs;
  j["threads"] = a.threads;
  j["background"] = img->background;
  j["single"] = img->single;
  j["multiple"] = img->multiple;
  j["variance"] = img->variance;
  std::ofstream f(a.out);
  f << j.dump() << "\n";
  if (!f) {
    std::cerr << "brume-clouds-mc: " << a.out << ": cannot write\n";
    return 1;
  }
  std::printf("{\"out\": \"%s\", \"pixels\": %zu, \"spp\": %u, \"seconds\": %.2f}\n", a.out.c_str(), img->background.size(),
              a.spp, secs);
  return 0;
}

struct StageError {
  double rms = 0.0;     // relative RMS over cloud pixels: sqrt(sum (p - r)^2 / sum r^2)
  double bias = 0.0;    // sum p / sum r - 1 over cloud pixels
  double max_abs = 0.0; // largest |p - r| relative to the largest reference value
};

StageError compare_stage(const std::vector<float>& pipeline, const std::vector<double>& ref, const std::vector<bool>& cloud) {
  double se = 0.0, sr = 0.0, sp = 0.0, s1 = 0.0, peak = 0.0, worst = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (!cloud[i]) continue;
    const double d = pipeline[i] - ref[i];
    se += d * d;
    sr += ref[i] * ref[i];
    sp += pipeline[i];
    s1 += ref[i];
    peak = std::max(peak, ref[i]);
    worst = std::max(worst, std::abs(d));
  }
  return {std::sqrt(se / sr), sp / s1 - 1.0, worst / peak};
}

// Reinhard on a fixed exposure, then sRGB: the same curve for every panel.
std::uint8_t tone(double L, double exposure) {
  const double x = L * exposure;
  const double v = x / (1.0 + x);
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::clamp(s * 255.0 + 0.5, 0.0, 255.0));
}

int compare(const Args& a) {
  std::ifstream f(a.mc);
  if (!f) {
    std::cerr << "brume-clouds-mc: " << a.mc << ": cannot read\n";
    return 1;
  }
  nlohmann::json j = nlohmann::json::parse(f, nullptr, false);
  if (j.is_discarded() || !j.contains("size") || !j["size"].is_string()) {
    std::cerr << "brume-clouds-mc: " << a.mc << ": size: missing (not a brume-clouds-mc trace output)\n";
    return 1;
  }
  ground_truth::Scene scene;
  if (!ground_truth::make_scene(j["size"].get<std::string>(), scene)) {
    std::cerr << "brume-clouds-mc: " << a.mc << ": size: " << j["size"] << " (must be small or tiny)\n";
    return 1;
  }
  const std::string light = j.value("light", std::string("all"));
  if (light != "all" && light != "sun" && light != "sky") {
    std::cerr << "brume-clouds-mc: " << a.mc << ": light: " << light << " (must be all, sun or sky)\n";
    return 1;
  }
  keep_light(light, scene.lighting);
  const std::size_t np = static_cast<std::size_t>(scene.camera.width) * scene.camera.height;
  for (const char* field : {"background", "single", "multiple", "variance"}) {
    if (!j.contains(field) || !j[field].is_array() || j[field].size() != np) {
      std::cerr << "brume-clouds-mc: " << a.mc << ": " << field << ": must be an array of " << np << " numbers\n";
      return 1;
    }
  }
  const auto bg = j["background"].get<std::vector<double>>(), ss = j["single"].get<std::vector<double>>();
  const auto ms = j["multiple"].get<std::vector<double>>(), var = j["variance"].get<std::vector<double>>();
  const double spp = j.value("samples_per_pixel", 1.0);

  brume::jobs::JobSystem js({.worker_threads = a.threads - 1});
  const brume::jobs::ParallelFor pf(js);
  const auto t0 = std::chrono::steady_clock::now();
  CloudBakeSettings bake_settings;
  bake_settings.empty_optical_depth = a.empty_optical_depth;
  bake_settings.marshak_A = a.marshak_A;
  bake_settings.clear_air_iterations = a.clear_air;
  bake_settings.delta_eddington = a.delta_eddington;
  bake_settings.solver.solve.max_iterations = 400;  // a threshold of 0 keeps the thin fringe: slower cycles
  auto bake = bake_cloud(scene.medium, scene.lighting, bake_settings, &js);
  if (!bake.ok()) {
    std::cerr << "brume-clouds-mc: bake: " << bake.error().message << "\n";
    return 1;
  }
  const double bake_s = seconds_since(t0);
  // The Monte Carlo image is each pixel's mean (jittered rays), so the pipeline is gathered at
  // 4 x 4 rays per pixel and averaged the same way.
  CloudCamera fine = scene.camera;
  fine.width *= kSuper;
  fine.height *= kSuper;
  GatherSettings single;
  single.diffusion = false;
  GatherSettings moment;
  moment.diffusion_first_moment = true;
  const auto t1 = std::chrono::steady_clock::now();
  auto g_ss = gather_cloud(scene.medium, scene.lighting, *bake, fine, single, pf);
  auto g_full = gather_cloud(scene.medium, scene.lighting, *bake, fine, GatherSettings{}, pf);
  auto g_moment = gather_cloud(scene.medium, scene.lighting, *bake, fine, moment, pf);
  // The border correction: the gather's low-density segments (thin voxels' Poisson-weighted
  // i-fold phase convolutions of a viewing cube) on top of single scattering + diffusion.
  // Off unless asked (--border 1): its viewing cubes take minutes at 4 x 4 rays per pixel.
  GatherSettings border;
  border.low_density = true;
  if (!a.border) {
    border = single;  // a cheap placeholder; its error is not printed
    border.single_scattering = false;
  }
  const auto t2 = std::chrono::steady_clock::now();
  auto g_border = gather_cloud(scene.medium, scene.lighting, *bake, fine, border, pf);
  const double border_s = seconds_since(t2);
  if (!g_border.ok()) {
    std::cerr << "brume-clouds-mc: gather (low density): " << g_border.error().message << "\n";
    return 1;
  }
  if (!g_ss.ok() || !g_full.ok() || !g_moment.ok()) {
    std::cerr << "brume-clouds-mc: gather: " << (g_ss.ok() ? g_full.error() : g_ss.error()).message << "\n";
    return 1;
  }
  const CloudImage ss_img = downsample(*g_ss, scene.camera), full_img = downsample(*g_full, scene.camera);
  const CloudImage moment_img = downsample(*g_moment, scene.camera);
  const double gather_s = (seconds_since(t1) - border_s) / (3.0 * kSuper * kSuper);  // per frame at the camera's size
  const CloudImage border_img = downsample(*g_border, scene.camera);

  // Cloud pixels: where the view ray loses more than 1% to the cloud.
  std::vector<bool> cloud(np);
  std::vector<double> ref_ss(np), ref_all(np);
  double noise = 0.0, sum_all = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < np; ++i) {
    cloud[i] = full_img.transmittance[i] < 0.99f;
    ref_ss[i] = bg[i] + ss[i];
    ref_all[i] = bg[i] + ss[i] + ms[i];
    if (cloud[i]) {
      noise += var[i] / spp;
      sum_all += ref_all[i] * ref_all[i];
      ++count;
    }
  }
  const StageError e_ss = compare_stage(ss_img.radiance, ref_ss, cloud);
  const StageError e_full = compare_stage(full_img.radiance, ref_all, cloud);
  const StageError e_ss_vs_all = compare_stage(ss_img.radiance, ref_all, cloud);
  const StageError e_moment = compare_stage(moment_img.radiance, ref_all, cloud);
  const StageError e_border = compare_stage(border_img.radiance, ref_all, cloud);
  char border_row[160] = "null";
  if (a.border)
    std::snprintf(border_row, sizeof border_row, "{\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f}", e_border.rms, e_border.bias,
                  e_border.max_abs);
  std::vector<float> pipe_ms(np);
  std::vector<double> ref_ms(np);
  std::vector<bool> edge(np), core(np);
  for (std::size_t i = 0; i < np; ++i) {
    pipe_ms[i] = full_img.radiance[i] - ss_img.radiance[i];
    ref_ms[i] = ms[i];
    edge[i] = cloud[i] && full_img.transmittance[i] >= 0.05f;
    core[i] = cloud[i] && !edge[i];
  }
  const StageError e_ms = compare_stage(pipe_ms, ref_ms, cloud);
  const StageError e_ms_edge = compare_stage(pipe_ms, ref_ms, edge);
  const StageError e_ms_core = compare_stage(pipe_ms, ref_ms, core);
  const auto edge_count = static_cast<std::size_t>(std::count(edge.begin(), edge.end(), true));
  std::printf(
      "{\"mc\": \"%s\", \"empty_optical_depth\": %g, \"cloud_pixels\": %zu, \"mc_relative_noise\": %.4f, \"bake_seconds\": %.3f, \"gather_seconds\": %.3f, "
      "\"diffusion_cycles\": %u,\n \"single_scattering_vs_mc_single\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f},\n"
      " \"single_scattering_vs_mc_all\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f},\n"
      " \"single_plus_diffusion_vs_mc_all\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f},\n"
      " \"single_plus_diffusion_with_first_moment_vs_mc_all\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f},\n"
      " \"single_plus_diffusion_plus_border_vs_mc_all\": %s, \"border_gather_seconds\": %.3f,\n"
      " \"marshak_A\": %g, \"delta_eddington\": %d, \"clear_air_iterations\": %u, \"clear_air_seconds\": %.3f, \"edge_pixels\": %zu,\n"
      " \"diffusion_vs_mc_multiple\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f},\n"
      " \"diffusion_vs_mc_multiple_edge\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f},\n"
      " \"diffusion_vs_mc_multiple_core\": {\"rms\": %.4f, \"bias\": %.4f, \"max\": %.4f}}\n",
      a.mc.c_str(), a.empty_optical_depth, count, std::sqrt(noise / sum_all), bake_s, gather_s, bake->cycles, e_ss.rms, e_ss.bias, e_ss.max_abs,
      e_ss_vs_all.rms, e_ss_vs_all.bias, e_ss_vs_all.max_abs, e_full.rms, e_full.bias, e_full.max_abs, e_moment.rms, e_moment.bias, e_moment.max_abs,
      border_row, a.border ? border_s / (kSuper * kSuper) : 0.0,
      a.marshak_A, a.delta_eddington ? 1 : 0, a.clear_air, bake->timings.clear_air_ms * 1e-3, edge_count, e_ms.rms, e_ms.bias, e_ms.max_abs, e_ms_edge.rms, e_ms_edge.bias, e_ms_edge.max_abs, e_ms_core.rms,
      e_ms_core.bias, e_ms_core.max_abs);

  if (!a.dump.empty()) {
    nlohmann::json d;
    d["width"] = scene.camera.width;
    d["height"] = scene.camera.height;
    d["single"] = ss_img.radiance;
    d["single_plus_diffusion"] = full_img.radiance;
    d["transmittance"] = full_img.transmittance;
    std::vector<int> mask(np);
    for (std::size_t i = 0; i < np; ++i) mask[i] = cloud[i] ? 1 : 0;
    d["cloud"] = mask;
    std::ofstream o(a.dump);
    o << d.dump() << "\n";
    if (!o) {
      std::cerr << "brume-clouds-mc: " << a.dump << ": cannot write\n";
      return 1;
    }
  }
  if (!a.png.empty()) {
    // Panels, left to right: MC all orders, pipeline single + diffusion, MC single, pipeline single.
    const int w = static_cast<int>(scene.camera.width), h = static_cast<int>(scene.camera.height), scale = 2;
    const int label = 12;
    brume::figure_kit::Canvas canvas(4 * w * scale + 3 * 4, h * scale + label, {40, 40, 40, 255});
    double peak = 0.0;
    for (std::size_t i = 0; i < np; ++i) peak = std::max(peak, ref_all[i]);
    const double exposure = 2.0 / peak;
    const std::vector<double> pss(ss_img.radiance.begin(), ss_img.radiance.end());
    const std::vector<double> pfull(full_img.radiance.begin(), full_img.radiance.end());
    const std::vector<double>* panels[4] = {&ref_all, &pfull, &ref_ss, &pss};
    const char* names[4] = {"mc all orders", "single+diffusion", "mc single", "single only"};
    for (int p = 0; p < 4; ++p) {
      const int x0 = p * (w * scale + 4);
      canvas.draw_text(x0 + 2, 2, names[p], {230, 230, 230, 255});
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const std::uint8_t v = tone((*panels[p])[static_cast<std::size_t>(y * w + x)], exposure);
          canvas.fill_rect(x0 + x * scale, label + y * scale, x0 + (x + 1) * scale, label + (y + 1) * scale, {v, v, v, 255});
        }
    }
    if (auto s = canvas.write_png(a.png); !s.ok()) {
      std::cerr << "brume-clouds-mc: " << s.error().message << "\n";
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  Args a;
  if (!parse_args(args, a)) {
    std::cerr << kUsage;
    return 2;
  }
  return a.command == "trace" ? trace(a) : compare(a);
}

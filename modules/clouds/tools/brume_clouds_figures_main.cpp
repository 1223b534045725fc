// brume-clouds-figures: the pipeline's pictures of the cloudscape scene into a directory.
//
//   brume-clouds-figures --out DIR [--threads N] [--width W --height H]
// writes DIR/cloudscape_stages.png: the cloudscape (scene::build_cloudscape(1): its CloudVolume,
// DensityGrid, sun and Sky, from its first camera keyframe on the ground) in three panels,
// single scattering only | diffusion only | both, one bake per RGB channel (one incident-radiance
// walk shared by the three); prints the bake's stage times and the gather's as one JSON line.
//   brume-clouds-figures --out DIR --sequence [--clear-air] [--threads N] [--width W --height H]
// writes instead DIR/paper_sequence.png, the paper's sequence of Figs. 4-8 on the same view:
// single scattering only | diffusion only | single + diffusion + border correction (the gather's
// low-density segments) | with --clear-air, the same after one clear-air iteration of the bake
// (its viewing cubes at every border voxel of the 100 x 80 x 60 cloud ran over 10 minutes per
// channel on the loaded 2-core machine, so it is not in the default sequence); and DIR/sunset.png:
// the sun lowered to 4 degrees above the horizon on the same azimuth, its irradiance reddened by
// the air mass there (stated below), single + diffusion + border.
//   brume-clouds-figures --out DIR --pictures [--coarsen N] [--threads N] [--width W --height H]
// writes DIR/sunset.png (as above, single + diffusion, no border correction) and DIR/ground_fog.png:
// the scene's own sun through a ground fog layer (stated below) in front of the cloud, its airlight
// in closed form with the sun unshadowed (no god rays). The cloud on a grid N times coarser per
// axis over the same box and noise (default 2: 50 x 40 x 30). Exit 0 done, 1 failure (named),
// 2 bad arguments.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "brume/clouds/cloud_bake.hpp"
#include "brume/clouds/cloud_camera.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/scene_data.hpp"

namespace {

using namespace brume;
using namespace brume::clouds;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Reinhard on a fixed exposure, then sRGB.
std::uint8_t tone(double L, double exposure) {
  const double x = std::max(0.0, L) * exposure;
  const double v = x / (1.0 + x);
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::clamp(s * 255.0 + 0.5, 0.0, 255.0));
}

bool parse_u32(std::string_view s, std::uint32_t lo, std::uint32_t hi, std::uint32_t& v) {
  if (s.empty() || s.size() > 6) return false;
  std::uint32_t n = 0;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
    n = n * 10 + static_cast<std::uint32_t>(c - '0');
  }
  if (n < lo || n > hi) return false;
  v = n;
  return true;
}

using Rgb = std::array<CloudImage, 3>;

// The three channels' bakes: one shared incident walk, or (clear air on) bake_cloud per channel,
// which the clear-air iteration needs.
Result<std::array<CloudBake, 3>> bake_rgb(const CloudMedium& m, const std::vector<CloudLighting>& ch, const CloudBakeSettings& s,
                                          jobs::JobSystem& js) {
  std::array<CloudBake, 3> out;
  if (s.clear_air_iterations > 0) {
    for (std::size_t c = 0; c < 3; ++c) {
      auto b = bake_cloud(m, ch[c], s, &js);
      if (!b.ok()) return b.error();
      out[c] = std::move(*b);
    }
    return out;
  }
  auto incident = compute_incident_radiance_channels(m, ch, s.incident, jobs::ParallelFor(js));
  if (!incident.ok()) return incident.error();
  for (std::size_t c = 0; c < 3; ++c) {
    auto b = bake_cloud_from_incident(m, std::move((*incident)[c]), s, &js);
    if (!b.ok()) return b.error();
    out[c] = std::move(*b);
  }
  return out;
}

Result<Rgb> gather_rgb(const CloudMedium& m, const std::vector<CloudLighting>& ch, const std::array<CloudBake, 3>& bakes,
                       const CloudCamera& camera, const GatherSettings& g, jobs::JobSystem& js) {
  Rgb out;
  for (std::size_t c = 0; c < 3; ++c) {
    auto img = gather_cloud(m, ch[c], bakes[c], camera, g, jobs::ParallelFor(js));
    if (!img.ok()) return img.error();
    out[c] = std::move(*img);
  }
  return out;
}

// Panels side by side, one exposure: 1.5 over the 90th percentile of the last panel.
Status write_panels(const std::string& path, const std::vector<const char*>& names, const std::vector<Rgb>& panels, int w, int h) {
  const int label = 12, gap = 4, n = static_cast<int>(panels.size());
  figure_kit::Canvas canvas(n * w + (n - 1) * gap, h + label, {40, 40, 40, 255});
  std::vector<float> all;
  for (const CloudImage& img : panels.back()) all.insert(all.end(), img.radiance.begin(), img.radiance.end());
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(all.size() * 9 / 10), all.end());
  const double exposure = 1.5 / std::max(1e-9, static_cast<double>(all[all.size() * 9 / 10]));
  for (int p = 0; p < n; ++p) {
    const int x0 = p * (w + gap);
    canvas.draw_text(x0 + 2, 2, names[static_cast<std::size_t>(p)], {230, 230, 230, 255});
    const Rgb& rgb = panels[static_cast<std::size_t>(p)];
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * w + x);
        canvas.fill_rect(x0 + x, label + y, x0 + x + 1, label + y + 1,
                         {tone(rgb[0].radiance[i], exposure), tone(rgb[1].radiance[i], exposure), tone(rgb[2].radiance[i], exposure), 255});
      }
  }
  return canvas.write_png(path);
}

// The sunset's sun: 4 degrees up on the same azimuth. Its irradiance is reddened by Rayleigh
// extinction through the extra air mass, e^{-(M - 1) tau_R}, M = 12.3 at 4 degrees (Kasten and
// Young's air mass), tau_R = 0.042, 0.099, 0.224 at 680, 550, 450 nm (0.0088 lambda^-4.05, lambda
// in micrometres): factors 0.63, 0.33, 0.080. The sky stays the scene's own (not a sunset sky).
std::pair<scene::DirectionalLight, glm::dvec3> sunset_sun(const scene::DirectionalLight& light, const glm::dvec3& sun_travel) {
  const glm::dvec3 flat = glm::normalize(glm::dvec3(sun_travel.x, 0.0, sun_travel.z));
  const double e = 4.0 * 3.14159265358979323846 / 180.0;
  const glm::dvec3 low = glm::normalize(flat * std::cos(e) + glm::dvec3(0.0, -std::sin(e), 0.0));
  const double M = 12.3, tau[3] = {0.042, 0.099, 0.224};
  scene::DirectionalLight red = light;
  for (int c = 0; c < 3; ++c) red.irradiance_w_per_m2[c] = static_cast<float>(light.irradiance_w_per_m2[c] * std::exp(-(M - 1.0) * tau[c]));
  return {red, low};
}

Result<std::vector<CloudLighting>> channels_of(const scene::DirectionalLight& l, const glm::dvec3& travel, const scene::Sky& sky) {
  std::vector<CloudLighting> ch;
  for (int c = 0; c < 3; ++c) {
    auto lc = lighting_channel(l, travel, sky, c);
    if (!lc.ok()) return lc.error();
    ch.push_back(*lc);
  }
  return ch;
}

// The ground fog: a homogeneous layer from the ground to kFogTopM (below the cloud base at
// 1000 m; the camera stands in it at 300 m), extinction kFogKappa (a 6.5 km visibility: 3.9 / 6000 m),
// albedo kFogAlbedo, HG g = kFogG. Per view ray from height y0 in direction w the fog path is
// l = (kFogTop - y0) / w.y upwards (the ray leaves the fog before it reaches the cloud), or the
// distance to the ground downwards. The sun (irradiance E, travelling along s, elevation e) reaches
// height y through (kFogTop - y) / sin e of fog, unshadowed, so the airlight has the closed form
//   L_a = kappa a p(theta) E e^{-kappa (H - y0) / sin e} (1 - e^{-kappa l beta}) / (kappa beta),
//   beta = 1 - w.y / sin e,
// and the pixel is L_a + e^{-kappa l} L_behind, L_behind the gathered cloud over the sky, or the
// ground: Lambertian (the scene's albedo) under the sun through the fog, E sin e e^{-kappa H / sin e} / pi
// (no cloud shadow, no sky light on the ground, no sky light scattered by the fog).
constexpr double kFogTopM = 600.0, kFogKappa = 6.5e-4, kFogAlbedo = 0.95, kFogG = 0.75;
constexpr double kGroundAlbedo[3] = {0.20, 0.24, 0.16};

Rgb with_ground_fog(const Rgb& cloud, const CloudCamera& camera, const std::vector<CloudLighting>& ch) {
  Rgb out = cloud;
  const glm::dvec3 to_sun = -ch[0].sun_travel;
  const double sin_e = std::max(1e-3, to_sun.y);
  const double g = kFogG;
  for (std::uint32_t y = 0; y < camera.height; ++y)
    for (std::uint32_t x = 0; x < camera.width; ++x) {
      const glm::dvec3 w = pixel_direction(camera, x, y);
      const double y0 = camera.position_m.y;
      const bool up = w.y > 0.0;
      const double l = up ? std::max(0.0, kFogTopM - y0) / w.y : y0 / std::max(1e-6, -w.y);
      const double cos_t = glm::dot(w, to_sun);
      const double p = (1.0 - g * g) / (4.0 * 3.14159265358979323846 * std::pow(1.0 + g * g - 2.0 * g * cos_t, 1.5));
      const double beta = 1.0 - w.y / sin_e;
      const double path = std::abs(beta) < 1e-9 ? l : (1.0 - std::exp(-kFogKappa * l * beta)) / (kFogKappa * beta);
      const double sun_in = std::exp(-kFogKappa * (kFogTopM - y0) / sin_e);
      const double T = std::exp(-kFogKappa * l);
      const std::size_t i = static_cast<std::size_t>(y) * camera.width + x;
      for (std::size_t c = 0; c < 3; ++c) {
        const double E = ch[c].sun_irradiance;
        const double La = kFogKappa * kFogAlbedo * p * E * sun_in * path;
        const double behind = up ? static_cast<double>(cloud[c].radiance[i])
                                 : kGroundAlbedo[c] * E * sin_e * std::exp(-kFogKappa * kFogTopM / sin_e) / 3.14159265358979323846;
        out[c].radiance[i] = static_cast<float>(La + T * behind);
      }
    }
  return out;
}

// The sunset and the ground fog on the medium given (coarsened by the caller).
int render_pictures(const std::string& out, const CloudMedium& m, const scene::DirectionalLight& light, const glm::dvec3& sun_travel,
                    const scene::Sky& sky, const CloudCamera& camera, jobs::JobSystem& js) {
  const auto fail = [](std::string_view what, const Error& e) {
    std::cerr << "brume-clouds-figures: " << what << ": " << e.message << "\n";
    return 1;
  };
  const int w = static_cast<int>(camera.width), h = static_cast<int>(camera.height);
  const auto [red, low] = sunset_sun(light, sun_travel);
  const auto t0 = std::chrono::steady_clock::now();
  auto ch_low = channels_of(red, low, sky);
  if (!ch_low.ok()) return fail("sunset lighting", ch_low.error());
  auto sunset = bake_rgb(m, *ch_low, CloudBakeSettings{}, js);
  if (!sunset.ok()) return fail("sunset bake", sunset.error());
  auto sunset_img = gather_rgb(m, *ch_low, *sunset, camera, GatherSettings{}, js);
  if (!sunset_img.ok()) return fail("sunset gather", sunset_img.error());
  const double sunset_s = seconds_since(t0);
  const std::string sun_path = out + "/sunset.png";
  if (auto st = write_panels(sun_path, {"sunset: sun 4 deg up, reddened"}, {std::move(*sunset_img)}, w, h); !st.ok())
    return fail("png", st.error());

  const auto t1 = std::chrono::steady_clock::now();
  auto ch = channels_of(light, sun_travel, sky);
  if (!ch.ok()) return fail("lighting", ch.error());
  auto plain = bake_rgb(m, *ch, CloudBakeSettings{}, js);
  if (!plain.ok()) return fail("bake", plain.error());
  auto img = gather_rgb(m, *ch, *plain, camera, GatherSettings{}, js);
  if (!img.ok()) return fail("gather", img.error());
  const Rgb fogged = with_ground_fog(*img, camera, *ch);
  const double fog_s = seconds_since(t1);
  const std::string fog_path = out + "/ground_fog.png";
  if (auto st = write_panels(fog_path, {"clear air", "ground fog, airlight"}, {std::move(*img), fogged}, w, h); !st.ok())
    return fail("png", st.error());
  std::printf("{\"pngs\": [\"%s\", \"%s\"], \"voxels\": [%u, %u, %u], \"pixels\": [%u, %u], \"sunset_s\": %.2f, \"fog_s\": %.2f}\n",
              sun_path.c_str(), fog_path.c_str(), m.size[0], m.size[1], m.size[2], camera.width, camera.height, sunset_s, fog_s);
  return 0;
}

// The paper's sequence and the sunset (the header says what each panel is).
int render_sequence(const std::string& out, const CloudMedium& m, const scene::DirectionalLight& light, const glm::dvec3& sun_travel,
                    const scene::Sky& sky, const CloudCamera& camera, bool with_clear_air, jobs::JobSystem& js) {
  const auto fail = [](std::string_view what, const Error& e) {
    std::cerr << "brume-clouds-figures: " << what << ": " << e.message << "\n";
    return 1;
  };
  const auto t0 = std::chrono::steady_clock::now();
  auto ch = channels_of(light, sun_travel, sky);
  if (!ch.ok()) return fail("lighting", ch.error());
  auto plain = bake_rgb(m, *ch, CloudBakeSettings{}, js);
  if (!plain.ok()) return fail("bake", plain.error());
  const double bake_s = seconds_since(t0);
  CloudBakeSettings clear;
  clear.clear_air_iterations = 1;
  const auto t1 = std::chrono::steady_clock::now();
  Result<std::array<CloudBake, 3>> cleared = std::array<CloudBake, 3>{};
  if (with_clear_air) cleared = bake_rgb(m, *ch, clear, js);
  if (!cleared.ok()) return fail("bake with one clear-air iteration", cleared.error());
  const double clear_s = seconds_since(t1);
  GatherSettings single, diffusion, border;
  single.diffusion = false;
  diffusion.single_scattering = false;
  border.low_density = true;
  const auto t2 = std::chrono::steady_clock::now();
  std::vector<Rgb> panels;
  for (const GatherSettings* g : {&single, &diffusion, &border}) {
    auto img = gather_rgb(m, *ch, *plain, camera, *g, js);
    if (!img.ok()) return fail("gather", img.error());
    panels.push_back(std::move(*img));
  }
  if (with_clear_air) {
    auto last = gather_rgb(m, *ch, *cleared, camera, border, js);
    if (!last.ok()) return fail("gather", last.error());
    panels.push_back(std::move(*last));
  }
  const double gather_s = seconds_since(t2);
  const int w = static_cast<int>(camera.width), h = static_cast<int>(camera.height);
  const std::string seq = out + "/paper_sequence.png";
  std::vector<const char*> names = {"single only", "diffusion only", "+ border"};
  if (with_clear_air) names.push_back("+ 1 clear-air");
  if (auto st = write_panels(seq, names, panels, w, h); !st.ok())
    return fail("png", st.error());

  // The sunset (sunset_sun states its colour).
  const auto [red, low] = sunset_sun(light, sun_travel);
  auto ch_low = channels_of(red, low, sky);
  if (!ch_low.ok()) return fail("sunset lighting", ch_low.error());
  const auto t3 = std::chrono::steady_clock::now();
  auto sunset = bake_rgb(m, *ch_low, CloudBakeSettings{}, js);
  if (!sunset.ok()) return fail("sunset bake", sunset.error());
  auto sunset_img = gather_rgb(m, *ch_low, *sunset, camera, border, js);
  if (!sunset_img.ok()) return fail("sunset gather", sunset_img.error());
  const double sunset_s = seconds_since(t3);
  const std::string sun_path = out + "/sunset.png";
  if (auto st = write_panels(sun_path, {"sunset: sun 4 deg up, reddened"}, {std::move(*sunset_img)}, w, h); !st.ok())
    return fail("png", st.error());
  std::printf(
      "{\"pngs\": [\"%s\", \"%s\"], \"pixels\": [%u, %u], \"bake_s\": %.2f, \"bake_clear_air_s\": %.2f, \"gathers_s\": %.2f, "
      "\"sunset_s\": %.2f}\n",
      seq.c_str(), sun_path.c_str(), camera.width, camera.height, bake_s, clear_s, gather_s, sunset_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  std::string out;
  std::uint32_t threads = 2, width = 160, height = 120;
  bool sequence = false, clear_air = false, pictures = false;
  std::uint32_t coarsen = 2, shift_z = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool has = i + 1 < args.size();
    if (args[i] == "--out" && has) out = args[++i];
    else if (args[i] == "--sequence") sequence = true;
    else if (args[i] == "--clear-air") clear_air = true;
    else if (args[i] == "--pictures") pictures = true;
    else if (args[i] == "--coarsen" && has && parse_u32(args[++i], 1, 4, coarsen)) {}
    else if (args[i] == "--camera-shift-z" && has && parse_u32(args[++i], 0, 1000, shift_z)) {}
    else if (args[i] == "--threads" && has && parse_u32(args[++i], 1, 64, threads)) {}
    else if (args[i] == "--width" && has && parse_u32(args[++i], 1, 4096, width)) {}
    else if (args[i] == "--height" && has && parse_u32(args[++i], 1, 4096, height)) {}
    else {
      std::cerr << "usage: brume-clouds-figures --out DIR [--sequence [--clear-air] | --pictures [--coarsen 1..4]] [--camera-shift-z M] [--threads N] "
                   "[--width W --height H]\n";
      return 2;
    }
  }
  if (out.empty()) {
    std::cerr << "usage: brume-clouds-figures --out DIR [--threads N] [--width W --height H]\n";
    return 2;
  }
  scene::SceneData s = scene::build_cloudscape(1);
  if (pictures && coarsen > 1) {
    // The same noise over the same box, N times fewer voxels per axis.
    scene::CloudGridShape shape;
    for (int a = 0; a < 3; ++a) {
      shape.size[a] /= coarsen;
      shape.cell_m[a] *= static_cast<float>(coarsen);
    }
    s.grids.at(static_cast<std::size_t>(s.cloud_volumes.at(0).density_grid)) = scene::cloud_density_grid(1, shape);
  }
  auto medium = medium_from_scene(s.cloud_volumes.at(0), s.grids.at(static_cast<std::size_t>(s.cloud_volumes[0].density_grid)));
  if (!medium.ok()) {
    std::cerr << "brume-clouds-figures: " << medium.error().message << "\n";
    return 1;
  }
  // The sun: the scene's light node shines along its local -Z (no parent in the cloudscape).
  const scene::Node* sun_node = nullptr;
  const scene::Node* cam_node = nullptr;
  for (const scene::Node& n : s.nodes) {
    if (n.light >= 0 && !sun_node) sun_node = &n;
    if (n.camera >= 0 && !cam_node) cam_node = &n;
  }
  if (!sun_node || !cam_node || !s.sky) {
    std::cerr << "brume-clouds-figures: the cloudscape has no sun, camera node or sky\n";
    return 1;
  }
  const glm::dvec3 sun_travel = glm::normalize(glm::dvec3(sun_node->local.rotation * glm::vec3(0.0f, 0.0f, -1.0f)));
  const auto* light = std::get_if<scene::DirectionalLight>(&s.lights.at(static_cast<std::size_t>(sun_node->light)).value);
  if (!light) {
    std::cerr << "brume-clouds-figures: the cloudscape's first light is not directional\n";
    return 1;
  }
  CloudCamera camera;
  camera.position_m = glm::dvec3(cam_node->local.translation_m);
  // Off the voxel face z = 1200 m the first keyframe's camera stands on (docs/clouds/README.md, "The seam").
  camera.position_m.z += shift_z;
  camera.forward = glm::normalize(glm::dvec3(cam_node->local.rotation * glm::vec3(0.0f, 0.0f, -1.0f)));
  camera.vertical_fov_rad = s.cameras.at(static_cast<std::size_t>(cam_node->camera)).vertical_fov_rad;
  camera.width = width;
  camera.height = height;

  jobs::JobSystem js({.worker_threads = threads - 1});
  const jobs::ParallelFor pf(js);
  if (pictures) return render_pictures(out, *medium, *light, sun_travel, *s.sky, camera, js);
  if (sequence) return render_sequence(out, *medium, *light, sun_travel, *s.sky, camera, clear_air, js);
  GatherSettings only_single, only_diffusion, both;
  only_single.diffusion = false;
  only_diffusion.single_scattering = false;
  std::vector<CloudImage> panels[3];
  CloudBakeTimings total{};
  double gather_s = 0.0;
  std::uint32_t cycles = 0;
  // One walk per direction for the three channels (the medium is grey).
  std::vector<CloudLighting> channels;
  for (int c = 0; c < 3; ++c) {
    auto lighting = lighting_channel(*light, sun_travel, *s.sky, c);
    if (!lighting.ok()) {
      std::cerr << "brume-clouds-figures: " << lighting.error().message << "\n";
      return 1;
    }
    channels.push_back(*lighting);
  }
  const auto t_incident = std::chrono::steady_clock::now();
  auto incident = compute_incident_radiance_channels(*medium, channels, CloudBakeSettings{}.incident, pf);
  if (!incident.ok()) {
    std::cerr << "brume-clouds-figures: incident radiance: " << incident.error().message << "\n";
    return 1;
  }
  total.incident_ms = 1e3 * seconds_since(t_incident);
  for (std::size_t c = 0; c < 3; ++c) {
    const CloudLighting* lighting = &channels[c];
    auto bake = bake_cloud_from_incident(*medium, std::move((*incident)[c]), CloudBakeSettings{}, &js);
    if (!bake.ok()) {
      std::cerr << "brume-clouds-figures: bake, channel " << c << ": " << bake.error().message << "\n";
      return 1;
    }
    total.assemble_ms += bake->timings.assemble_ms;
    total.solve_ms += bake->timings.solve_ms;
    cycles = std::max(cycles, bake->cycles);
    int p = 0;
    for (const GatherSettings* g : {&only_single, &only_diffusion, &both}) {
      const auto t0 = std::chrono::steady_clock::now();
      auto img = gather_cloud(*medium, *lighting, *bake, camera, *g, pf);
      gather_s += seconds_since(t0);
      if (!img.ok()) {
        std::cerr << "brume-clouds-figures: gather: " << img.error().message << "\n";
        return 1;
      }
      panels[p++].push_back(std::move(img.value()));
    }
  }
  const int w = static_cast<int>(width), h = static_cast<int>(height), label = 12, gap = 4;
  figure_kit::Canvas canvas(3 * w + 2 * gap, h + label, {40, 40, 40, 255});
  const char* names[3] = {"single scattering", "diffusion", "both"};
  // Exposure from the 90th percentile of the combined image: the forward-scattering rim towards
  // the sun is far brighter than the rest and would leave everything else black.
  std::vector<float> all;
  for (const CloudImage& img : panels[2]) all.insert(all.end(), img.radiance.begin(), img.radiance.end());
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(all.size() * 9 / 10), all.end());
  const double exposure = 1.5 / std::max(1e-9, static_cast<double>(all[all.size() * 9 / 10]));
  for (int p = 0; p < 3; ++p) {
    const int x0 = p * (w + gap);
    canvas.draw_text(x0 + 2, 2, names[p], {230, 230, 230, 255});
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::size_t i = static_cast<std::size_t>(y * w + x);
        canvas.fill_rect(x0 + x, label + y, x0 + x + 1, label + y + 1,
                         {tone(panels[p][0].radiance[i], exposure), tone(panels[p][1].radiance[i], exposure),
                          tone(panels[p][2].radiance[i], exposure), 255});
      }
  }
  const std::string path = out + "/cloudscape_stages.png";
  if (auto st = canvas.write_png(path); !st.ok()) {
    std::cerr << "brume-clouds-figures: " << st.error().message << "\n";
    return 1;
  }
  std::printf(
      "{\"png\": \"%s\", \"voxels\": [%u, %u, %u], \"pixels\": [%u, %u], \"threads\": %u, \"channels\": 3, "
      "\"incident_s\": %.3f, \"assemble_s\": %.3f, \"solve_s\": %.3f, \"max_cycles\": %u, \"gather_s_per_frame\": %.3f}\n",
      path.c_str(), medium->size[0], medium->size[1], medium->size[2], width, height, threads, total.incident_ms * 1e-3,
      total.assemble_ms * 1e-3, total.solve_ms * 1e-3, cycles, gather_s / 3.0);
  return 0;
}

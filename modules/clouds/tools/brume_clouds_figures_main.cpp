// brume-clouds-figures: the pipeline's pictures of the cloudscape scene into a directory.
//
//   brume-clouds-figures --out DIR [--threads N] [--width W --height H]
// writes DIR/cloudscape_stages.png: the cloudscape (scene::build_cloudscape(1): its CloudVolume,
// DensityGrid, sun and Sky, from its first camera keyframe on the ground) in three panels,
// single scattering only | diffusion only | both, one bake per RGB channel (one incident-radiance
// walk shared by the three); prints the bake's stage times and the gather's as one JSON line. Exit 0 done, 1 failure (named), 2 bad arguments.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "brume/clouds/cloud_bake.hpp"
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

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  std::string out;
  std::uint32_t threads = 2, width = 160, height = 120;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const bool has = i + 1 < args.size();
    if (args[i] == "--out" && has) out = args[++i];
    else if (args[i] == "--threads" && has && parse_u32(args[++i], 1, 64, threads)) {}
    else if (args[i] == "--width" && has && parse_u32(args[++i], 1, 4096, width)) {}
    else if (args[i] == "--height" && has && parse_u32(args[++i], 1, 4096, height)) {}
    else {
      std::cerr << "usage: brume-clouds-figures --out DIR [--threads N] [--width W --height H]\n";
      return 2;
    }
  }
  if (out.empty()) {
    std::cerr << "usage: brume-clouds-figures --out DIR [--threads N] [--width W --height H]\n";
    return 2;
  }
  const scene::SceneData s = scene::build_cloudscape(1);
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
  camera.forward = glm::normalize(glm::dvec3(cam_node->local.rotation * glm::vec3(0.0f, 0.0f, -1.0f)));
  camera.vertical_fov_rad = s.cameras.at(static_cast<std::size_t>(cam_node->camera)).vertical_fov_rad;
  camera.width = width;
  camera.height = height;

  jobs::JobSystem js({.worker_threads = threads - 1});
  const jobs::ParallelFor pf(js);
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

// brume-shadow-picture: a scene's direct light with the shadow maps' visibility, as a picture (what the maps do, before any other term).
//
//   brume-shadow-picture SCENE OUT.png [--size WxH]      (default 320x180)
//
// The scene's first camera at frame 0 and its builder's lights; surfaces from ray casting its
// triangles (grey, Lambert). Per pixel: the sum over the lights of E * cos * visibility, with E
// = I / d^2 inside a spot's cone (smooth between its cosines) or the directional irradiance, and
// visibility from the null device's shadow maps through render::shadow_visibility (1 for lights
// that cast none). Tone: x / (1 + x) after scaling the 95th percentile of lit pixels to 1.
#include <algorithm>
#include <cstdio>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/render_error.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/procedural_scenes.hpp"
#include "shadow_frame_kit.hpp"
#include "shadow_sampling.hpp"

using namespace brume;

namespace {

Status picture(std::string_view name, const std::string& out, std::uint32_t w, std::uint32_t h) {
  auto shadows = shadow_test::render_procedural_shadows(name, w, h);
  BRUME_TRY(shadows);
  const scene::SceneData& data = shadows->data;
  const render::FrameView& view = shadows->view;
  shadow_test::ShadowFrame* frame = &shadows->frame;
  const std::vector<int> index = render::shadow_indices(view);
  const rhi::KernelImage img = shadow_test::image_of(*frame);
  const rhi::SamplerDesc sampler = shadow_test::compare_sampler();
  const auto vis = [&](int k, glm::vec3 p, glm::vec3 n) {
    return k < 0 ? 1.0f : render::shadow_visibility(frame->records, img, sampler, k, p, n);
  };

  const shadow_test::RayCaster rc(data, view);
  std::vector<float> lum(std::size_t{w} * h, -1.0f);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float nx = (static_cast<float>(x) + 0.5f) / static_cast<float>(w) * 2.0f - 1.0f;
      const float ny = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(h) * 2.0f;
      const glm::vec4 a = view.camera.inv_view_proj * glm::vec4(nx, ny, -1.0f, 1.0f);
      const glm::vec4 b = view.camera.inv_view_proj * glm::vec4(nx, ny, 1.0f, 1.0f);
      const glm::dvec3 o = glm::dvec3(glm::vec3(a) / a.w);
      const glm::dvec3 d = glm::normalize(glm::dvec3(glm::vec3(b) / b.w) - o);
      const auto hit = rc.closest(o, d);
      if (!hit) continue;
      const glm::vec3 p(o + hit->t * d), n(hit->n);
      float e = 0.0f;
      std::size_t li = 0;
      const auto& pl = view.point_lights;
      for (std::size_t i = 0; i < pl.size(); ++i, ++li) {
        const glm::vec3 to = pl.position_m[i] - p;
        const float d2 = glm::dot(to, to);
        const float c = std::max(0.0f, glm::dot(n, to) / std::sqrt(d2));
        if (c > 0.0f) e += glm::dot(pl.intensity_w_per_sr[i], glm::vec3(1.0f / 3.0f)) / d2 * c * vis(index[li], p, n);
      }
      const auto& sl = view.spot_lights;
      for (std::size_t i = 0; i < sl.size(); ++i, ++li) {
        const glm::vec3 to = sl.position_m[i] - p;
        const float d2 = glm::dot(to, to);
        const glm::vec3 l = to / std::sqrt(d2);
        const float c = std::max(0.0f, glm::dot(n, l));
        const float cone = std::clamp((glm::dot(-l, sl.direction[i]) - sl.cos_outer[i]) / (sl.cos_inner[i] - sl.cos_outer[i]), 0.0f, 1.0f);
        if (c > 0.0f && cone > 0.0f)
          e += glm::dot(sl.intensity_w_per_sr[i], glm::vec3(1.0f / 3.0f)) / d2 * c * cone * vis(index[li], p, n);
      }
      const auto& dl = view.directional_lights;
      for (std::size_t i = 0; i < dl.size(); ++i, ++li) {
        const float c = std::max(0.0f, glm::dot(n, -dl.direction[i]));
        if (c > 0.0f) e += glm::dot(dl.irradiance_w_per_m2[i], glm::vec3(1.0f / 3.0f)) * c * vis(index[li], p, n);
      }
      lum[std::size_t{y} * w + x] = e;
    }
  std::vector<float> lit;
  for (const float v : lum)
    if (v > 0.0f) lit.push_back(v);
  float scale = 1.0f;
  if (!lit.empty()) {
    std::nth_element(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(lit.size() * 95 / 100), lit.end());
    scale = 1.0f / std::max(lit[lit.size() * 95 / 100], 1e-12f);
  }
  std::vector<std::uint8_t> rgba(lum.size() * 4, 0);
  for (std::size_t i = 0; i < lum.size(); ++i) {
    const float v = lum[i] < 0.0f ? 0.0f : lum[i] * scale;
    const float t = 0.06f + 0.94f * (2.0f * v / (1.0f + v));  // geometry never quite black: shadows read as shapes
    const auto g = static_cast<std::uint8_t>(std::clamp(lum[i] < 0.0f ? 0.0f : 255.0f * std::sqrt(t), 0.0f, 255.0f));
    rgba[i * 4 + 0] = rgba[i * 4 + 1] = rgba[i * 4 + 2] = g;
    rgba[i * 4 + 3] = 255;
  }
  return figure_kit::write_png_rgba8(out, static_cast<int>(w), static_cast<int>(h), rgba.data());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: brume-shadow-picture SCENE OUT.png [--size WxH]\n");
    return 2;
  }
  std::uint32_t w = 320, h = 180;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--size" && i + 1 < argc && std::sscanf(argv[i + 1], "%ux%u", &w, &h) == 2 && w > 0 && h > 0 && w <= 4096 &&
        h <= 4096) {
      ++i;
    } else {
      std::fprintf(stderr, "brume-shadow-picture: bad argument '%s' (usage: SCENE OUT.png [--size WxH], sizes 1..4096)\n",
                   a.c_str());
      return 2;
    }
  }
  if (Status s = picture(argv[1], argv[2], w, h); !s) {
    std::fprintf(stderr, "brume-shadow-picture: %s\n", s.error().message.c_str());
    return 1;
  }
  return 0;
}

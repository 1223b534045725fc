// brume-shadow-bias: counts shadow acne and peter-panning on the cathedral and atrium at a grid of receiver offsets, against ray casting.
//
//   brume-shadow-bias [--out DIR] [--size WxH]      (defaults: docs/render, 320x180)
//
// Per scene (its first camera, frame 0, the builder's shadowed lights) the null device renders
// the shadow maps once (the offsets act in the lookup only); every pixel's primary hit comes from
// ray casting the scene's triangles. For each shadowed light and each pixel that faces it (cos >
// 0.1, inside a spot's cone):
//   acne:          the ray cast says lit, the lookup (> 1/2) says shadowed, and the ray cast does
//                  not change within 3 texels of the receiver (not a PCF-blurred shadow edge);
//   peter-panning: the ray cast says shadowed by an occluder within 4 texels of the receiver (a
//                  contact shadow), the lookup says lit, and the ray cast does not change within 1
//                  texel (the PCF footprint).
// Writes DIR/shadow_bias.md (the table, the pick: fewest acne + panning over both scenes averaged
// with each offset's grid neighbours, ties to the smaller offsets) and pictures DIR/shadow_bias_<scene>_<offsets>.png (grey: lit by
// n.l x visibility; red: acne; blue: peter-panning) at no offset, the pick and a large one.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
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

struct Offsets {
  float normal, light;
};
const std::vector<Offsets>& offset_grid() {
  static const std::vector<Offsets> g = [] {
    std::vector<Offsets> v;
    for (const float n : {0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 3.0f})
      for (const float l : {0.0f, 0.5f, 1.0f, 2.0f}) v.push_back({n, l});
    return v;
  }();
  return g;
}

struct Counts {
  std::size_t facing = 0, acne = 0, panning = 0;
};

struct Pixel {
  bool hit = false;
  glm::vec3 p{0.0f}, n{0.0f};
};

struct LightPixel {
  bool facing = false, truth = false, contact = false;
  float cos = 0.0f;
  int edge = -1;  // -1 unknown; else 0 none, 1 within 1 texel, 3 within 3 texels
};

float texel_at(const render::ShadowRecord& r, glm::vec3 p) {
  if (r.info.y == BRUME_SHADOW_DIRECTIONAL) {
    float texel = r.texel_m[r.info.z - 1];
    for (int c = r.info.z - 1; c >= 0; --c) {
      const glm::vec4 clip = r.view_proj[c] * glm::vec4(p, 1.0f);
      if (std::abs(clip.x) <= clip.w && std::abs(clip.y) <= clip.w) texel = r.texel_m[c];
    }
    return texel;
  }
  const int face = r.info.z == BRUME_SHADOW_CUBE_FACES ? render::shadow_cube_face(p - glm::vec3(r.light)) : 0;
  return r.texel_m.x * (r.view_proj[face] * glm::vec4(p, 1.0f)).w;
}

// Whether the ray cast changes within `texels` texels of p on its surface.
bool near_edge(const shadow_test::RayCaster& rc, const render::ShadowRecord& r, const Pixel& px, bool truth, float texels) {
  const float rho = texels * texel_at(r, px.p);
  const glm::vec3 t = glm::normalize(glm::cross(px.n, std::abs(px.n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0)));
  const glm::vec3 b = glm::cross(px.n, t);
  for (int k = 0; k < 16; ++k) {
    const float a = 6.2831853f * static_cast<float>(k) / 16.0f;
    for (const float f : {0.5f, 1.0f}) {
      const glm::vec3 q = px.p + f * rho * (std::cos(a) * t + std::sin(a) * b);
      if (rc.lit(r, glm::dvec3(q) + 1e-4 * glm::dvec3(px.n)) != truth) return true;
    }
  }
  return false;
}

struct SceneRun {
  std::string name;
  std::uint32_t w = 0, h = 0;
  std::vector<Counts> counts;  // per offset
  std::size_t lights = 0;
};

Result<SceneRun> run_scene(std::string_view name, std::uint32_t w, std::uint32_t h, const std::string& out_dir,
                           std::vector<std::vector<std::uint8_t>>* pictures) {
  auto shadows = shadow_test::render_procedural_shadows(name, w, h);
  BRUME_TRY(shadows);
  const scene::SceneData& data = shadows->data;
  const render::FrameView& view = shadows->view;
  shadow_test::ShadowFrame* frame = &shadows->frame;
  SceneRun run{std::string(name), w, h, std::vector<Counts>(offset_grid().size()), frame->records.size()};
  if (frame->records.empty()) return make_error(render::RenderErrc::invalid_desc, "scene '{}' has no shadowed light", name);

  const shadow_test::RayCaster rc(data, view);
  std::vector<Pixel> pixels(std::size_t{w} * h);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const float nx = (static_cast<float>(x) + 0.5f) / static_cast<float>(w) * 2.0f - 1.0f;
      const float ny = 1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(h) * 2.0f;
      glm::vec4 a = view.camera.inv_view_proj * glm::vec4(nx, ny, -1.0f, 1.0f);
      glm::vec4 b = view.camera.inv_view_proj * glm::vec4(nx, ny, 1.0f, 1.0f);
      const glm::dvec3 o = glm::dvec3(glm::vec3(a) / a.w);
      const glm::dvec3 d = glm::normalize(glm::dvec3(glm::vec3(b) / b.w) - o);
      if (auto hit = rc.closest(o, d)) pixels[std::size_t{y} * w + x] = {true, glm::vec3(o + hit->t * d), glm::vec3(hit->n)};
    }

  const rhi::KernelImage img = shadow_test::image_of(*frame);
  const rhi::SamplerDesc sampler = shadow_test::compare_sampler();
  std::vector<std::vector<LightPixel>> lp(frame->records.size(), std::vector<LightPixel>(pixels.size()));
  for (std::size_t k = 0; k < frame->records.size(); ++k) {
    const render::ShadowRecord& r = frame->records[k];
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const Pixel& px = pixels[i];
      if (!px.hit) continue;
      const glm::vec3 l = r.info.y == BRUME_SHADOW_DIRECTIONAL ? glm::vec3(r.light) : glm::normalize(glm::vec3(r.light) - px.p);
      LightPixel& q = lp[k][i];
      q.cos = glm::dot(px.n, l);
      q.facing = q.cos > 0.1f;
      if (r.info.y == BRUME_SHADOW_SPOT) {
        const auto li = static_cast<std::size_t>(r.info.x);
        q.facing = q.facing && glm::dot(-l, view.spot_lights.direction[li]) > view.spot_lights.cos_outer[li];
      }
      if (r.info.y != BRUME_SHADOW_DIRECTIONAL && glm::length(glm::vec3(r.light) - px.p) < 1.5f * r.bias.z) q.facing = false;
      if (!q.facing) continue;
      const glm::dvec3 o = glm::dvec3(px.p) + 1e-4 * glm::dvec3(px.n);
      q.truth = rc.lit(r, o);
      if (!q.truth) {
        const glm::dvec3 to = r.info.y == BRUME_SHADOW_DIRECTIONAL ? glm::dvec3(l) : glm::normalize(glm::dvec3(glm::vec3(r.light)) - o);
        const auto hit = rc.closest(o, to);
        q.contact = hit && hit->t < 4.0 * static_cast<double>(texel_at(r, px.p));
      }
    }
  }

  const auto& grid = offset_grid();
  std::vector<render::ShadowRecord> records = frame->records;
  for (std::size_t g = 0; g < grid.size(); ++g) {
    for (render::ShadowRecord& r : records) r.bias = glm::vec4(grid[g].normal, grid[g].light, r.bias.z, r.bias.w);
    std::vector<std::uint8_t> picture(pixels.size() * 4, 0);
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      const Pixel& px = pixels[i];
      float shade = 0.0f;
      bool acne = false, panning = false;
      for (std::size_t k = 0; k < records.size() && px.hit; ++k) {
        LightPixel& q = lp[k][i];
        if (!q.facing) continue;
        const float vis = render::shadow_visibility(records, img, sampler, static_cast<int>(k), px.p, px.n);
        shade += vis * q.cos / static_cast<float>(records.size());
        ++run.counts[g].facing;
        if (q.truth && vis < 0.5f) {
          if (q.edge < 0) q.edge = near_edge(rc, records[k], px, q.truth, 1.0f) ? 1 : near_edge(rc, records[k], px, q.truth, 3.0f) ? 3 : 0;
          if (q.edge == 0) {
            ++run.counts[g].acne;
            acne = true;
          }
        } else if (!q.truth && q.contact && vis > 0.5f) {
          if (q.edge < 0) q.edge = near_edge(rc, records[k], px, q.truth, 1.0f) ? 1 : near_edge(rc, records[k], px, q.truth, 3.0f) ? 3 : 0;
          if (q.edge != 1) {
            ++run.counts[g].panning;
            panning = true;
          }
        }
      }
      const auto grey = static_cast<std::uint8_t>(std::clamp(30.0f + 225.0f * shade, 0.0f, 255.0f));
      std::uint8_t* c = &picture[i * 4];
      c[0] = c[1] = c[2] = px.hit ? grey : 0;
      if (acne) c[0] = 255, c[1] = 0, c[2] = 0;
      if (panning) c[0] = 0, c[1] = 80, c[2] = 255;
      c[3] = 255;
    }
    if (pictures != nullptr) pictures->push_back(std::move(picture));
  }
  (void)out_dir;
  return run;
}

std::string label(const Offsets& o) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "n%.1f_l%.1f", static_cast<double>(o.normal), static_cast<double>(o.light));
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir = "docs/render";
  std::uint32_t w = 320, h = 180;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (a == "--size" && i + 1 < argc) {
      const std::string s = argv[++i];
      const auto x = s.find('x');
      if (x == std::string::npos || std::sscanf(s.c_str(), "%ux%u", &w, &h) != 2 || w == 0 || h == 0 || w > 4096 || h > 4096) {
        std::fprintf(stderr, "brume-shadow-bias: --size %s: expected WxH in [1, 4096]\n", s.c_str());
        return 2;
      }
    } else {
      std::fprintf(stderr, "brume-shadow-bias: unknown argument '%s' (usage: [--out DIR] [--size WxH])\n", a.c_str());
      return 2;
    }
  }
  std::filesystem::create_directories(out_dir);
  const auto& grid = offset_grid();
  std::vector<SceneRun> runs;
  std::vector<std::vector<std::vector<std::uint8_t>>> pictures;
  for (const std::string_view name : {"cathedral", "atrium"}) {
    pictures.emplace_back();
    auto r = run_scene(name, w, h, out_dir, &pictures.back());
    if (!r) {
      std::fprintf(stderr, "brume-shadow-bias: %s\n", r.error().message.c_str());
      return 1;
    }
    runs.push_back(std::move(*r));
  }
  std::size_t best = 0;
  const auto total = [&](std::size_t g) {
    std::size_t t = 0;
    for (const SceneRun& r : runs) t += r.counts[g].acne + r.counts[g].panning;
    return t;
  };
  // The pick must hold for views the tool did not see: score each offset by the mean count over
  // it and its grid neighbours (one step in either offset), so it sits inside the error-free
  // region rather than on its edge; ties keep the smaller offsets (the grid runs from small to large).
  const auto score = [&](std::size_t g) {
    double t = 0.0;
    int n = 0;
    for (std::size_t o = 0; o < grid.size(); ++o) {
      const auto step = [](const std::vector<float>& axis, float v) {
        return static_cast<int>(std::find(axis.begin(), axis.end(), v) - axis.begin());
      };
      static const std::vector<float> normals{0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 3.0f}, lights{0.0f, 0.5f, 1.0f, 2.0f};
      const int dn = std::abs(step(normals, grid[o].normal) - step(normals, grid[g].normal));
      const int dl = std::abs(step(lights, grid[o].light) - step(lights, grid[g].light));
      if (dn <= 1 && dl <= 1) {
        t += static_cast<double>(total(o));
        ++n;
      }
    }
    return t / n;
  };
  for (std::size_t g = 1; g < grid.size(); ++g)
    if (score(g) < score(best)) best = g;
  std::size_t large = 0;
  for (std::size_t g = 0; g < grid.size(); ++g)
    if (grid[g].normal == 3.0f && grid[g].light == 2.0f) large = g;

  std::ofstream md(out_dir + "/shadow_bias.md");
  md << "# Shadow receiver offsets: acne and peter-panning against ray casting\n\n"
     << "Made by `build/release/tests/gl/shadows/brume-shadow-bias --out docs/render --size " << w << "x" << h
     << "` (null device, deterministic). Offsets in texels of the receiver's map (ShadowRecord::bias: normal, "
        "towards the light); PCF 3x3 taps of GL's 2x2 comparison. Counts are (pixel, shadowed light) pairs of pixels "
        "facing the light; acne excludes pixels within 3 texels of a ray-cast shadow edge, peter-panning counts contact "
        "shadows (occluder within 4 texels) outside the 1-texel PCF footprint.\n\n";
  md << "| normal | light |";
  for (const SceneRun& r : runs) md << " " << r.name << " acne | " << r.name << " panning |";
  md << " total | mean with grid neighbours |\n|---|---|";
  for (std::size_t i = 0; i < runs.size(); ++i) md << "---|---|";
  md << "---|---|\n";
  for (std::size_t g = 0; g < grid.size(); ++g) {
    md << "| " << grid[g].normal << " | " << grid[g].light << " |";
    for (const SceneRun& r : runs) md << " " << r.counts[g].acne << " | " << r.counts[g].panning << " |";
    md << " " << total(g) << " | " << score(g) << (g == best ? " **(pick)**" : "") << " |\n";
  }
  md << "\nFacing (pixel, light) pairs:";
  for (const SceneRun& r : runs) md << " " << r.name << " " << r.counts[0].facing << " (" << r.lights << " shadowed lights);";
  md << "\n\nPick: normal " << grid[best].normal << ", light " << grid[best].light
     << " texels (fewest acne + panning over both scenes, averaged with each offset's grid neighbours). Pictures (grey n.l x visibility, red acne, blue "
        "peter-panning):\n\n";
  for (std::size_t s = 0; s < runs.size(); ++s)
    for (const std::size_t g : {std::size_t{0}, best, large}) {
      const std::string file = "shadow_bias_" + runs[s].name + "_" + label(grid[g]) + ".png";
      if (Status st = figure_kit::write_png_rgba8(out_dir + "/" + file, static_cast<int>(w), static_cast<int>(h),
                                                  pictures[s][g].data());
          !st) {
        std::fprintf(stderr, "brume-shadow-bias: %s\n", st.error().message.c_str());
        return 1;
      }
      md << "- " << runs[s].name << ", " << label(grid[g]) << ": ![](" << file << ")\n";
    }
  std::printf("pick: normal %.1f light %.1f texels; table in %s/shadow_bias.md\n", static_cast<double>(grid[best].normal),
              static_cast<double>(grid[best].light), out_dir.c_str());
  return 0;
}

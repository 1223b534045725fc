// brume-translucent-brdf-figures: the module's contact sheets, rendered on GL (headless) through the
// Renderer.
//
//   brume-translucent-brdf-figures OUT_DIR  ->  OUT_DIR/spheres_{front,side,back}.png
//                                               OUT_DIR/translucent_scene_vs_sslpv.png
//
// spheres_*: a 2 cm sphere of each Table 1 material and three of Jensen's, one directional light
// from the front, the side or behind; columns the core's Phong terms, Lss, Lsm, Lcr (each unweighted) and Eq. 4's sum.
// The sphere is seen from 9 cm (0.29 mm pixels), so the materials' mean free paths (0.1..7 mm) span
// pixels and the image-space gather has something to gather.
// translucent_scene_vs_sslpv: the translucent scene from its camera path (t = 0 front, t = 10 s
// side): the core alone, BRDF-SSS (the scene's LpvVolume removed: every translucent pixel is
// BRDF-SSS's) and SSLPV (the LpvVolume kept: every translucent pixel is SSLPV's).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/translucent_scene.hpp"
#include "brume/sslpv/sslpv_module.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"
#include "brume/scene/translucent_presets.hpp"
#include "figure_frame.hpp"

using namespace brume;

namespace {

constexpr int kCell = 160;
constexpr float kRadius = 0.02f;
constexpr glm::dvec3 kEye{0.0, 0.0, 0.09};
constexpr figure_kit::Rgba8 kInk{230, 230, 230, 255};
constexpr figure_kit::Rgba8 kPaper{20, 20, 24, 255};

scene::Primitive uv_sphere(float r, int rings, int segments) {
  scene::Primitive p;
  for (int i = 0; i <= rings; ++i) {
    const float th = 3.14159265f * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= segments; ++j) {
      const float ph = 6.2831853f * static_cast<float>(j) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      p.positions.push_back(n * r);
      p.normals.push_back(n);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rings); ++i)
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
      const std::uint32_t a = i * row + j, b = a + row;
      p.indices.insert(p.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  return p;
}

// The sphere with `medium`, a directional light shining from `light_pos` towards the centre, a dim
// sky for the ambient term. Directional: the frame counts it at every pixel, where a point light
// behind the sphere would be culled from the tiles that see only the sphere's front (README, Lcr).
scene::SceneData sphere_scene(const scene::TranslucentMaterial& medium, glm::vec3 light_pos) {
  scene::SceneData s;
  scene::Material m;
  m.name = "sphere";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.4f;
  m.translucent = medium;
  s.materials.push_back(m);
  scene::Primitive p = uv_sphere(kRadius, 96, 192);
  p.material = 0;
  s.meshes.push_back({"sphere", {p}});
  scene::Node n;
  n.name = "sphere";
  n.mesh = 0;
  s.nodes.push_back(n);
  // 0.6 W/m^2: a 4 mW/sr lamp at 8 cm.
  s.lights.push_back({"sun", scene::DirectionalLight{glm::vec3(0.6f), 0.0f, {}}});
  scene::Node ln;
  ln.name = "sun";
  ln.light = 0;
  ln.local.translation_m = light_pos;
  ln.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(light_pos), {0.0, 0.0, 0.0}));
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{0.5f, 0.005f, 10.0f, 0.0f});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  s.sky = scene::Sky{{0.02f, 0.02f, 0.025f}, {0.01f, 0.01f, 0.012f}};
  return s;
}

std::uint8_t encode(float linear) {
  const float t = linear / (1.0f + linear);  // Reinhard: the terms differ by 10x, none may clip
  const float s = t < 0.0031308f ? t * 12.92f : 1.055f * std::pow(t, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::clamp(s, 0.0f, 1.0f) * 255.0f + 0.5f);
}

void fail(const Error& e) { std::fprintf(stderr, "brume-translucent-brdf-figures: %s\n", e.message.c_str()); }

struct Light {
  const char* name;
  glm::vec3 pos;
};

// One sheet: a row per material, a column per term.
bool sphere_sheet(rhi::Device& device, jobs::JobSystem& jobs, const Light& light, const std::string& path) {
  const char* materials[] = {"Sphere", "Dinosaur", "Bunny", "Dragon", "marble", "skin1", "ketchup"};
  const translucent_brdf::DebugView views[] = {translucent_brdf::DebugView::phong, translucent_brdf::DebugView::single,
                                               translucent_brdf::DebugView::multiple,
                                               translucent_brdf::DebugView::transmission, translucent_brdf::DebugView::full};
  const char* view_names[] = {"ls+ld+la", "lss", "lsm", "lcr", "eq. 4 sum"};
  constexpr int kViews = 5, kRows = 7, kLabel = 70, kHeader = 24;
  figure_kit::Canvas canvas(kLabel + kViews * kCell, kHeader + kRows * kCell, kPaper);
  for (int v = 0; v < kViews; ++v) canvas.draw_text(kLabel + v * kCell + 8, 8, view_names[v], kInk, 1);
  const figures::FigureCamera camera{kEye, scene::look_at_rotation(kEye, {0.0, 0.0, 0.0}), 0.5};
  for (int row = 0; row < kRows; ++row) {
    auto medium = scene::find_translucent_preset(materials[row]);
    if (!medium) return fail(medium.error()), false;
    canvas.draw_text(6, kHeader + row * kCell + kCell / 2, materials[row], kInk, 1);
    std::vector<std::unique_ptr<render::RenderModule>> modules;
    modules.push_back(std::make_unique<translucent_brdf::TranslucentBrdfModule>());
    auto* tb = static_cast<translucent_brdf::TranslucentBrdfModule*>(modules.back().get());
    auto frame = figures::FigureFrame::create(device, jobs, sphere_scene(*medium, light.pos),
                                              {.width = kCell, .height = kCell}, std::move(modules));
    if (!frame) return fail(frame.error()), false;
    for (int v = 0; v < kViews; ++v) {
      translucent_brdf::TranslucentBrdfSettings st = tb->settings();
      st.view = views[v];
      if (auto s = tb->set_settings(st); !s) return fail(s.error()), false;
      if (auto s = (*frame)->render(camera); !s) return fail(s.error()), false;
      auto px = (*frame)->scene_color();
      if (!px) return fail(px.error()), false;
      for (int y = 0; y < kCell; ++y)
        for (int x = 0; x < kCell; ++x) {
          const float* p = &(*px)[(std::size_t(kCell - 1 - y) * kCell + static_cast<std::size_t>(x)) * 4];
          // Exposure 2: kd 0.8 under 0.6 W/m^2 is 0.15 W/(sr m^2), mid-grey once doubled and tone-mapped.
          const figure_kit::Rgba8 c{encode(p[0] * 2.0f), encode(p[1] * 2.0f), encode(p[2] * 2.0f), 255};
          const int cx = kLabel + v * kCell + x, cy = kHeader + row * kCell + y;
          canvas.fill_rect(cx, cy, cx + 1, cy + 1, c);
        }
    }
  }
  if (auto w = canvas.write_png(path); !w) return fail(w.error()), false;
  std::printf("%s\n", path.c_str());
  return true;
}

// The translucent scene's three ways of lighting its translucent pieces, side by side.
bool scene_sheet(rhi::Device& device, jobs::JobSystem& jobs, const std::string& path) {
  constexpr int kW = 320, kH = 180, kLabel = 50, kHeader = 24, kColumns = 3;
  // A quarter of the sandbox's exposure of this scene (8, its catalogue): there the back-lit slab
  // clips to white on every column, and the difference between the columns is in the slab.
  constexpr float kExposure = 2.0f;
  const char* column_names[] = {"core only", "brdf-sss (no lpv volume)", "sslpv (lpv volume)"};
  const double times[] = {0.0, 10.0};
  const char* row_names[] = {"t=0", "t=10"};
  const scene::CameraPathSampler path_sampler(scene::translucent_camera_path());
  figure_kit::Canvas canvas(kLabel + kColumns * kW, kHeader + 2 * kH, kPaper);
  for (int c = 0; c < kColumns; ++c) canvas.draw_text(kLabel + c * kW + 8, 8, column_names[c], kInk, 1);
  for (int c = 0; c < kColumns; ++c) {
    scene::SceneData s = scene::build_translucent();
    std::vector<std::unique_ptr<render::RenderModule>> modules;
    if (c == 1) s.lpv_volumes.clear();
    if (c >= 1) {
      // The sandbox's order: BRDF-SSS first (its compose scales the core's radiance), SSLPV after.
      modules.push_back(std::make_unique<translucent_brdf::TranslucentBrdfModule>());
      modules.push_back(std::make_unique<sslpv::SslpvModule>());
    }
    auto frame = figures::FigureFrame::create(device, jobs, s, {.width = kW, .height = kH, .exposure = kExposure},
                                              std::move(modules));
    if (!frame) return fail(frame.error()), false;
    for (int r = 0; r < 2; ++r) {
      const scene::CameraSample cs = path_sampler.sample(times[r]);
      const figures::FigureCamera camera{cs.position_m, cs.orientation, cs.vertical_fov_rad};
      // Two frames: a module may read what the previous frame left (timers, history).
      for (int k = 0; k < 2; ++k)
        if (auto st = (*frame)->render(camera); !st) return fail(st.error()), false;
      auto rgba = (*frame)->output_rgba8();
      if (!rgba) return fail(rgba.error()), false;
      if (c == 0) canvas.draw_text(6, kHeader + r * kH + kH / 2, row_names[r], kInk, 1);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const std::uint8_t* p = &(*rgba)[(std::size_t(y) * kW + static_cast<std::size_t>(x)) * 4];
          const int cx = kLabel + c * kW + x, cy = kHeader + r * kH + y;
          canvas.fill_rect(cx, cy, cx + 1, cy + 1, {p[0], p[1], p[2], 255});
        }
    }
  }
  if (auto w = canvas.write_png(path); !w) return fail(w.error()), false;
  std::printf("%s\n", path.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-translucent-brdf-figures OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  auto context = gl::HeadlessContext::create();
  if (!context) return fail(context.error()), 1;
  auto device = rhi::create_gl_device({});
  if (!device) return fail(device.error()), 1;
  jobs::JobSystem jobs({.worker_threads = 0});
  const Light lights[] = {{"front", {0.03f, 0.03f, 0.08f}}, {"side", {0.09f, 0.0f, 0.0f}}, {"back", {0.01f, 0.02f, -0.09f}}};
  for (const Light& light : lights)
    if (!sphere_sheet(**device, jobs, light, out + "/spheres_" + std::string(light.name) + ".png")) return 1;
  if (!scene_sheet(**device, jobs, out + "/translucent_scene_vs_sslpv.png")) return 1;
  return 0;
}

// brume-translucent-brdf-figures: a sphere of each Table 1 material and three of Jensen's, lit from the
// front, the side and the back, rendered on GL (headless) through the Renderer with
// TranslucentBrdfModule: the core's Phong terms, Lss, Lsm and Eq. 4's sum side by side.
//
//   brume-translucent-brdf-figures OUT_DIR   ->  OUT_DIR/spheres_{front,side,back}.png
//
// The sphere is 2 cm in radius, seen from 9 cm (0.23 mm pixels), so the measured materials' mean
// free paths (0.1..7 mm) span pixels and the image-space gather has something to gather.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "brume/ecs/registry.hpp"
#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"
#include "brume/translucent_brdf/translucent_presets.hpp"

using namespace brume;

namespace {

constexpr int kCell = 200;
constexpr float kRadius = 0.02f;
constexpr glm::dvec3 kEye{0.0, 0.0, 0.09};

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

// The sphere with `preset`'s medium, one point light at `light_pos`, a dim sky for the ambient term.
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
  s.lights.push_back({"lamp", scene::PointLight{glm::vec3(0.004f), 0.0f, {}}});
  scene::Node ln;
  ln.name = "lamp";
  ln.light = 0;
  ln.local.translation_m = light_pos;
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{0.5f, 0.005f, 10.0f, 0.0f});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  s.sky = scene::Sky{{0.02f, 0.02f, 0.025f}, {0.01f, 0.01f, 0.012f}};
  return s;
}

struct Light {
  const char* name;
  glm::vec3 pos;
};

std::uint8_t encode(float linear) {
  const float t = linear / (1.0f + linear);  // Reinhard
  const float s = t < 0.0031308f ? t * 12.92f : 1.055f * std::pow(t, 1.0f / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::clamp(s, 0.0f, 1.0f) * 255.0f + 0.5f);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-translucent-brdf-figures OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  auto context = gl::HeadlessContext::create();
  if (!context) {
    std::fprintf(stderr, "brume-translucent-brdf-figures: %s\n", context.error().message.c_str());
    return 1;
  }
  auto device = rhi::create_gl_device({});
  if (!device) {
    std::fprintf(stderr, "brume-translucent-brdf-figures: %s\n", device.error().message.c_str());
    return 1;
  }
  jobs::JobSystem jobs({.worker_threads = 0});
  const char* materials[] = {"Sphere", "Dinosaur", "Bunny", "Dragon", "marble", "skin1", "ketchup"};
  const translucent_brdf::DebugView views[] = {translucent_brdf::DebugView::phong, translucent_brdf::DebugView::single,
                                               translucent_brdf::DebugView::multiple, translucent_brdf::DebugView::full};
  const char* view_names[] = {"phong ls+ld+la", "lss", "lsm", "eq. 4 sum"};
  const Light lights[] = {{"front", {0.03f, 0.03f, 0.08f}}, {"side", {0.09f, 0.0f, 0.0f}}, {"back", {0.01f, 0.02f, -0.09f}}};
  constexpr int kLabel = 90, kHeader = 24;
  for (const Light& light : lights) {
    figure_kit::Canvas canvas(kLabel + 4 * kCell, kHeader + 7 * kCell, {20, 20, 24, 255});
    for (int v = 0; v < 4; ++v) canvas.draw_text(kLabel + v * kCell + 8, 8, view_names[v], {230, 230, 230, 255}, 1);
    for (int row = 0; row < 7; ++row) {
      auto medium = translucent_brdf::find_translucent_preset(materials[row]);
      if (!medium) {
        std::fprintf(stderr, "brume-translucent-brdf-figures: %s\n", medium.error().message.c_str());
        return 1;
      }
      canvas.draw_text(6, kHeader + row * kCell + kCell / 2, materials[row], {230, 230, 230, 255}, 1);
      const scene::SceneData s = sphere_scene(*medium, light.pos);
      render::GpuScene gpu;
      if (!gpu.upload(**device, s)) return 1;
      ecs::Registry registry;
      auto inst = render::spawn_scene(s, registry);
      if (!inst) return 1;
      auto renderer = render::Renderer::create(**device, jobs, gpu, {.width = kCell, .height = kCell});
      if (!renderer) return 1;
      auto module = std::make_unique<translucent_brdf::TranslucentBrdfModule>();
      auto* tb = module.get();
      if (!(*renderer)->add_module(std::move(module))) return 1;
      auto& tr = registry.get<scene::Transform>(inst->camera);
      tr.translation_m = glm::vec3(kEye);
      tr.rotation = glm::quat(scene::look_at_rotation(kEye, {0.0, 0.0, 0.0}));
      for (int v = 0; v < 4; ++v) {
        translucent_brdf::TranslucentBrdfSettings st = tb->settings();
        st.view = views[v];
        if (!tb->set_settings(st)) return 1;
        render::FrameView view;
        if (!render::update_world_transforms(registry) ||
            !render::extract_frame(registry, {inst->camera, kCell, kCell, 0, 0.0}, view))
          return 1;
        if (auto r = (*renderer)->render(registry, view); !r) {
          std::fprintf(stderr, "brume-translucent-brdf-figures: %s\n", r.error().message.c_str());
          return 1;
        }
        const auto* color = (*renderer)->graph().blackboard().find<render::SceneColor>();
        auto bytes = (**device).read_texture(render::texture_of((*renderer)->graph().resource(color->color).backend_id));
        if (!bytes || bytes->size() != std::size_t{kCell} * kCell * 16) return 1;
        std::vector<float> px(std::size_t{kCell} * kCell * 4);
        std::memcpy(px.data(), bytes->data(), bytes->size());
        for (int y = 0; y < kCell; ++y)
          for (int x = 0; x < kCell; ++x) {
            const float* p = &px[(std::size_t(kCell - 1 - y) * kCell + static_cast<std::size_t>(x)) * 4];
            // Exposure 2: the lamp (4 mW/sr at ~8 cm, 0.6 W/m^2) lights kd 0.8 to ~1 W/(sr m^2), mid-grey.
            const figure_kit::Rgba8 c{encode(p[0] * 2.0f), encode(p[1] * 2.0f), encode(p[2] * 2.0f), 255};
            canvas.fill_rect(kLabel + v * kCell + x, kHeader + row * kCell + y, kLabel + v * kCell + x + 1,
                             kHeader + row * kCell + y + 1, c);
          }
      }
      gpu.release(**device);
    }
    const std::string path = out + "/spheres_" + light.name + ".png";
    if (auto w = canvas.write_png(path); !w) {
      std::fprintf(stderr, "brume-translucent-brdf-figures: %s\n", w.error().message.c_str());
      return 1;
    }
    std::printf("%s\n", path.c_str());
  }
  return 0;
}

// brume-airlight-figures: renders the airlight paper's figures 8, 9, 11, 12 and Brume's back-lit/side-lit figure into a folder.
//
//   brume-airlight-figures docs/airlight
//
// Each figure is a row or grid of renders of the same view with one parameter changed, labelled.
// Rendering goes through the same path as the sandbox: SceneData -> registry -> extract ->
// renderer (G-buffer, airlight-resolve, tone map) on a headless GL 4.5 context.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/reference/reference_device.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/mesh_ops.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 480, kH = 270;

struct View {
  glm::dvec3 eye;
  glm::dvec3 target;
  double fov_deg = 50.0;
};

struct MediumSetting {
  std::string label;
  float kt = 0.0f;
  float g = 0.0f;
  scene::PhaseMode mode = scene::PhaseMode::exact;
};

scene::Primitive uv_sphere(float r, int seg, int rings) {
  scene::Primitive p;
  for (int j = 0; j <= rings; ++j) {
    const float v = static_cast<float>(j) / static_cast<float>(rings);
    const float th = v * std::numbers::pi_v<float>;
    for (int i = 0; i <= seg; ++i) {
      const float ph = static_cast<float>(i) / static_cast<float>(seg) * 2.0f * std::numbers::pi_v<float>;
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      p.positions.push_back(r * n);
      p.normals.push_back(n);
    }
  }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < seg; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (seg + 1) + i), b = a + static_cast<std::uint32_t>(seg + 1);
      p.indices.insert(p.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  return p;
}

scene::Primitive quad(float half) {
  scene::Primitive p;
  p.positions = {{-half, 0, -half}, {half, 0, -half}, {half, 0, half}, {-half, 0, half}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  return p;
}

void add_mesh_node(scene::SceneData& s, scene::Primitive prim, int material, glm::vec3 at) {
  prim.material = material;
  s.meshes.push_back({"mesh" + std::to_string(s.meshes.size()), {std::move(prim)}});
  scene::Node n;
  n.name = "node" + std::to_string(s.nodes.size());
  n.local.translation_m = at;
  n.mesh = static_cast<std::int32_t>(s.meshes.size() - 1);
  s.nodes.push_back(n);
}

void add_light(scene::SceneData& s, glm::vec3 at, glm::vec3 intensity) {
  s.lights.push_back({"light" + std::to_string(s.lights.size()), scene::PointLight{intensity, 0.0f, {}}});
  scene::Node n;
  n.name = "light-node" + std::to_string(s.nodes.size());
  n.local.translation_m = at;
  n.light = static_cast<std::int32_t>(s.lights.size() - 1);
  s.nodes.push_back(n);
}

scene::Material material(glm::vec3 base, float metallic, float roughness) {
  scene::Material m;
  m.name = std::string("m");  // move-assigned: GCC 12 -O3 warns (-Wrestrict, a false positive) on a literal
  m.base_color_factor = glm::vec4(base, 1.0f);
  m.metallic_factor = metallic;
  m.roughness_factor = roughness;
  return m;
}

class FigureRenderer {
 public:
  FigureRenderer(rhi::Device& device, jobs::JobSystem& jobs, scene::SceneData scene, float exposure)
      : device_(device), scene_(std::move(scene)) {
    scene_.media.clear();
    scene_.media.push_back(scene::ParticipatingMedium{});
    check(gpu_.upload(device_, scene_), "upload");
    auto inst = render::spawn_scene(scene_, registry_);
    check(inst, "spawn");
    inst_ = *inst;
    auto r = render::Renderer::create(device_, jobs, gpu_, {.width = kW, .height = kH, .exposure = exposure});
    check(r, "renderer");
    renderer_ = std::move(r).value();
    check(renderer_->add_module(std::make_unique<airlight::AirlightModule>()), "airlight module");
  }
  ~FigureRenderer() {
    renderer_.reset();
    gpu_.release(device_);
  }

  std::vector<std::uint8_t> render(const View& v, const MediumSetting& m) {
    auto& medium = registry_.get<scene::ParticipatingMedium>(inst_.media.front());
    medium.extinction_per_m = glm::vec3(m.kt);
    medium.g = m.g;
    medium.phase_mode = m.mode;
    medium.legendre_order = 7;
    auto& tr = registry_.get<scene::Transform>(inst_.camera);
    tr.translation_m = glm::vec3(v.eye);
    tr.rotation = glm::quat(scene::look_at_rotation(v.eye, v.target));
    registry_.get<scene::Camera>(inst_.camera).vertical_fov_rad = static_cast<float>(v.fov_deg * std::numbers::pi / 180.0);
    check(render::update_world_transforms(registry_), "transforms");
    check(render::extract_frame(registry_, {inst_.camera, kW, kH, frame_, 0.0}, view_), "extract");
    check(renderer_->render(registry_, view_), "render");
    ++frame_;
    auto px = renderer_->read_output_rgba8();
    check(px, "readback");
    return *px;
  }

  template <class R>
  static void check(const R& r, const char* what) {
    if (!r.ok()) {
      std::fprintf(stderr, "brume-airlight-figures: %s: %s\n", what, r.error().message.c_str());
      std::exit(1);
    }
  }

 private:
  rhi::Device& device_;
  scene::SceneData scene_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  render::FrameView view_;
  std::uint64_t frame_ = 0;
};

// Lays renders out in a grid with a title, column labels and (optional) row labels.
void compose(const std::string& path, const std::string& title, const std::vector<std::string>& cols,
             const std::vector<std::string>& rows, const std::vector<std::vector<std::uint8_t>>& images) {
  const int margin = 8, left = rows.empty() ? margin : 120, top = 46, label_h = 16;
  const int nc = static_cast<int>(cols.size()), nr = std::max<int>(1, static_cast<int>(rows.size()));
  figure_kit::Canvas c(left + nc * (static_cast<int>(kW) + margin), top + nr * (static_cast<int>(kH) + label_h + margin),
                    {16, 16, 18, 255});
  c.draw_text(margin, 10, title, {235, 235, 235, 255}, 2);
  for (int r = 0; r < nr; ++r) {
    if (!rows.empty()) c.draw_text(margin, top + r * (static_cast<int>(kH) + label_h + margin) + static_cast<int>(kH) / 2, rows[static_cast<std::size_t>(r)], {200, 200, 200, 255});
    for (int k = 0; k < nc; ++k) {
      const auto& img = images[static_cast<std::size_t>(r * nc + k)];
      const int x0 = left + k * (static_cast<int>(kW) + margin), y0 = top + r * (static_cast<int>(kH) + label_h + margin) + label_h;
      c.draw_text(x0, y0 - 12, cols[static_cast<std::size_t>(k)], {200, 200, 200, 255});
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x) {
          const std::uint8_t* p = &img[(std::size_t{y} * kW + x) * 4];
          c.fill_rect(x0 + static_cast<int>(x), y0 + static_cast<int>(y), x0 + static_cast<int>(x) + 1, y0 + static_cast<int>(y) + 1, {p[0], p[1], p[2], 255});
        }
    }
  }
  FigureRenderer::check(c.write_png(path), "write");
  std::printf("wrote %s\n", path.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : "docs/airlight";
  std::filesystem::create_directories(out);
  jobs::JobSystem jobs({.worker_threads = 2});
  // The figures are GL renders (llvmpipe through headless EGL where there is no GPU); the tools'
  // device kit opens it, so this module's code never names a backend.
  auto opened = reference::open_reference_device("gl", &jobs);
  FigureRenderer::check(opened, "OpenGL 4.5 core device through headless EGL");
  rhi::Device& device = (*opened)->device();

  {  // Figure 8: glows of two lights, one in view and one just outside it, for g = 0, 0.5, 0.9.
    scene::SceneData s;
    s.materials.push_back(material({0.25f, 0.25f, 0.25f}, 0.0f, 1.0f));
    add_mesh_node(s, quad(40.0f), 0, {0, -1.5f, 0});
    add_light(s, {0.0f, 0.3f, -5.0f}, glm::vec3(4.0f));
    add_light(s, {3.2f, 0.3f, -1.0f}, glm::vec3(4.0f));  // 72 degrees off the view axis: outside the frame
    scene::Camera cam;
    s.cameras.push_back(cam);
    scene::Node cn;
    cn.name = "camera";
    cn.camera = 0;
    s.nodes.push_back(cn);
    FigureRenderer fr(device, jobs, s, 6.0f);
    const View v{{0, 0.3, 0}, {0, 0.3, -5}, 50.0};
    std::vector<std::vector<std::uint8_t>> imgs;
    std::vector<std::string> cols;
    for (float g : {0.0f, 0.5f, 0.9f}) {
      imgs.push_back(fr.render(v, {"", 0.15f, g, scene::PhaseMode::exact}));
      cols.push_back(fmt::format("g = {} (exact HG), kt = 0.15/m", g));
    }
    compose(out + "/fig08_glows.png", "fig 8: glows around lights in and out of view", cols, {}, imgs);
  }
  {  // Figure 9: a sphere, diffuse only and specular only, in clear air / g = 0 / g = 0.9.
    scene::SceneData s;
    s.materials.push_back(material({0.8f, 0.8f, 0.8f}, 0.0f, 1.0f));   // diffuse only (ks = 0)
    s.materials.push_back(material({0.8f, 0.8f, 0.8f}, 1.0f, 0.35f));  // specular only (kd = 0)
    add_mesh_node(s, uv_sphere(1.0f, 64, 32), 0, {-1.3f, 0, 0});
    add_mesh_node(s, uv_sphere(1.0f, 64, 32), 1, {1.3f, 0, 0});
    add_light(s, {0.0f, 2.5f, 2.5f}, glm::vec3(12.0f));
    s.cameras.push_back(scene::Camera{});
    scene::Node cn;
    cn.name = "camera";
    cn.camera = 0;
    s.nodes.push_back(cn);
    FigureRenderer fr(device, jobs, s, 3.0f);
    const View v{{0, 0.4, 6.0}, {0, 0, 0}, 40.0};
    std::vector<std::vector<std::uint8_t>> imgs;
    const std::vector<MediumSetting> settings = {{"clear air", 0.0f, 0.0f, scene::PhaseMode::exact},
                                                 {"kt = 0.25/m, g = 0", 0.25f, 0.0f, scene::PhaseMode::exact},
                                                 {"kt = 0.25/m, g = 0.9", 0.25f, 0.9f, scene::PhaseMode::exact}};
    std::vector<std::string> cols;
    for (const auto& m : settings) {
      imgs.push_back(fr.render(v, m));
      cols.push_back(m.label + " (left diffuse, right specular)");
    }
    compose(out + "/fig09_sphere.png", "fig 9: diffuse (left) and specular (right) spheres", cols, {}, imgs);
  }
  {  // Back-lit and side-lit spheres: most of what the camera sees faces away from the light (θs > π/2),
     // where only the airlight scattered onto the surface lights it, and the Phong lobe points away too.
    const std::vector<MediumSetting> settings = {{"kt = 0.25/m, g = 0", 0.25f, 0.0f, scene::PhaseMode::exact},
                                                 {"kt = 0.25/m, g = 0.6", 0.25f, 0.6f, scene::PhaseMode::exact},
                                                 {"kt = 0.25/m, g = -0.6", 0.25f, -0.6f, scene::PhaseMode::exact}};
    const View v{{0, 0.4, 6.0}, {0, 0, 0}, 40.0};
    std::vector<std::vector<std::uint8_t>> imgs;
    // Behind the spheres (slightly above the view axis), then level with them on the right.
    for (const glm::vec3 light : {glm::vec3(0.0f, 0.6f, -3.0f), glm::vec3(4.0f, 0.3f, 0.0f)}) {
      scene::SceneData s;
      s.materials.push_back(material({0.8f, 0.8f, 0.8f}, 0.0f, 1.0f));   // diffuse only
      s.materials.push_back(material({0.8f, 0.8f, 0.8f}, 1.0f, 0.35f));  // specular only
      add_mesh_node(s, uv_sphere(1.0f, 64, 32), 0, {-1.3f, 0, 0});
      add_mesh_node(s, uv_sphere(1.0f, 64, 32), 1, {1.3f, 0, 0});
      add_light(s, light, glm::vec3(12.0f));
      s.cameras.push_back(scene::Camera{});
      scene::Node cn;
      cn.name = "camera";
      cn.camera = 0;
      s.nodes.push_back(cn);
      FigureRenderer fr(device, jobs, s, 3.0f);
      for (const auto& m : settings) imgs.push_back(fr.render(v, m));
    }
    std::vector<std::string> cols;
    for (const auto& m : settings) cols.push_back(m.label + " (left diffuse, right specular)");
    compose(out + "/fig13_backlit_sidelit.png", "spheres lit from behind (top) and from the side (bottom)", cols,
            {"light behind", "light at right"}, imgs);
  }
  {  // Figures 11 and 12: the pavilion.
    const scene::CameraPath path = scene::pavilion_camera_path();
    const scene::CameraPathSampler sampler(path);
    const auto sample = sampler.sample(path.start_time_s());
    const glm::dvec3 fwd = sample.orientation * glm::dvec3(0, 0, -1);
    const View v{sample.position_m, sample.position_m + fwd, 60.0};
    FigureRenderer fr(device, jobs, scene::build_pavilion(1), 8.0f);
    std::vector<std::vector<std::uint8_t>> imgs;
    std::vector<std::string> cols;
    for (float kt : {0.0f, 0.05f, 0.2f}) {
      imgs.push_back(fr.render(v, {"", kt, 0.0f, scene::PhaseMode::legendre}));
      cols.push_back(fmt::format("kt = {}/m, g = 0", kt));
    }
    compose(out + "/fig11_pavilion_density.png", "fig 11: pavilion, fog density", cols, {}, imgs);
    imgs.clear();
    cols.clear();
    for (const auto& m : std::vector<MediumSetting>{{"clear air", 0.0f, 0.0f, scene::PhaseMode::legendre},
                                                    {"kt = 0.06/m, g = 0", 0.06f, 0.0f, scene::PhaseMode::legendre},
                                                    {"kt = 0.06/m, g = 0.75", 0.06f, 0.75f, scene::PhaseMode::exact}}) {
      imgs.push_back(fr.render(v, m));
      cols.push_back(m.label);
    }
    compose(out + "/fig12_pavilion_anisotropy.png", "fig 12: pavilion, anisotropy", cols, {}, imgs);
  }
  return 0;
}

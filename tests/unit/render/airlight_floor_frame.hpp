// The airlight pass test frame, shared by the null-device test and the GL test: a floor under two
// lights in fog with sky above the horizon, rendered through the whole Renderer, and the CPU
// references of each of its pixels (the ray through the pixel centre meets the plane y = 0).
#pragma once

#include <cstring>

#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/airlight_tables.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/format.hpp"
#include "brume/scene/camera_path.hpp"

namespace brume::test {

inline constexpr std::uint32_t kFloorW = 64, kFloorH = 36;
inline constexpr double kFloorHalfSize = 300.0;  // metres: the floor's edge, beyond it sky

struct FloorCase {
  const char* name;
  glm::vec3 kt;
  glm::vec3 albedo;
  float g;
  scene::PhaseMode mode;
  int order;
};

// Grey and coloured media, Legendre and exact phase, g across the forward range.
inline const FloorCase kFloorCases[] = {
    {"grey, Legendre N=7, g=0.5", glm::vec3(0.08f), glm::vec3(1.0f), 0.5f, scene::PhaseMode::legendre, 7},
    {"coloured kt and albedo, Legendre N=7, g=0.3", {0.05f, 0.08f, 0.12f}, {1.0f, 0.9f, 0.8f}, 0.3f,
     scene::PhaseMode::legendre, 7},
    {"grey, exact HG g=0.8", glm::vec3(0.1f), glm::vec3(1.0f), 0.8f, scene::PhaseMode::exact, 7},
};

// `extra_lights` more point lights on a ring 8..20 m ahead, 1..3 m up (frames with more lights than one
// uniform block held); `sky`: a bright Sky component (the core draws it where nothing was drawn).
inline scene::SceneData floor_scene(int extra_lights = 0, bool sky = false) {
  scene::SceneData s;
  scene::Material m;
  m.name = "floor";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);  // 204/255: exact in the RGBA8 G-buffer
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.5f;  // ks = 0.04 (1 - 0.5) = 0.02, n = 2 / 0.5^4 - 2 = 30
  s.materials.push_back(m);
  scene::Primitive p;
  const auto r = static_cast<float>(kFloorHalfSize);
  p.positions = {{-r, 0, -r}, {r, 0, -r}, {r, 0, r}, {-r, 0, r}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  p.material = 0;
  s.meshes.push_back({"floor", {p}});
  scene::Node floor;
  floor.name = "floor";
  floor.mesh = 0;
  s.nodes.push_back(floor);
  const glm::vec3 pos[2] = {{1.0f, 1.5f, -6.0f}, {-3.0f, 3.0f, -15.0f}};
  const glm::vec3 inten[2] = {{2.0f, 1.5f, 1.0f}, {5.0f, 5.0f, 5.0f}};
  for (int i = 0; i < 2 + extra_lights; ++i) {
    const float a = 0.6f * static_cast<float>(i);
    const glm::vec3 at = i < 2 ? pos[i] : glm::vec3(6.0f * std::sin(a), 1.0f + static_cast<float>(i % 3), -8.0f - 0.5f * static_cast<float>(i));
    const glm::vec3 in = i < 2 ? inten[i] : glm::vec3(0.3f + 0.05f * static_cast<float>(i % 5), 0.4f, 0.5f);
    s.lights.push_back({"l", scene::PointLight{in, 0.0f, {}}});
    scene::Node n;
    n.name = "light";
    n.local.translation_m = at;
    n.light = i;
    s.nodes.push_back(n);
  }
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  s.media.push_back(scene::ParticipatingMedium{});
  if (sky) s.sky = scene::Sky{{0.4f, 0.6f, 1.0f}, {1.0f, 1.0f, 1.0f}};
  return s;
}

// Small tables for comparisons of two frames that build the same ones (GL against null, thread
// counts): what they check is the plumbing, not the tables' accuracy, and full-size tables cost
// most of those tests' time under the sanitizers.
inline constexpr airlight::AirlightModuleDesc kSmallTables{.h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3};

// One device's renderer over the floor scene, the camera 2 m above the floor looking at the lights.
class FloorFrame {
 public:
  static constexpr glm::dvec3 kEye{0.0, 2.0, 0.0};

  // `module` sizes the module's tables; tests that compare against tables_for() keep the default.
  FloorFrame(rhi::Device& device, jobs::JobSystem& jobs, int extra_lights = 0, bool sky = false,
             const airlight::AirlightModuleDesc& module = {})
      : device_(device), scene_(floor_scene(extra_lights, sky)) {
    REQUIRE(gpu_.upload(device, scene_).ok());
    auto inst = render::spawn_scene(scene_, registry_);
    REQUIRE(inst.ok());
    inst_ = *inst;
    auto r = render::Renderer::create(device, jobs, gpu_, {.width = kFloorW, .height = kFloorH});
    REQUIRE(r.ok());
    renderer_ = std::move(*r);
    REQUIRE(renderer_->add_module(std::make_unique<airlight::AirlightModule>(module)).ok());
    auto& tr = registry_.get<scene::Transform>(inst_.camera);
    tr.translation_m = glm::vec3(kEye);
    tr.rotation = glm::quat(scene::look_at_rotation(kEye, {0.0, 0.5, -10.0}));
  }

  // Renders `c` and returns the SceneColor texture as floats, 4 per pixel, rows from the bottom.
  std::vector<float> render(const FloorCase& c) {
    auto& m = registry_.get<scene::ParticipatingMedium>(inst_.media.front());
    m.extinction_per_m = c.kt;
    m.albedo = c.albedo;
    m.g = c.g;
    m.phase_mode = c.mode;
    m.legendre_order = c.order;
    REQUIRE(render::update_world_transforms(registry_).ok());
    REQUIRE(render::extract_frame(registry_, {inst_.camera, kFloorW, kFloorH, 0, 0.0}, view_).ok());
    REQUIRE(renderer_->render(registry_, view_).ok());
    const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
    REQUIRE(color != nullptr);
    const std::uint64_t id = renderer_->graph().resource(color->color).backend_id;
    auto bytes = device_.read_texture(render::texture_of(id));
    REQUIRE(bytes.ok());
    std::vector<float> out(std::size_t{kFloorW} * kFloorH * 4);
    if (bytes->size() == out.size() * sizeof(float)) {  // rgba32f
      std::memcpy(out.data(), bytes->data(), bytes->size());
      return out;
    }
    REQUIRE(bytes->size() == std::size_t{kFloorW} * kFloorH * 8);  // rgba16f
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rhi::half_to_float(half[i]);
    return out;
  }

  [[nodiscard]] const render::Renderer& renderer() const { return *renderer_; }
  [[nodiscard]] const render::FrameView& view() const { return view_; }

  // The medium, lights and pixel inputs of the last rendered frame, for the CPU references.
  [[nodiscard]] airlight::Medium medium(const FloorCase& c) const {
    airlight::Medium medium;
    medium.kt = {c.kt.x, c.kt.y, c.kt.z};
    medium.albedo = {c.albedo.x, c.albedo.y, c.albedo.z};
    medium.phase = {c.mode == scene::PhaseMode::exact ? airlight::PhaseMode::kExact : airlight::PhaseMode::kLegendre,
                    c.g, c.order};
    return medium;
  }
  [[nodiscard]] std::vector<airlight::PointLightSample> lights() const {
    std::vector<airlight::PointLightSample> lights;
    for (std::size_t i = 0; i < view_.point_lights.size(); ++i) {
      const glm::vec3 p = view_.point_lights.position_m[i], I = view_.point_lights.intensity_w_per_sr[i];
      lights.push_back({{p.x, p.y, p.z}, {I.x, I.y, I.z}});
    }
    return lights;
  }
  // The ray through the centre of pixel (x, y) (rows from the bottom), from the camera position.
  [[nodiscard]] airlight::PixelInput pixel(std::uint32_t x, std::uint32_t y) const {
    // The G-buffer stores ks as a half float: the reference uses the stored value.
    const double ks = rhi::half_to_float(rhi::float_to_half(0.02f));
    const glm::dmat4 inv(view_.camera.inv_view_proj);
    const glm::dvec2 ndc((x + 0.5) / kFloorW * 2.0 - 1.0, (y + 0.5) / kFloorH * 2.0 - 1.0);
    const glm::dvec4 far = inv * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(far) / far.w - kEye);
    airlight::PixelInput px;
    px.eye = kEye;
    px.view_dir = dir;
    const double t = dir.y < 0.0 ? -kEye.y / dir.y : 0.0;
    const glm::dvec3 hit = kEye + t * dir;
    px.hit = dir.y < 0.0 && std::abs(hit.x) < kFloorHalfSize && std::abs(hit.z) < kFloorHalfSize;
    if (px.hit) {
      px.depth = t;
      px.normal = {0.0, 1.0, 0.0};
      px.kd = {0.8, 0.8, 0.8};
      px.ks = {ks, ks, ks};
      px.phong_n = 30.0;
    }
    return px;
  }
  // The tables the module builds (same sizes, same code), for pixel_radiance_tabulated.
  [[nodiscard]] static airlight::AirlightTables tables_for(const FloorCase& c, jobs::JobSystem& jobs) {
    airlight::AirlightTablesDesc d;
    d.legendre = c.mode != scene::PhaseMode::exact;
    d.exact = c.mode == scene::PhaseMode::exact;
    d.exact_g = c.g;
    return airlight::build_airlight_tables(d, jobs::ParallelFor(jobs));
  }

 private:
  rhi::Device& device_;
  scene::SceneData scene_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  render::FrameView view_;
};

}  // namespace brume::test

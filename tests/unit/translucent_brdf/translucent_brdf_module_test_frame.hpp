// The translucent-brdf pass test frame, shared by the null-device suite and the GL suite: a flat
// translucent floor (y = 0) seen from 1.2 m, lit by one light, rendered through the whole Renderer
// with TranslucentBrdfModule, and the double-precision geometry of each pixel for the references.
//
// The floor's medium is a scaled-up one (zr 2.7..3.8 cm, 1/sigma_tr 6..9 cm) so that the dipole
// spans many pixels of the 160x90 frame (1.6 cm at its centre): the image-space gather is
// exercised, not one texel.
#pragma once

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/format.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"

namespace brume::test {

inline constexpr std::uint32_t kTbrdfW = 160, kTbrdfH = 90;
inline constexpr double kTbrdfFloorHalf = 3.0;  // metres

inline scene::TranslucentMaterial tbrdf_floor_medium() {
  scene::TranslucentMaterial t;
  t.sigma_s_reduced_per_m = {25.0f, 30.0f, 35.0f};
  t.sigma_a_per_m = {1.5f, 2.0f, 2.5f};
  t.ior = 1.3f;
  return t;
}

// shadowed_lamp: low_point with a 256^2 shadow cube and an opaque 12 cm card 12 cm under the lamp,
// whose shadow falls on the floor.
enum class TbrdfLight { overhead_sun, low_point, shadowed_lamp };

// `translucent`: the floor has the medium (else it is opaque); `opaque_box`: an opaque cube on the floor.
inline scene::SceneData tbrdf_floor_scene(TbrdfLight light, bool translucent = true) {
  scene::SceneData s;
  scene::Material m;
  m.name = "floor";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.5f;
  if (translucent) m.translucent = tbrdf_floor_medium();
  s.materials.push_back(m);
  scene::Primitive p;
  const auto r = static_cast<float>(kTbrdfFloorHalf);
  p.positions = {{-r, 0, -r}, {r, 0, -r}, {r, 0, r}, {-r, 0, r}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  p.material = 0;
  s.meshes.push_back({"floor", {p}});
  scene::Node floor;
  floor.name = "floor";
  floor.mesh = 0;
  s.nodes.push_back(floor);
  scene::Node ln;
  ln.name = "light";
  ln.light = 0;
  if (light == TbrdfLight::overhead_sun) {
    s.lights.push_back({"sun", scene::DirectionalLight{glm::vec3(2.0f, 1.5f, 1.0f), 0.0f, {}}});
    // -Z (the travel direction) turned onto -Y: straight down.
    ln.local.rotation = glm::angleAxis(-1.57079632679f, glm::vec3(1, 0, 0));
  } else {
    const bool shadowed = light == TbrdfLight::shadowed_lamp;
    s.lights.push_back({"lamp", scene::PointLight{glm::vec3(0.6f, 0.5f, 0.4f), 0.0f, {shadowed, 256}}});
    ln.local.translation_m = glm::vec3(0.15f, 0.25f, -0.9f);
    if (shadowed) {
      scene::Material card;
      card.name = "card";
      card.base_color_factor = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
      s.materials.push_back(card);
      scene::Primitive c;
      c.positions = {{0.09f, 0.13f, -0.96f}, {0.21f, 0.13f, -0.96f}, {0.21f, 0.13f, -0.84f}, {0.09f, 0.13f, -0.84f}};
      c.normals.assign(4, glm::vec3(0, 1, 0));
      c.indices = {0, 2, 1, 0, 3, 2};
      c.material = 1;
      s.meshes.push_back({"card", {c}});
      scene::Node cn;
      cn.name = "card";
      cn.mesh = 1;
      s.nodes.push_back(cn);
    }
  }
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  return s;
}

// A closed box (24 vertices, counter-clockwise seen from outside) of half extents h centred at c.
inline scene::Primitive tbrdf_box(glm::vec3 c, glm::vec3 h, int material) {
  scene::Primitive p;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (const float sign : {1.0f, -1.0f}) {
      const glm::vec3 n = sign * axes[a];
      const glm::vec3 u = axes[(a + 1) % 3] * (sign * h[(a + 1) % 3]);
      const glm::vec3 v = axes[(a + 2) % 3] * h[(a + 2) % 3];  // u x v along n
      const glm::vec3 f = c + n * h[a];
      const auto base = static_cast<std::uint32_t>(p.positions.size());
      for (const glm::vec3 q : {f - u - v, f + u - v, f + u + v, f - u + v}) {
        p.positions.push_back(q);
        p.normals.push_back(n);
      }
      for (const std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(base + i);
    }
  p.material = material;
  return p;
}

// The Lcr frame: a translucent slab of the floor's medium, kTbrdfSlabHalf x kTbrdfSlabHalf x `thickness`
// metres centred at the origin with its faces on z = +-thickness/2, seen from kTbrdfSlabEye on +z, lit
// from behind by one directional light travelling along +z (irradiance kTbrdfSlabSun on a plane facing it).
// `card`: an opaque card behind the slab (z = -0.3 m) over x > 0, whose shadow (a 512^2 map) falls
// on the back face's x > 0 half.
inline constexpr double kTbrdfSlabHalf = 0.6;
inline constexpr glm::dvec3 kTbrdfSlabEye{0.0, 0.0, 1.5};
inline constexpr glm::dvec3 kTbrdfSlabSun{2.0, 1.5, 1.0};
inline scene::SceneData tbrdf_slab_scene(double thickness, bool card = false) {
  scene::SceneData s;
  scene::Material m;
  m.name = "slab";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.translucent = tbrdf_floor_medium();
  s.materials.push_back(m);
  const auto h = static_cast<float>(kTbrdfSlabHalf);
  s.meshes.push_back({"slab", {tbrdf_box({0, 0, 0}, {h, h, static_cast<float>(thickness / 2)}, 0)}});
  scene::Node slab;
  slab.name = "slab";
  slab.mesh = 0;
  s.nodes.push_back(slab);
  if (card) {
    scene::Material cm;
    cm.name = "card";
    cm.base_color_factor = glm::vec4(0.2f, 0.2f, 0.2f, 1.0f);
    s.materials.push_back(cm);
    s.meshes.push_back({"card", {tbrdf_box({0.5f, 0, -0.3f}, {0.5f, 1.0f, 0.01f}, 1)}});
    scene::Node cn;
    cn.name = "card";
    cn.mesh = 1;
    s.nodes.push_back(cn);
  }
  scene::Node ln;
  ln.name = "light";
  ln.light = 0;
  s.lights.push_back({"sun", scene::DirectionalLight{glm::vec3(kTbrdfSlabSun), 0.0f, {card, 512}}});
  // -Z (the travel direction) turned onto +Z.
  ln.local.rotation = glm::angleAxis(3.14159265359f, glm::vec3(0, 1, 0));
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  return s;
}

class TbrdfFrame {
 public:
  static constexpr glm::dvec3 kEye{0.0, 1.2, 0.0};
  static constexpr glm::dvec3 kTarget{0.0, 0.0, -1.0};

  TbrdfFrame(rhi::Device& device, jobs::JobSystem& jobs, TbrdfLight light, bool translucent = true,
             std::uint32_t width = kTbrdfW, std::uint32_t height = kTbrdfH)
      : TbrdfFrame(device, jobs, tbrdf_floor_scene(light, translucent), kEye, kTarget, width, height) {}

  // Any scene with a camera node named "camera", seen from `eye` towards `target`.
  TbrdfFrame(rhi::Device& device, jobs::JobSystem& jobs, scene::SceneData scene, glm::dvec3 eye, glm::dvec3 target,
             std::uint32_t width = kTbrdfW, std::uint32_t height = kTbrdfH)
      : device_(device), scene_(std::move(scene)), width_(width), height_(height), eye_(eye) {
    REQUIRE(gpu_.upload(device, scene_).ok());
    auto inst = render::spawn_scene(scene_, registry_);
    REQUIRE(inst.ok());
    inst_ = *inst;
    auto r = render::Renderer::create(device, jobs, gpu_, {.width = width, .height = height});
    REQUIRE(r.ok());
    renderer_ = std::move(*r);
    auto module = std::make_unique<translucent_brdf::TranslucentBrdfModule>();
    module_ = module.get();
    REQUIRE(renderer_->add_module(std::move(module)).ok());
    auto& tr = registry_.get<scene::Transform>(inst_.camera);
    tr.translation_m = glm::vec3(eye);
    tr.rotation = glm::quat(scene::look_at_rotation(eye, target));
  }

  translucent_brdf::TranslucentBrdfModule& module() { return *module_; }
  ecs::Registry& registry() { return registry_; }
  [[nodiscard]] const render::Renderer& renderer() const { return *renderer_; }
  [[nodiscard]] const render::FrameView& view() const { return view_; }

  // Renders a frame and returns SceneColor as floats, 4 per pixel, rows from the bottom.
  std::vector<float> render() {
    REQUIRE(render::update_world_transforms(registry_).ok());
    REQUIRE(render::extract_frame(registry_, {inst_.camera, width_, height_, 0, 0.0}, view_).ok());
    const auto st = renderer_->render(registry_, view_);
    INFO((st ? std::string() : st.error().message));
    REQUIRE(st.ok());
    const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
    REQUIRE(color != nullptr);
    const std::uint64_t id = renderer_->graph().resource(color->color).backend_id;
    auto bytes = device_.read_texture(render::texture_of(id));
    REQUIRE(bytes.ok());
    std::vector<float> out(std::size_t{width_} * height_ * 4);
    if (bytes->size() == out.size() * sizeof(float)) {
      std::memcpy(out.data(), bytes->data(), bytes->size());
      return out;
    }
    REQUIRE(bytes->size() == out.size() * 2);
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rhi::half_to_float(half[i]);
    return out;
  }

  // Names of the passes of the last frame, in declaration order.
  [[nodiscard]] std::vector<std::string> pass_names() const {
    std::vector<std::string> names;
    for (std::uint32_t i = 0; i < renderer_->graph().pass_count(); ++i)
      names.emplace_back(renderer_->graph().pass(i).name);
    return names;
  }

  // The world ray through window position (sx, sy) (pixels, rows from the bottom), in double.
  [[nodiscard]] glm::dvec3 ray_dir(double sx, double sy) const {
    const glm::dmat4 inv(view_.camera.inv_view_proj);
    const glm::dvec4 far = inv * glm::dvec4(sx / width_ * 2.0 - 1.0, sy / height_ * 2.0 - 1.0, 1.0, 1.0);
    return glm::normalize(glm::dvec3(far) / far.w - eye_);
  }
  // Where that ray meets the floor plane (y = 0), if it does within the floor.
  [[nodiscard]] std::optional<glm::dvec3> floor_hit(double sx, double sy) const {
    const glm::dvec3 d = ray_dir(sx, sy);
    if (d.y >= 0.0) return std::nullopt;
    const glm::dvec3 hit = eye_ + d * (-eye_.y / d.y);
    if (std::abs(hit.x) >= kTbrdfFloorHalf || std::abs(hit.z) >= kTbrdfFloorHalf) return std::nullopt;
    return hit;
  }
  // The window position (pixels) of a world point, if in front of the camera.
  [[nodiscard]] std::optional<glm::dvec2> project(const glm::dvec3& x) const {
    const glm::dvec4 clip = glm::dmat4(view_.camera.view_proj) * glm::dvec4(x, 1.0);
    if (clip.w <= 0.0) return std::nullopt;
    return glm::dvec2((clip.x / clip.w * 0.5 + 0.5) * width_, (clip.y / clip.w * 0.5 + 0.5) * height_);
  }
  [[nodiscard]] std::uint32_t width() const { return width_; }
  [[nodiscard]] std::uint32_t height() const { return height_; }

 private:
  rhi::Device& device_;
  scene::SceneData scene_;
  std::uint32_t width_, height_;
  glm::dvec3 eye_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  translucent_brdf::TranslucentBrdfModule* module_ = nullptr;
  render::FrameView view_;
};

}  // namespace brume::test

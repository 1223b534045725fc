// The SSLPV frame shared by the null-device and GL tests: a translucent block in an LpvVolume on an
// opaque floor, one point light, the camera on the side opposite to the light (it sees the light
// that went through the block), rendered through the whole Renderer; readbacks of the module's grids.
#pragma once

#include <catch2/catch.hpp>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <memory>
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
#include "brume/sslpv/sslpv_module.hpp"

namespace brume::test {

inline constexpr std::uint32_t kSslpvW = 160, kSslpvH = 90;
inline constexpr glm::vec3 kBlockHalf{0.3f, 0.25f, 0.2f};
inline constexpr glm::vec3 kBlockCentre{0.0f, 0.3f, 0.0f};
inline constexpr glm::vec3 kLightPos{0.4f, 0.9f, 1.6f};
inline constexpr glm::vec3 kLightI{3.0f, 2.5f, 2.0f};
inline constexpr float kBlockEta = 1.4f;

// Outward-facing box, 4 vertices per face.
inline scene::Primitive box_primitive(glm::vec3 h, std::int32_t material) {
  scene::Primitive p;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (const float sgn : {1.0f, -1.0f}) {
      const glm::vec3 n = sgn * axes[a];
      // (u, v, n) right-handed: counter-clockwise seen from outside.
      const glm::vec3 u = axes[(a + 1) % 3], v = sgn * axes[(a + 2) % 3];
      const auto base = static_cast<std::uint32_t>(p.positions.size());
      for (const glm::vec2 q : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        p.positions.push_back(h * (n + q.x * u + q.y * v));
        p.normals.push_back(n);
      }
      p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  p.material = material;
  return p;
}

inline constexpr glm::vec3 kSunE{2.0f, 1.5f, 1.0f};

// `directional`: a sun shining straight down (irradiance kSunE) instead of the point light.
inline scene::SceneData sslpv_scene(bool with_volume = true, bool directional = false) {
  scene::SceneData s;
  scene::Material floor;
  floor.name = "floor";
  floor.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  floor.metallic_factor = 0.0f;
  floor.roughness_factor = 0.8f;
  s.materials.push_back(floor);
  scene::Material jade = floor;
  jade.name = "jade";
  jade.base_color_factor = glm::vec4(0.3f, 0.6f, 0.4f, 1.0f);
  scene::TranslucentMaterial t;
  t.ior = kBlockEta;
  t.sigma_a_per_m = {2.0f, 1.0f, 3.0f};
  t.sigma_s_reduced_per_m = {12.0f, 12.0f, 12.0f};
  jade.translucent = t;
  s.materials.push_back(jade);
  scene::Primitive fl;
  fl.positions = {{-3, 0, -3}, {3, 0, -3}, {3, 0, 3}, {-3, 0, 3}};
  fl.normals.assign(4, glm::vec3(0, 1, 0));
  fl.indices = {0, 2, 1, 0, 3, 2};
  fl.material = 0;
  s.meshes.push_back({"floor", {fl}});
  s.meshes.push_back({"block", {box_primitive(kBlockHalf, 1)}});
  scene::Node n0;
  n0.name = "floor";
  n0.mesh = 0;
  s.nodes.push_back(n0);
  scene::Node n1;
  n1.name = "block";
  n1.mesh = 1;
  n1.local.translation_m = kBlockCentre;
  s.nodes.push_back(n1);
  scene::Node nl;
  nl.name = "light";
  nl.light = 0;
  if (directional) {
    s.lights.push_back({"sun", scene::DirectionalLight{kSunE, 0.0f, {}}});
    // Local -Z turned to world -Y.
    nl.local.rotation = glm::angleAxis(-1.5707963267948966f, glm::vec3(1.0f, 0.0f, 0.0f));
  } else {
    s.lights.push_back({"key", scene::PointLight{kLightI, 0.0f, {}}});
    nl.local.translation_m = kLightPos;
  }
  s.nodes.push_back(nl);
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  if (with_volume) {
    scene::LpvVolume v;
    v.bounds_min_m = {-0.5f, 0.0f, -0.5f};
    v.bounds_max_m = {0.5f, 1.0f, 0.5f};
    v.resolution[0] = v.resolution[1] = v.resolution[2] = 16;
    v.propagation_iterations = 8;
    s.lpv_volumes.push_back(v);
  }
  return s;
}

// One device's renderer over sslpv_scene (with or without the module), camera behind the block.
class SslpvFrame {
 public:
  SslpvFrame(rhi::Device& device, jobs::JobSystem& jobs, bool with_module = true, bool with_volume = true,
             bool directional = false)
      : SslpvFrame(device, jobs, sslpv_scene(with_volume, directional), with_module) {}
  // Any scene (sslpv_scene changed by the caller), the same camera.
  SslpvFrame(rhi::Device& device, jobs::JobSystem& jobs, scene::SceneData scene, bool with_module = true)
      : device_(device), scene_(std::move(scene)) {
    REQUIRE(gpu_.upload(device, scene_).ok());
    auto inst = render::spawn_scene(scene_, registry_);
    REQUIRE(inst.ok());
    inst_ = *inst;
    auto r = render::Renderer::create(device, jobs, gpu_, {.width = kSslpvW, .height = kSslpvH});
    REQUIRE(r.ok());
    renderer_ = std::move(*r);
    if (with_module) {
      auto m = std::make_unique<sslpv::SslpvModule>();
      module_ = m.get();
      const Status st = renderer_->add_module(std::move(m));
      INFO((st.ok() ? std::string() : st.error().message));
      REQUIRE(st.ok());
    }
    auto& tr = registry_.get<scene::Transform>(inst_.camera);
    const glm::dvec3 eye{-0.5, 0.8, -1.6};
    tr.translation_m = glm::vec3(eye);
    tr.rotation = glm::quat(scene::look_at_rotation(eye, {0.0, 0.3, 0.0}));
  }

  // Renders and returns SceneColor as floats, 4 per pixel, rows from the bottom.
  std::vector<float> render() {
    REQUIRE(render::update_world_transforms(registry_).ok());
    REQUIRE(render::extract_frame(registry_, {inst_.camera, kSslpvW, kSslpvH, 0, 0.0}, view_).ok());
    const Status st = renderer_->render(registry_, view_);
    INFO((st.ok() ? std::string() : st.error().message));
    REQUIRE(st.ok());
    const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
    REQUIRE(color != nullptr);
    return read_floats(renderer_->graph().resource(color->color).backend_id, std::size_t{kSslpvW} * kSslpvH * 4);
  }
  // The G-buffer's normal texture of the last frame (w = surface id).
  std::vector<float> normals() {
    const auto* gb = renderer_->graph().blackboard().find<render::SceneGBuffer>();
    REQUIRE(gb != nullptr);
    return read_floats(renderer_->graph().resource(gb->normal).backend_id, std::size_t{kSslpvW} * kSslpvH * 4);
  }
  // The whole grid buffer (SSLPV_ARRAYS padded arrays).
  std::vector<float> grids() {
    REQUIRE(module_ != nullptr);
    auto bytes = device_.read_buffer(module_->grid_buffer());
    REQUIRE(bytes.ok());
    std::vector<float> out(bytes->size() / sizeof(float));
    std::memcpy(out.data(), bytes->data(), out.size() * sizeof(float));
    return out;
  }
  std::vector<std::string> pass_names() const {
    std::vector<std::string> names;
    for (std::uint32_t i = 0; i < renderer_->graph().pass_count(); ++i)
      names.emplace_back(renderer_->graph().pass(i).name);
    return names;
  }
  [[nodiscard]] sslpv::SslpvModule& module() { return *module_; }
  [[nodiscard]] render::Renderer& renderer() { return *renderer_; }
  [[nodiscard]] const render::FrameView& view() const { return view_; }
  [[nodiscard]] rhi::Device& device() { return device_; }

  std::vector<float> read_floats(std::uint64_t backend_id, std::size_t count) {
    auto bytes = device_.read_texture(render::texture_of(backend_id));
    REQUIRE(bytes.ok());
    std::vector<float> out(count);
    if (bytes->size() == count * sizeof(float)) {
      std::memcpy(out.data(), bytes->data(), bytes->size());
      return out;
    }
    REQUIRE(bytes->size() == count * 2);
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < count; ++i) out[i] = rhi::half_to_float(half[i]);
    return out;
  }

  // The frame's registry and entities (to move the block, node 1, or change the volume).
  ecs::Registry& registry() { return registry_; }
  [[nodiscard]] const render::SceneInstance& instance() const { return inst_; }

 private:
  rhi::Device& device_;
  scene::SceneData scene_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  sslpv::SslpvModule* module_ = nullptr;
  render::FrameView view_;
};

// One colour's 4 coefficient arrays of the grid at array base `base` (padded layout).
inline sslpv::LpvGrid grid_channel(const std::vector<float>& buf, sslpv::GridDims d, std::uint32_t base, int channel) {
  sslpv::LpvGrid g(d);
  const std::size_t pc = std::size_t{d.nx + 2} * (d.ny + 2) * (d.nz + 2);
  for (int k = 0; k < 4; ++k)
    std::memcpy(g.data(k), buf.data() + (base + 4 * static_cast<std::size_t>(channel) + static_cast<std::size_t>(k)) * pc,
                pc * sizeof(float));
  return g;
}

}  // namespace brume::test

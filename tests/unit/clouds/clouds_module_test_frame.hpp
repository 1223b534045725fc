// The clouds-module test frame, shared by the null-device suite and the GL suite: a box of cloud in
// front of the camera under a sun and a sky, an optional emissive wall behind it and an optional
// wall in front of part of it, rendered through the whole Renderer with the CloudsModule.
#pragma once

#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

#include <catch2/catch.hpp>
#include <glm/gtc/quaternion.hpp>

#include "brume/clouds/clouds_module.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/format.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/sky.hpp"

namespace brume::test {

inline constexpr std::uint32_t kCloudW = 160, kCloudH = 90;
// The cloud's box (m): 40 x 20 x 30, 30 to 60 m ahead of the camera at the origin looking along -z.
inline constexpr glm::vec3 kCloudMin{-20.0f, -10.0f, -60.0f};
inline constexpr glm::vec3 kCloudMax{20.0f, 10.0f, -30.0f};
inline constexpr std::uint32_t kCloudGrid[3] = {16, 8, 12};  // 2.5 m voxels
inline constexpr double kWallZ = -80.0;                      // the emissive wall behind the cloud

enum class CloudShape { uniform, soft_sphere };

struct CloudFrameSpec {
  CloudShape shape = CloudShape::soft_sphere;
  float extinction_per_m = 0.2f;  // kappa where the grid is 1
  float albedo = 0.99f;
  float g = 0.85f;
  glm::vec3 sun_irradiance{1.0f, 0.8f, 0.6f};
  glm::dvec3 sun_travel{0.3, -0.8, -0.52};  // normalised in the scene
  bool sky = true;
  glm::vec3 sky_zenith{0.05f, 0.1f, 0.3f}, sky_horizon{0.2f, 0.22f, 0.25f};
  bool cloud = true;
  bool back_wall = false;
  float back_wall_emission = 0.0f;
  bool front_wall = false;  // covers x in [0, 6] m at z = -10 (the right part of the cloud)
  glm::vec3 fog_extinction{0.0f};  // a ParticipatingMedium filling space when > 0
};

inline scene::DensityGrid cloud_test_grid(CloudShape shape) {
  scene::DensityGrid g;
  g.name = "cloud";
  for (int a = 0; a < 3; ++a) g.size[a] = kCloudGrid[a];
  g.values.resize(std::size_t{kCloudGrid[0]} * kCloudGrid[1] * kCloudGrid[2]);
  for (std::uint32_t z = 0; z < kCloudGrid[2]; ++z)
    for (std::uint32_t y = 0; y < kCloudGrid[1]; ++y)
      for (std::uint32_t x = 0; x < kCloudGrid[0]; ++x) {
        float v = 1.0f;
        if (shape == CloudShape::soft_sphere) {
          // An ellipsoid filling the box, density falling smoothly to 0 at its surface.
          const double u = (x + 0.5) / kCloudGrid[0] * 2.0 - 1.0, w = (y + 0.5) / kCloudGrid[1] * 2.0 - 1.0,
                       s = (z + 0.5) / kCloudGrid[2] * 2.0 - 1.0;
          const double r2 = u * u + w * w + s * s;
          v = static_cast<float>(std::max(0.0, 1.0 - r2));
        }
        g.values[g.index(x, y, z)] = v;
      }
  return g;
}

// A quad facing +z at depth z spanning [x0, x1] x [y0, y1], with its own material.
inline void add_wall(scene::SceneData& s, double z, float x0, float x1, float y0, float y1, glm::vec3 emission) {
  scene::Material m;
  m.name = "wall";
  m.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 1.0f;
  m.emissive_factor = emission;
  s.materials.push_back(m);
  scene::Primitive p;
  const auto zf = static_cast<float>(z);
  p.positions = {{x0, y0, zf}, {x1, y0, zf}, {x1, y1, zf}, {x0, y1, zf}};
  p.normals.assign(4, glm::vec3(0, 0, 1));
  p.indices = {0, 1, 2, 0, 2, 3};
  p.material = static_cast<std::int32_t>(s.materials.size() - 1);
  s.meshes.push_back({"wall", {p}});
  scene::Node n;
  n.name = "wall";
  n.mesh = static_cast<std::int32_t>(s.meshes.size() - 1);
  s.nodes.push_back(n);
}

inline scene::SceneData cloud_test_scene(const CloudFrameSpec& c) {
  scene::SceneData s;
  s.name = "cloud-test";
  if (c.back_wall) add_wall(s, kWallZ, -200.0f, 200.0f, -200.0f, 200.0f, glm::vec3(c.back_wall_emission));
  if (c.front_wall) add_wall(s, -10.0, 0.0f, 6.0f, -6.0f, 6.0f, glm::vec3(0.0f));
  s.lights.push_back({"sun", scene::DirectionalLight{c.sun_irradiance, 0.0f, {}}});
  scene::Node sun;
  sun.name = "sun";
  sun.light = 0;
  sun.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(0.0), glm::normalize(c.sun_travel)));
  s.nodes.push_back(sun);
  scene::Camera cam;
  cam.far_m = 500.0f;
  s.cameras.push_back(cam);
  scene::Node camera;
  camera.name = "camera";
  camera.camera = 0;
  s.nodes.push_back(camera);
  if (c.sky) s.sky = scene::Sky{c.sky_zenith, c.sky_horizon};
  if (c.fog_extinction != glm::vec3(0.0f)) {
    scene::ParticipatingMedium fog;
    fog.extinction_per_m = c.fog_extinction;
    s.media.push_back(fog);
  }
  if (c.cloud) {
    s.grids.push_back(cloud_test_grid(c.shape));
    scene::CloudVolume v;
    v.bounds_min_m = kCloudMin;
    v.bounds_max_m = kCloudMax;
    v.density_grid = 0;
    v.extinction_per_m = c.extinction_per_m;
    v.albedo = c.albedo;
    v.g = c.g;
    s.cloud_volumes.push_back(v);
  }
  return s;
}

// One device's renderer over the cloud scene; `with_module` false renders the frame without it.
class CloudFrame {
 public:
  // `before`: a module added ahead of the clouds module (e.g. one in the media stage).
  CloudFrame(rhi::Device& device, jobs::JobSystem& jobs, const CloudFrameSpec& spec, bool with_module = true,
             clouds::CloudsModuleDesc desc = {}, std::unique_ptr<render::RenderModule> before = nullptr)
      : device_(device), scene_(cloud_test_scene(spec)) {
    REQUIRE(gpu_.upload(device, scene_).ok());
    auto inst = render::spawn_scene(scene_, registry_);
    REQUIRE(inst.ok());
    inst_ = *inst;
    auto r = render::Renderer::create(device, jobs, gpu_, {.width = kCloudW, .height = kCloudH});
    REQUIRE(r.ok());
    renderer_ = std::move(*r);
    if (before) REQUIRE(renderer_->add_module(std::move(before)).ok());
    if (with_module) {
      const scene::SceneData* sd = &scene_;
      desc.density_grids = [sd](std::int32_t i) -> const scene::DensityGrid* {
        return i >= 0 && static_cast<std::size_t>(i) < sd->grids.size() ? &sd->grids[static_cast<std::size_t>(i)] : nullptr;
      };
      auto m = std::make_unique<clouds::CloudsModule>(std::move(desc));
      module_ = m.get();
      REQUIRE(renderer_->add_module(std::move(m)).ok());
    }
  }

  // Renders a frame and returns the SceneColor texture as floats, 4 per pixel, rows from the bottom.
  std::vector<float> render(std::uint64_t frame = 0) {
    REQUIRE(render::update_world_transforms(registry_).ok());
    REQUIRE(render::extract_frame(registry_, {inst_.camera, kCloudW, kCloudH, frame, 0.0}, view_).ok());
    const Status s = renderer_->render(registry_, view_);
    INFO((s.ok() ? std::string() : s.error().message));
    REQUIRE(s.ok());
    const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
    REQUIRE(color != nullptr);
    const std::uint64_t id = renderer_->graph().resource(color->color).backend_id;
    auto bytes = device_.read_texture(render::texture_of(id));
    REQUIRE(bytes.ok());
    std::vector<float> out(std::size_t{kCloudW} * kCloudH * 4);
    if (bytes->size() == out.size() * sizeof(float)) {
      std::memcpy(out.data(), bytes->data(), bytes->size());
      return out;
    }
    REQUIRE(bytes->size() == std::size_t{kCloudW} * kCloudH * 8);
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rhi::half_to_float(half[i]);
    return out;
  }

  // Renders until the module's first bake is drawn (it bakes on the job system).
  std::vector<float> render_baked() {
    (void)render(0);
    module_->wait_for_bake();
    return render(1);
  }

  [[nodiscard]] std::vector<std::string> passes() const {
    std::vector<std::string> out;
    for (std::uint32_t i : renderer_->graph().execution_order()) out.emplace_back(renderer_->graph().pass(i).name);
    return out;
  }

  // The view ray through the centre of pixel (x, y) (rows from the bottom), in double.
  [[nodiscard]] glm::dvec3 pixel_dir(std::uint32_t x, std::uint32_t y) const {
    const glm::dmat4 inv(view_.camera.inv_view_proj);
    const glm::dvec2 ndc((x + 0.5) / kCloudW * 2.0 - 1.0, (y + 0.5) / kCloudH * 2.0 - 1.0);
    const glm::dvec4 far = inv * glm::dvec4(ndc, 1.0, 1.0);
    return glm::normalize(glm::dvec3(far) / far.w - glm::dvec3(view_.camera.position_m));
  }

  [[nodiscard]] clouds::CloudsModule& module() { return *module_; }
  [[nodiscard]] ecs::Registry& registry() { return registry_; }
  [[nodiscard]] const render::SceneInstance& instance() const { return inst_; }
  [[nodiscard]] const scene::SceneData& scene() const { return scene_; }
  [[nodiscard]] const render::FrameView& view() const { return view_; }

 private:
  rhi::Device& device_;
  scene::SceneData scene_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  clouds::CloudsModule* module_ = nullptr;
  render::FrameView view_;
};

}  // namespace brume::test

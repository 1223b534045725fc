// The minimal host's loader and its FrameView filler.
#include "host_world.hpp"

#include <algorithm>
#include <cmath>

#include <brume/scene/camera_path.hpp>
#include <brume/scene/scene_error.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/matrix_inverse.hpp>

namespace minimal_host {

using namespace brume;

HostWorld host_world_from(const scene::SceneData& scene) {
  HostWorld w;
  w.entities.reserve(scene.nodes.size());
  for (const scene::Node& n : scene.nodes) {
    HostEntity e;
    const glm::mat4 local = scene::to_matrix(n.local);
    // SceneData stores parents first, so a parent's world matrix is final when its child reads it.
    e.world = n.parent >= 0 ? w.entities[static_cast<std::size_t>(n.parent)].world * local : local;
    e.mesh = n.mesh;
    if (n.camera >= 0) e.camera = scene.cameras[static_cast<std::size_t>(n.camera)];
    if (n.light >= 0) e.light = scene.lights[static_cast<std::size_t>(n.light)].value;
    w.entities.push_back(e);
  }
  if (!scene.media.empty()) w.fog = scene.media.front();
  w.sky = scene.sky;
  return w;
}

std::int32_t first_camera(const HostWorld& world) {
  for (std::size_t i = 0; i < world.entities.size(); ++i)
    if (world.entities[i].camera) return static_cast<std::int32_t>(i);
  return -1;
}

namespace {

// Lights shine along the entity's -Z (the FrameView's directions are unit, world, travel direction).
glm::vec3 travel(const glm::mat4& world) {
  const glm::vec3 d = -glm::vec3(world[2]);
  return d / glm::length(d);
}

}  // namespace

void fill_frame_view(const HostWorld& world, std::int32_t camera, std::uint32_t width, std::uint32_t height,
                     std::uint64_t frame, render::FrameView& out) {
  out.clear();
  out.frame = frame;
  const HostEntity& ce = world.entities[static_cast<std::size_t>(camera)];
  const scene::Camera& cam = *ce.camera;
  render::CameraView& c = out.camera;
  c.width = width;
  c.height = height;
  c.near_m = cam.near_m;
  c.far_m = cam.far_m;
  c.vertical_fov_rad = cam.vertical_fov_rad;
  const float aspect = cam.aspect_ratio > 0.0f ? cam.aspect_ratio : static_cast<float>(width) / static_cast<float>(height);
  c.view = glm::inverse(ce.world);
  c.proj = glm::perspective(cam.vertical_fov_rad, aspect, cam.near_m, cam.far_m);
  c.view_proj = c.proj * c.view;
  c.inv_view_proj = glm::inverse(c.view_proj);
  c.position_m = glm::vec3(ce.world[3]);

  for (const HostEntity& e : world.entities) {
    if (!e.light) continue;
    if (const auto* p = std::get_if<scene::PointLight>(&*e.light)) {
      out.point_lights.position_m.emplace_back(e.world[3]);
      out.point_lights.intensity_w_per_sr.push_back(p->intensity_w_per_sr);
      out.point_lights.range_m.push_back(p->range_m);
      out.point_lights.shadow.push_back(p->shadow);
    } else if (const auto* s = std::get_if<scene::SpotLight>(&*e.light)) {
      render::SpotLightColumns& sc = out.spot_lights;
      sc.position_m.emplace_back(e.world[3]);
      sc.direction.push_back(travel(e.world));
      sc.intensity_w_per_sr.push_back(s->intensity_w_per_sr);
      sc.range_m.push_back(s->range_m);
      sc.cos_inner.push_back(std::cos(s->inner_cone_rad));
      sc.cos_outer.push_back(std::cos(s->outer_cone_rad));
      sc.shadow.push_back(s->shadow);
    } else if (const auto* d = std::get_if<scene::DirectionalLight>(&*e.light)) {
      render::DirectionalLightColumns& dc = out.directional_lights;
      dc.direction.push_back(travel(e.world));
      dc.irradiance_w_per_m2.push_back(d->irradiance_w_per_m2);
      dc.angular_radius_rad.push_back(d->angular_radius_rad);
      dc.shadow.push_back(d->shadow);
    }
  }
  for (const HostEntity& e : world.entities) {
    if (e.mesh < 0) continue;
    out.draws.mesh.push_back(static_cast<std::uint32_t>(e.mesh));
    out.draws.world.push_back(e.world);
  }
  if (world.sky)
    out.sky = render::SkyView{true, world.sky->zenith_radiance_w_per_m2_sr, world.sky->horizon_radiance_w_per_m2_sr};
  if (world.fog) out.medium = render::MediumView{true, *world.fog};
}

}  // namespace minimal_host

namespace minimal_host {

void add_cloud_bank(scene::SceneData& scene) {
  glm::vec3 eye(0.0f), forward(0.0f, 0.0f, -1.0f);
  for (const scene::Node& n : scene.nodes)
    if (n.camera >= 0) {
      eye = n.local.translation_m;
      forward = n.local.rotation * glm::vec3(0.0f, 0.0f, -1.0f);
      break;
    }
  // Level with the ground, ahead of the camera, its floor 6 m above the eye.
  glm::vec3 ahead(forward.x, 0.0f, forward.z);
  ahead = glm::length(ahead) > 1e-3f ? glm::normalize(ahead) : glm::vec3(0.0f, 0.0f, -1.0f);
  const glm::vec3 centre = eye + 28.0f * ahead + glm::vec3(0.0f, 10.0f, 0.0f);
  scene::DensityGrid g;
  g.name = "cloud-bank";
  g.size[0] = 8;
  g.size[1] = 4;
  g.size[2] = 6;
  g.values.resize(8 * 4 * 6);
  for (std::uint32_t z = 0; z < 6; ++z)
    for (std::uint32_t y = 0; y < 4; ++y)
      for (std::uint32_t x = 0; x < 8; ++x) {
        // An ellipsoid filling the box, its density falling to 0 at the surface.
        const float u = (static_cast<float>(x) + 0.5f) / 8.0f * 2.0f - 1.0f, v = (static_cast<float>(y) + 0.5f) / 4.0f * 2.0f - 1.0f,
                    w = (static_cast<float>(z) + 0.5f) / 6.0f * 2.0f - 1.0f;
        g.values[g.index(x, y, z)] = std::max(0.0f, 1.0f - (u * u + v * v + w * w));
      }
  scene.grids.push_back(g);
  scene::CloudVolume c;
  c.bounds_min_m = centre - glm::vec3(12.0f, 4.0f, 8.0f);
  c.bounds_max_m = centre + glm::vec3(12.0f, 4.0f, 8.0f);
  c.density_grid = static_cast<std::int32_t>(scene.grids.size() - 1);
  c.extinction_per_m = 0.3f;
  scene.cloud_volumes.push_back(c);
  scene.lights.push_back({"moon", scene::DirectionalLight{glm::vec3(0.6f, 0.6f, 0.7f), 0.0f, {}}});
  scene::Node moon;
  moon.name = "moon";
  moon.light = static_cast<std::int32_t>(scene.lights.size() - 1);
  moon.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(0.0), glm::normalize(glm::dvec3(0.4, -0.5, 0.6))));
  scene.nodes.push_back(moon);
}

Status add_cloud_components(const scene::SceneData& scene, ecs::Registry& registry) {
  for (const scene::CloudVolume& c : scene.cloud_volumes) {
    BRUME_TRY(scene::validate(c));
    if (c.density_grid < 0 || static_cast<std::size_t>(c.density_grid) >= scene.grids.size())
      return make_error(scene::SceneErrc::invalid_scene, "CloudVolume.density_grid = {}: the scene has {} grids", c.density_grid,
                        scene.grids.size());
    const ecs::Entity e = registry.create();
    registry.emplace<scene::CloudVolume>(e, c);
    registry.emplace<scene::DensityGrid>(e, scene.grids[static_cast<std::size_t>(c.density_grid)]);
  }
  return {};
}

}  // namespace minimal_host

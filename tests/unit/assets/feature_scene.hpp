// A scene that uses every feature the glTF writer knows (all light kinds, a MASK and a translucent
// material, images and textures, media, grids, volumes, sky, a node hierarchy), with values that
// are not round in binary: round-trip tests and the Khronos validator check both export it.
#pragma once

#include <glm/gtc/quaternion.hpp>

#include "brume/scene/scene_data.hpp"

namespace brume::test {

inline scene::SceneData feature_scene() {
  using namespace brume::scene;
  SceneData s;
  s.name = "features";
  Primitive p;
  p.positions = {{0.1f, 0.2f, 0.3f}, {1.0f / 3.0f, 0.0f, -2.5f}, {0.0f, 7.125f, 1e-7f}};
  p.normals = {{0, 0, 1}, {0, 1, 0}, {1, 0, 0}};
  p.tangents = {{1, 0, 0, 1}, {0, 0, 1, -1}, {0, 1, 0, 1}};
  p.uvs = {{0.1f, 0.9f}, {0.7f, 0.3f}, {1.0f / 7.0f, 0.5f}};
  p.indices = {0, 1, 2};
  p.material = 1;
  s.meshes.push_back({"tri", {p}});
  Material plain;
  plain.name = "plain";
  plain.base_color_factor = {0.8f, 0.1f, 0.3f, 0.9f};
  plain.metallic_factor = 0.25f;
  plain.roughness_factor = 0.6f;
  plain.emissive_factor = {0.1f, 0.2f, 0.3f};
  plain.base_color_texture = 0;
  plain.normal_texture = 1;
  plain.alpha_mode = AlphaMode::mask;
  plain.alpha_cutoff = 0.33f;
  plain.double_sided = true;
  Material jade;
  jade.name = "jade";
  TranslucentMaterial t;
  t.transmission = 0.4f;
  t.ior = 1.61f;
  t.thickness_m = 0.05f;
  t.attenuation_distance_m = 0.02f;
  t.attenuation_color = {0.3f, 0.8f, 0.5f};
  t.sigma_a_per_m = {1.1f, 0.2f, 0.7f};
  t.sigma_s_reduced_per_m = {30.0f, 45.5f, 60.25f};
  t.g = 0.3f;
  t.density_grid = 0;
  jade.translucent = t;
  s.materials = {plain, jade};
  ImageData im;
  im.name = "checker";
  im.width = 2;
  im.height = 2;
  im.rgba8 = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 10, 20, 30, 40};
  s.images.push_back(im);
  s.textures = {TextureRef{0, true}, TextureRef{0, false}};
  s.lights.push_back({"pt", PointLight{{0.3f, 1.7f, 0.01f}, 12.5f}});
  s.lights.push_back({"spot", SpotLight{{5.0f, 4.0f, 3.0f}, 0.0f, 0.1f, 0.6f}});
  s.lights.push_back({"sun", DirectionalLight{{800.0f, 750.0f, 700.0f}, 0.00465f}});
  s.lights.push_back({"off", PointLight{{0.0f, 0.0f, 0.0f}, 0.0f}});
  s.cameras.push_back(Camera{0.9f, 0.1f, 250.0f, 1.7777778f});
  ParticipatingMedium fog;
  fog.extinction_per_m = {0.04f, 0.05f, 0.06f};
  fog.albedo = {0.9f, 0.8f, 0.7f};
  fog.g = -0.3f;
  fog.phase_mode = PhaseMode::exact;
  fog.legendre_order = 7;
  fog.bounded = true;
  fog.bounds_min_m = {-1, -2, -3};
  fog.bounds_max_m = {4, 5.5f, 6};
  s.media = {fog, ParticipatingMedium{}};
  LpvVolume lpv;
  lpv.resolution[0] = 16;
  lpv.resolution[2] = 48;
  lpv.propagation_iterations = 12;
  s.lpv_volumes.push_back(lpv);
  DensityGrid g;
  g.name = "puff";
  g.size[0] = 3;
  g.size[1] = 2;
  g.size[2] = 2;
  g.values = {0.0f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f, 0.7f, 0.8f, 0.9f, 1.0f, 1.0f / 3.0f};
  s.grids.push_back(g);
  CloudVolume c;
  c.bounds_min_m = {0, 1000, 0};
  c.bounds_max_m = {500, 1400, 300};
  c.density_grid = 0;
  c.extinction_per_m = 0.07f;
  s.cloud_volumes.push_back(c);
  s.sky = Sky{{0.05f, 0.08f, 0.2f}, {0.15f, 0.16f, 0.18f}};
  Node root;
  root.name = "root";
  root.local.translation_m = {1.5f, -0.1f, 2.0f};
  root.local.rotation = glm::normalize(glm::quat(0.9f, 0.1f, 0.3f, -0.2f));
  root.local.scale = {2.0f, 0.5f, 1.25f};
  root.mesh = 0;
  Node cam;
  cam.name = "cam";
  cam.parent = 0;
  cam.camera = 0;
  Node lamp;
  lamp.name = "lamp";
  lamp.parent = 1;
  lamp.light = 1;
  Node sun;
  sun.name = "sun";
  sun.light = 2;
  Node pt;
  pt.parent = 0;
  pt.light = 0;
  s.nodes = {root, cam, lamp, sun, pt};
  return s;
}

}  // namespace brume::test

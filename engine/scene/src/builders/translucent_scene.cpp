// The translucent scene: jade statue, ear-like shell, marble slab on a dark plinth, back-lit.
#include "brume/scene/translucent_scene.hpp"

#include <cmath>
#include <numbers>

#include "builder_util.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {

using namespace build;

namespace {

Material translucent(std::string name, glm::vec3 colour, float roughness, glm::vec3 sigma_a, glm::vec3 sigma_s_reduced,
                     float ior, float g) {
  Material m = opaque(std::move(name), colour, roughness);
  TranslucentMaterial t;
  t.sigma_a_per_m = sigma_a;
  t.sigma_s_reduced_per_m = sigma_s_reduced;
  t.ior = ior;
  t.g = g;
  m.translucent = t;
  return m;
}

}  // namespace

SceneData build_translucent(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "translucent";
  const std::int32_t root = add_node(s, "translucent", kNone, glm::vec3(0.0f));
  const std::int32_t plinth = add_material(s, opaque("plinth", {0.05f, 0.05f, 0.06f}, 0.5f));
  // Jade: weakly absorbing in green, strongly scattering (mean free path ~ 1 mm).
  const std::int32_t jade = add_material(s, translucent("jade", {0.35f, 0.65f, 0.40f}, 0.25f, {60.0f, 8.0f, 45.0f},
                                                        {900.0f, 1100.0f, 950.0f}, 1.62f, 0.0f));
  // Skin (Jensen et al. 2001, "skin1"), per mm: sigma_s' 0.74/0.88/1.01, sigma_a 0.032/0.17/0.48.
  const std::int32_t skin = add_material(s, translucent("ear-skin", {0.80f, 0.55f, 0.45f}, 0.5f, {32.0f, 170.0f, 480.0f},
                                                        {740.0f, 880.0f, 1010.0f}, 1.4f, 0.0f));
  // Marble (Jensen et al. 2001), per mm: sigma_s' 2.19/2.62/3.00, sigma_a 0.0021/0.0041/0.0071.
  const std::int32_t marble = add_material(s, translucent("marble", {0.83f, 0.79f, 0.75f}, 0.3f, {2.1f, 4.1f, 7.1f},
                                                          {2190.0f, 2620.0f, 3000.0f}, 1.5f, 0.0f));

  add_node(s, "plinth", root, {0.0f, 0.4f, 0.0f}, add_mesh(s, "plinth", geometry::box({1.6f, 0.4f, 0.6f}), plinth));

  // Statue: a revolved figure (base, body, neck, head) whose silhouette varies with the seed.
  const float waist = rng.uniform(0.08f, 0.11f);
  Primitive statue = geometry::revolved(
      [waist](float theta, float) {
        // theta 0 (top) .. pi (bottom): head, neck, body, base as bumps of a radius profile.
        const float v = theta / std::numbers::pi_v<float>;
        const float head = 0.09f * std::exp(-std::pow((v - 0.12f) / 0.09f, 2.0f));
        const float body = 0.13f * std::exp(-std::pow((v - 0.55f) / 0.22f, 2.0f));
        const float base = 0.15f * std::exp(-std::pow((v - 0.95f) / 0.08f, 2.0f));
        return 0.02f + head + body + base + waist * 0.2f;
      },
      48, 64);
  for (auto& p : statue.positions) p.y *= 2.2f;  // tall: the profile's unit sphere becomes ~0.9 m
  for (auto& n : statue.normals) n = glm::normalize(glm::vec3(n.x, n.y / 2.2f, n.z));
  add_node(s, "jade-statue", root, {-0.9f, 0.8f + 0.0f + 0.45f, 0.0f}, add_mesh(s, "jade-statue", std::move(statue), jade));

  // Ear-like shell: a thin, curled half-sphere (a bowl whose rim rolls inwards).
  Primitive ear = geometry::revolved(
      [](float theta, float phi) {
        const float rim = 1.0f - 0.25f * std::sin(theta) * (0.5f + 0.5f * std::cos(phi));
        return 0.14f * rim;
      },
      40, 24);
  for (auto& p : ear.positions) p *= glm::vec3(1.0f, 1.4f, 0.35f);  // flattened: thin enough to glow
  for (auto& n : ear.normals) n = glm::normalize(n / glm::vec3(1.0f, 1.4f, 0.35f));
  add_node(s, "ear-shell", root, {0.0f, 0.8f + 0.2f, 0.0f}, add_mesh(s, "ear-shell", std::move(ear), skin));

  // Marble slab, 2 cm thick, standing on edge so the back light shines through.
  add_node(s, "marble-slab", root, {0.9f, 0.8f + 0.3f, 0.0f},
           add_mesh(s, "marble-slab", geometry::box({0.25f, 0.3f, 0.01f}), marble));

  // Back light (behind, -z) much brighter than the front fill.
  add_light(s, "back-light", root, {0.0f, 1.2f, -1.5f}, Light{"", PointLight{{8.0f, 7.6f, 7.0f}, 0.0f, {}}});
  Light fill{"", SpotLight{{1.5f, 1.5f, 1.6f}, 0.0f, 0.4f, 0.7f, {}}};
  const std::int32_t f = add_light(s, "front-fill", root, {0.5f, 2.0f, 2.5f}, fill);
  s.nodes[static_cast<std::size_t>(f)].local.rotation = glm::quat(look_at_rotation({0.5, 2.0, 2.5}, {0.0, 1.0, 0.0}));
  // The volume holds the statue only: the statue is SSLPV's, the ear and the slab BRDF-SSS's, so
  // the two techniques show side by side (and the statue's 32^3 cells are ~3 cm, not 12.5 cm).
  LpvVolume lpv;
  lpv.bounds_min_m = {-1.3f, 0.75f, -0.4f};
  lpv.bounds_max_m = {-0.5f, 1.85f, 0.4f};
  s.lpv_volumes.push_back(lpv);

  s.cameras.push_back(Camera{0.7f, 0.02f, 50.0f, 0.0f});
  const CameraPath path = translucent_camera_path();
  const std::int32_t cam = add_looking_node(s, "camera", path.keyframes[0].position_m, path.keyframes[0].look_at_m);
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

CameraPath translucent_camera_path() {
  CameraPath p;
  // A half orbit from the front to the side, so the back light comes into view through the pieces.
  p.keyframes = {key(0.0, {0.0, 1.3, 2.2}, {0.0, 1.1, 0.0}, 40.0), key(10.0, {2.0, 1.4, -0.6}, {0.0, 1.1, 0.0}, 40.0),
                 key(14.0, {2.0, 1.4, -0.6}, {0.9, 1.1, 0.0}, 30.0)};
  p.segments = {segment(SegmentType::orbit, Ease::in_out), segment(SegmentType::hold, Ease::in_out)};
  p.segments[0].center_m = {0.0, 1.1, 0.0};
  return p;
}

}  // namespace brume::scene

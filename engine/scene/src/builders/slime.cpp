// The slime scene: metaballs on tilted orbits round a head, polygonised by marching tetrahedra.
#include "brume/scene/slime.hpp"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "brume/scene/marching_tetrahedra.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {
namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

}  // namespace

SlimeField::SlimeField(std::uint64_t seed, int balls) {
  math::SplitMix64 rng(seed);
  for (int i = 0; i < balls; ++i) {
    Ball b;
    b.radius = rng.uniform(0.14f, 0.24f);
    b.orbit_radius = rng.uniform(0.62f, 0.85f);  // outside the head (0.5 m) yet close enough to merge
    b.speed = rng.uniform(0.5f, 1.3f) * (rng.next() % 2 == 0 ? 1.0f : -1.0f);  // rad/s, both directions
    b.phase = rng.uniform(0.0f, kTwoPi);
    b.tilt = rng.uniform(-0.9f, 0.9f);
    b.yaw = rng.uniform(0.0f, kTwoPi);
    b.wobble = rng.uniform(0.05f, 0.15f);
    balls_.push_back(b);
  }
}

glm::vec3 SlimeField::centre(std::size_t i, double time_s) const {
  const Ball& b = balls_[i];
  const float a = b.phase + b.speed * static_cast<float>(time_s);
  // Radius breathes at 3x the orbit rate: pairs meet and part, changing the surface's topology.
  const float r = b.orbit_radius + b.wobble * std::sin(3.0f * a + b.phase);
  const glm::vec3 flat(r * std::cos(a), 0.0f, r * std::sin(a));
  const glm::quat q = glm::angleAxis(b.yaw, glm::vec3(0, 1, 0)) * glm::angleAxis(b.tilt, glm::vec3(1, 0, 0));
  return q * flat;
}

float SlimeField::operator()(glm::vec3 p, double time_s) const {
  float sum = 0.0f;
  for (std::size_t i = 0; i < balls_.size(); ++i) {
    const glm::vec3 d = p - centre(i, time_s);
    // The 1e-6 m^2 floor keeps the sum finite at a centre without changing the surface.
    sum += balls_[i].radius * balls_[i].radius / std::max(glm::dot(d, d), 1e-6f);
  }
  return sum;
}

Primitive polygonise_slime(const SlimeField& field, double time_s, std::uint32_t resolution) {
  // Centres once per frame, not once per sample.
  std::vector<glm::vec4> balls;
  for (std::size_t i = 0; i < field.size(); ++i) {
    balls.emplace_back(field.centre(i, time_s), field.radius(i) * field.radius(i));
  }
  IsoGrid grid;
  grid.origin_m = glm::vec3(-kSlimeHalfExtent);
  grid.spacing_m = 2.0f * kSlimeHalfExtent / static_cast<float>(resolution - 1);
  grid.points[0] = grid.points[1] = grid.points[2] = resolution;
  return polygonise(
      grid,
      [&](glm::vec3 p) {
        float sum = 0.0f;
        for (const glm::vec4& b : balls) {
          const glm::vec3 d = p - glm::vec3(b);
          sum += b.w / std::max(glm::dot(d, d), 1e-6f);
        }
        return sum;
      },
      kSlimeIso);
}

SceneData build_slime(std::uint64_t seed) {
  SceneData s;
  s.name = "slime";
  Material skin;
  skin.name = "head";
  skin.base_color_factor = {0.55f, 0.45f, 0.40f, 1.0f};
  skin.metallic_factor = 0.0f;
  skin.roughness_factor = 0.7f;
  Material slime;
  slime.name = "slime";
  slime.base_color_factor = {0.3f, 0.8f, 0.25f, 1.0f};
  slime.metallic_factor = 0.0f;
  slime.roughness_factor = 0.15f;
  TranslucentMaterial t;
  t.ior = 1.4f;
  // Green slime: absorbs red and blue, scatters strongly (mean free paths of a few millimetres).
  t.sigma_a_per_m = {12.0f, 1.5f, 14.0f};
  t.sigma_s_reduced_per_m = {180.0f, 220.0f, 160.0f};
  t.g = 0.2f;
  t.transmission = 0.3f;
  slime.translucent = t;
  s.materials = {skin, slime};

  // Head: an ellipsoid with a nose, centred on the origin (radius ~0.5 m).
  Primitive head = geometry::sphere(0.5f, 48, 24);
  for (auto& p : head.positions) p *= glm::vec3(0.85f, 1.0f, 0.9f);
  for (auto& n : head.normals) n = glm::normalize(n / glm::vec3(0.85f, 1.0f, 0.9f));
  geometry::append(head, geometry::sphere(0.09f, 16, 8), {0.0f, 0.0f, 0.46f});
  head.material = 0;
  s.meshes.push_back({"head", {head}});
  Primitive surface = polygonise_slime(SlimeField(seed), 0.0);
  surface.material = 1;
  s.meshes.push_back({"slime", {surface}});

  s.nodes.push_back(Node{"head", kNone, Transform{}, 0, kNone, kNone});
  s.nodes.push_back(Node{"slime", kNone, Transform{}, 1, kNone, kNone});
  s.lights.push_back({"back-light", PointLight{{6.0f, 5.5f, 5.0f}, 0.0f, {}}});
  Node back{"back-light", kNone, Transform{}, kNone, kNone, 0};
  back.local.translation_m = {0.0f, 0.8f, -2.5f};
  s.nodes.push_back(back);
  s.lights.push_back({"key-spot", SpotLight{{20.0f, 19.0f, 18.0f}, 0.0f, 0.25f, 0.45f, {}}});
  Node key{"key-spot", kNone, Transform{}, kNone, kNone, 1};
  key.local.translation_m = {1.5f, 2.5f, 2.5f};
  key.local.rotation = glm::quat(look_at_rotation({1.5, 2.5, 2.5}, {0.0, 0.0, 0.0}));
  s.nodes.push_back(key);
  // Follow mode: the grid sits on the slime's box, not on the field's whole cube, so its cells stay
  // as small as the blobs allow while they orbit, merge and split (the cube is the region only).
  LpvVolume lpv;
  lpv.bounds_min_m = glm::vec3(-kSlimeHalfExtent);
  lpv.bounds_max_m = glm::vec3(kSlimeHalfExtent);
  lpv.bounds_mode = LpvBoundsMode::follow;
  lpv.follow_margin_cells = 1;
  s.lpv_volumes.push_back(lpv);
  s.cameras.push_back(Camera{0.8f, 0.05f, 50.0f, 0.0f});
  Node cam{"camera", kNone, Transform{}, kNone, 0, kNone};
  cam.local.translation_m = {0.0f, 0.3f, 3.2f};
  cam.local.rotation = glm::quat(look_at_rotation({0.0, 0.3, 3.2}, {0.0, 0.0, 0.0}));
  s.nodes.push_back(cam);
  return s;
}

CameraPath slime_camera_path() {
  CameraPath p;
  auto key = [](double t, glm::dvec3 pos) {
    CameraKeyframe k;
    k.time_s = t;
    k.position_m = pos;
    k.has_look_at = true;
    k.look_at_m = glm::dvec3(0.0);
    k.fov_deg = 45.0;
    return k;
  };
  // Circle the head once, slowly, rising a little: the slime passes in front of the back light.
  p.keyframes = {key(0.0, {0.0, 0.3, 3.2}), key(12.0, {-3.0, 0.8, -1.0}), key(20.0, {0.0, 0.3, 3.2})};
  CameraSegment orbit;
  orbit.type = SegmentType::orbit;
  orbit.ease = Ease::in_out;
  p.segments = {orbit, orbit};
  return p;
}

}  // namespace brume::scene

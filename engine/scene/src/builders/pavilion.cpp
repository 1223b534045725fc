// The pavilion builder: floor, columns, roof, lanterns with point lights, pumpkins, global fog.
#include "brume/scene/pavilion.hpp"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "builder_util.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {
using namespace build;

SceneData build_pavilion(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "pavilion";
  const std::int32_t root = add_node(s, "pavilion", kNone, glm::vec3(0.0f));

  const std::int32_t ground_mat = add_material(s, opaque("grass", {0.18f, 0.22f, 0.12f}, 0.95f));
  const std::int32_t stone_mat = add_material(s, opaque("stone", {0.55f, 0.53f, 0.50f}, 0.8f));
  const std::int32_t marble_mat = add_material(s, opaque("marble", {0.82f, 0.80f, 0.76f}, 0.4f));
  const std::int32_t wood_mat = add_material(s, opaque("roof-wood", {0.30f, 0.20f, 0.13f}, 0.7f));
  const std::int32_t iron_mat = add_material(s, opaque("iron", {0.25f, 0.25f, 0.26f}, 0.5f, 1.0f));
  const std::int32_t pumpkin_mat = add_material(s, opaque("pumpkin", {0.85f, 0.38f, 0.05f}, 0.6f));
  const std::int32_t stem_mat = add_material(s, opaque("pumpkin-stem", {0.25f, 0.30f, 0.12f}, 0.8f));

  // Ground and platform.
  add_node(s, "ground", root, glm::vec3(0.0f), add_mesh(s, "ground", geometry::plane(60.0f, 60.0f, 30, 30), ground_mat));
  add_node(s, "platform", root, glm::vec3(0.0f, 0.1f, 0.0f),
           add_mesh(s, "platform", geometry::box({7.5f, 0.1f, 7.5f}), stone_mat));
  const float floor_y = 0.2f;

  // Columns: shaft, square base and capital, shared by all eight.
  Primitive column = geometry::cylinder(0.3f, kPavilionColumnHeight - floor_y - 0.4f, 32, 12);
  for (auto& v : column.positions) v.y += 0.2f;
  geometry::append(column, geometry::box({0.4f, 0.1f, 0.4f}), {0.0f, 0.1f, 0.0f});
  geometry::append(column, geometry::box({0.4f, 0.1f, 0.4f}), {0.0f, kPavilionColumnHeight - floor_y - 0.1f, 0.0f});
  const std::int32_t column_mesh = add_mesh(s, "column", std::move(column), marble_mat);
  // Four per side on the 12 m square, 4 m apart: the gap at x = 0 is the walkway.
  const float at[4] = {-kPavilionHalfSize, -2.0f, 2.0f, kPavilionHalfSize};
  int c = 0;
  for (float along : at) {
    for (float side : {-kPavilionHalfSize, kPavilionHalfSize}) {
      add_node(s, fmt::format("column-{}", c++), root, {along, floor_y, side}, column_mesh);
      if (std::abs(along) < kPavilionHalfSize) add_node(s, fmt::format("column-{}", c++), root, {side, floor_y, along}, column_mesh);
    }
  }

  // Roof: a slab and a pyramid on it.
  Primitive roof = geometry::box({7.0f, 0.15f, 7.0f});
  geometry::append(roof, geometry::pyramid(7.0f, 2.2f), {0.0f, 0.15f, 0.0f});
  add_node(s, "roof", root, {0.0f, kPavilionColumnHeight + 0.15f, 0.0f}, add_mesh(s, "roof", std::move(roof), wood_mat));

  // Lanterns: a glowing globe in an iron cage on a chain, one point light at each centre.
  Primitive cage = geometry::cylinder(0.012f, kPavilionColumnHeight - kPavilionLanternHeight - 0.2f, 6, 1);
  for (auto& v : cage.positions) v.y += 0.2f;
  geometry::append(cage, geometry::box({0.2f, 0.02f, 0.2f}), {0.0f, 0.2f, 0.0f});
  geometry::append(cage, geometry::box({0.2f, 0.02f, 0.2f}), {0.0f, -0.2f, 0.0f});
  const std::int32_t cage_mesh = add_mesh(s, "lantern-cage", std::move(cage), iron_mat);
  for (int k = 0; k < 4; ++k) {
    const float x = (k % 2 == 0 ? -1.0f : 1.0f) * kPavilionLanternOffset;
    const float z = (k < 2 ? -1.0f : 1.0f) * kPavilionLanternOffset;
    // Warm tints varying a little with the seed: candle-like, more red than blue.
    const glm::vec3 tint(1.0f, rng.uniform(0.62f, 0.72f), rng.uniform(0.30f, 0.40f));
    Material glow = opaque(fmt::format("lantern-glow-{}", k), {1.0f, 0.9f, 0.7f}, 0.3f);
    glow.emissive_factor = tint;
    const std::int32_t glow_mat = add_material(s, std::move(glow));
    const std::int32_t lantern = add_node(s, fmt::format("lantern-{}", k), root, {x, kPavilionLanternHeight, z},
                                          add_mesh(s, fmt::format("lantern-globe-{}", k), geometry::sphere(0.14f, 16, 8), glow_mat));
    add_node(s, fmt::format("lantern-cage-{}", k), lantern, glm::vec3(0.0f), cage_mesh);
    Light light;
    light.name = fmt::format("lantern-light-{}", k);
    // 1.5 W/sr on the red channel: a ~19 W (visible) emitter, bright against fog of 0.04/m.
    light.value = PointLight{1.5f * tint, 0.0f, {true, 512}};
    s.lights.push_back(light);
    const std::int32_t ln = add_node(s, light.name, lantern, glm::vec3(0.0f));
    s.nodes[static_cast<std::size_t>(ln)].light = static_cast<std::int32_t>(s.lights.size() - 1);
  }

  // Pumpkins on the platform, kept off the column lines and the central walkway (|x| < 1).
  const int pumpkins = 3 + static_cast<int>(rng.next() % 4);
  for (int k = 0; k < pumpkins; ++k) {
    const float r = rng.uniform(0.25f, 0.5f);
    const int ribs = 8 + static_cast<int>(rng.next() % 5);
    const float squash = rng.uniform(0.65f, 0.85f);
    const float side = k % 2 == 0 ? 1.0f : -1.0f;
    const float x = side * rng.uniform(1.6f, 4.5f);
    const float z = rng.uniform(-4.5f, 4.5f);
    Primitive body = geometry::pumpkin(r, ribs, 0.12f, squash, 48, 24);
    const std::int32_t body_mesh = add_mesh(s, fmt::format("pumpkin-{}", k), std::move(body), pumpkin_mat);
    const std::int32_t pn = add_node(s, fmt::format("pumpkin-{}", k), root, {x, floor_y + r * squash, z}, body_mesh);
    s.nodes[static_cast<std::size_t>(pn)].local.rotation =
        glm::angleAxis(rng.uniform(0.0f, 2.0f * std::numbers::pi_v<float>), glm::vec3(0, 1, 0));
    const std::int32_t stem = add_mesh(s, fmt::format("pumpkin-stem-{}", k), geometry::cylinder(0.035f, 0.12f, 8, 1), stem_mat);
    add_node(s, fmt::format("pumpkin-stem-{}", k), pn, {0.0f, r * squash * 0.9f, 0.0f}, stem);
  }

  // Fog: isotropic single scattering, as in the airlight model; kappa_t 0.04/m puts the far
  // columns (~20 m) at one optical depth from a camera outside.
  ParticipatingMedium fog;
  fog.extinction_per_m = glm::vec3(0.04f);
  fog.albedo = glm::vec3(0.9f);
  fog.g = 0.0f;
  s.media.push_back(fog);

  // The default camera, where the default path starts.
  s.cameras.push_back(Camera{});
  const CameraPath path = pavilion_camera_path();
  const std::int32_t cam = add_node(s, "camera", kNone, glm::vec3(path.keyframes.front().position_m));
  s.nodes[static_cast<std::size_t>(cam)].local.rotation =
      glm::quat(look_at_rotation(path.keyframes.front().position_m, path.keyframes.front().look_at_m));
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

CameraPath pavilion_camera_path() {
  const double eye = 1.7;
  const glm::dvec3 centre(0.0, 1.5, 0.0);
  const glm::dvec3 lantern(kPavilionLanternOffset, kPavilionLanternHeight, -kPavilionLanternOffset);
  auto key = [](double t, glm::dvec3 p, glm::dvec3 target, double fov = 60.0) {
    CameraKeyframe k;
    k.time_s = t;
    k.position_m = p;
    k.has_look_at = true;
    k.look_at_m = target;
    k.fov_deg = fov;
    return k;
  };
  auto seg = [](SegmentType type, Ease e) {
    CameraSegment s;
    s.type = type;
    s.ease = e;
    return s;
  };
  CameraPath p;
  // Walk in from outside, along the walkway between the pumpkins.
  p.keyframes.push_back(key(0.0, {0.0, eye, 18.0}, {0.0, eye, 0.0}));
  p.segments.push_back(seg(SegmentType::walk, Ease::in_out));
  p.keyframes.push_back(key(9.0, {0.0, eye, 2.5}, {0.0, eye, -10.0}));
  // Stop, look up at a lantern (narrowing the view a little, as if focusing).
  p.segments.push_back(seg(SegmentType::hold, Ease::in_out));
  p.keyframes.push_back(key(12.0, {0.0, eye, 2.5}, lantern, 50.0));
  // Stroll: a spline through the pavilion, looking around.
  p.segments.push_back(seg(SegmentType::spline, Ease::in));
  p.keyframes.push_back(key(16.0, {2.0, eye, 0.0}, {4.0, 0.5, -3.0}));
  p.segments.push_back(seg(SegmentType::spline, Ease::out));
  p.keyframes.push_back(key(20.0, {-1.5, eye, -3.5}, {-4.0, 0.5, 0.0}));
  // Step outside between two columns at constant speed, then orbit a fifth of the way round.
  p.segments.push_back(seg(SegmentType::constant_speed, Ease::in_out));
  p.keyframes.push_back(key(26.0, {-11.0, eye, -4.5}, centre));
  CameraSegment orbit = seg(SegmentType::orbit, Ease::in_out);
  orbit.center_m = centre;  // the keyframes around it look at the centre too: no turn at the joins
  p.segments.push_back(orbit);
  p.keyframes.push_back(key(36.0, {-9.0, 2.5, 11.0}, centre));
  return p;
}

}  // namespace brume::scene

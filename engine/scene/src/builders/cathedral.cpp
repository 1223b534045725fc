// The cathedral: a nave whose +x wall is cut by tall windows; sun outside, a spot from the vault.
#include "brume/scene/cathedral.hpp"

#include "builder_util.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {

using namespace build;

SceneData build_cathedral(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "cathedral";
  const std::int32_t root = add_node(s, "cathedral", kNone, glm::vec3(0.0f));
  const std::int32_t stone = add_material(s, opaque("limestone", {0.66f, 0.63f, 0.58f}, 0.85f));
  const std::int32_t floor_mat = add_material(s, opaque("floor-tiles", {0.35f, 0.33f, 0.31f}, 0.6f));
  const std::int32_t wood = add_material(s, opaque("pews", {0.28f, 0.17f, 0.10f}, 0.6f));

  const float hw = kNaveHalfWidth, hl = kNaveHalfLength, h = kNaveHeight;
  add_node(s, "floor", root, glm::vec3(0.0f), add_mesh(s, "floor", geometry::plane(2 * hw, 2 * hl, 12, 40), floor_mat));

  // Windowed wall (+x): piers between kNaveWindows openings 2.4 m wide from 3 m to 15 m high.
  const float bay = 2.0f * hl / kNaveWindows, win_w = 2.4f, sill = 3.0f, head = 15.0f;
  Primitive wall;
  for (int i = 0; i < kNaveWindows; ++i) {
    const float zc = -hl + bay * (static_cast<float>(i) + 0.5f);
    const float pier = (bay - win_w) / 2;
    geometry::append(wall, geometry::box({0.5f, h / 2, pier / 2}), {hw + 0.5f, h / 2, zc - win_w / 2 - pier / 2});
    geometry::append(wall, geometry::box({0.5f, h / 2, pier / 2}), {hw + 0.5f, h / 2, zc + win_w / 2 + pier / 2});
    geometry::append(wall, geometry::box({0.5f, sill / 2, win_w / 2}), {hw + 0.5f, sill / 2, zc});
    geometry::append(wall, geometry::box({0.5f, (h - head) / 2, win_w / 2}), {hw + 0.5f, (h + head) / 2, zc});
  }
  // Solid wall (-x), end walls and the vault (a flat ceiling under a pitched roof).
  geometry::append(wall, geometry::box({0.5f, h / 2, hl}), {-hw - 0.5f, h / 2, 0.0f});
  geometry::append(wall, geometry::box({hw + 1.0f, h / 2, 0.5f}), {0.0f, h / 2, hl + 0.5f});
  geometry::append(wall, geometry::box({hw + 1.0f, h / 2, 0.5f}), {0.0f, h / 2, -hl - 0.5f});
  geometry::append(wall, geometry::box({hw + 1.0f, 0.4f, hl + 1.0f}), {0.0f, h + 0.4f, 0.0f});
  add_node(s, "walls", root, glm::vec3(0.0f), add_mesh(s, "walls", std::move(wall), stone));

  // Two rows of piers along the nave and pews between them.
  const std::int32_t pier = add_mesh(s, "pier", geometry::cylinder(0.5f, h, 24, 10), stone);
  for (int i = 0; i < kNaveWindows; ++i) {
    const float z = -hl + bay * static_cast<float>(i + 1) - bay / 2;
    add_node(s, fmt::format("pier-w-{}", i), root, {-hw + 1.5f, 0.0f, z}, pier);
    add_node(s, fmt::format("pier-e-{}", i), root, {hw - 1.5f, 0.0f, z}, pier);
  }
  const std::int32_t pew = add_mesh(s, "pew", geometry::box({1.6f, 0.45f, 0.3f}), wood);
  for (int row = 0; row < 10; ++row) {
    for (float x : {-2.2f, 2.2f}) {
      // Slightly irregular spacing (seeded): old pews are never quite in line.
      const float z = -10.0f + 1.6f * static_cast<float>(row) + rng.uniform(-0.08f, 0.08f);
      add_node(s, fmt::format("pew-{}-{}", row, x < 0 ? 'w' : 'e'), root, {x, 0.45f, z}, pew);
    }
  }

  // A low sun beyond the windows: its light enters at ~30 degrees down, across the nave.
  Light sun{"", DirectionalLight{{900.0f, 850.0f, 760.0f}, 0.00465f, {true, 2048}}};
  const std::int32_t sn = add_light(s, "sun", root, glm::vec3(0.0f), sun);
  s.nodes[static_cast<std::size_t>(sn)].local.rotation = glm::quat(look_at_rotation({0, 0, 0}, {-0.85, -0.5, 0.15}));
  // A spot from the vault onto the crossing.
  Light spot{"", SpotLight{{40.0f, 38.0f, 34.0f}, 0.0f, 0.15f, 0.3f, {true, 1024}}};
  const std::int32_t sp = add_light(s, "vault-spot", root, {0.0f, h - 0.5f, 4.0f}, spot);
  s.nodes[static_cast<std::size_t>(sp)].local.rotation = glm::quat(look_at_rotation({0, h - 0.5, 4}, {0, 0, 4}));
  // Incense haze: thin, forward scattering, so the shafts show from the nave.
  ParticipatingMedium haze;
  haze.extinction_per_m = glm::vec3(0.02f);
  haze.albedo = glm::vec3(0.95f);
  haze.g = 0.4f;
  haze.bounded = true;
  haze.bounds_min_m = {-hw - 1.0f, 0.0f, -hl - 1.0f};
  haze.bounds_max_m = {hw + 1.0f, h, hl + 1.0f};
  s.media.push_back(haze);

  s.cameras.push_back(Camera{});
  const CameraPath path = cathedral_camera_path();
  const std::int32_t cam = add_looking_node(s, "camera", path.keyframes[0].position_m, path.keyframes[0].look_at_m);
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

CameraPath cathedral_camera_path() {
  const double eye = 1.7;
  CameraPath p;
  // Walk up the aisle, stop and look up at the windows and their shafts, then along the vault.
  p.keyframes = {key(0.0, {0.0, eye, kNaveHalfLength - 2.0}, {0.0, eye, 0.0}),
                 key(10.0, {0.0, eye, 2.0}, {0.0, eye, -10.0}),
                 key(14.0, {0.0, eye, 2.0}, {kNaveHalfWidth, 10.0, 0.0}, 70.0),
                 key(20.0, {0.0, eye, 2.0}, {0.0, kNaveHeight, -kNaveHalfLength}, 70.0)};
  p.segments = {segment(SegmentType::walk, Ease::in_out), segment(SegmentType::hold, Ease::in_out),
                segment(SegmentType::hold, Ease::in_out)};
  return p;
}

}  // namespace brume::scene

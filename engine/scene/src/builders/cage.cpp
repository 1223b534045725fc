// The cage: a lamp inside a ring of iron bars with a top and bottom hoop, on a stone floor in fog.
#include "brume/scene/cage.hpp"

#include <cmath>
#include <numbers>

#include "builder_util.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {

using namespace build;

namespace {

constexpr glm::dvec3 kCageCentre{0.0, kCageLightHeight, 0.0};

// One full turn about the cage at `radius`, `height` up, in `seconds`.
CameraPath orbit(double radius, double height, double seconds) {
  CameraPath p;
  const glm::dvec3 eye(radius, height, 0.0);
  p.keyframes = {key(0.0, eye, kCageCentre, 55.0), key(seconds, eye, kCageCentre, 55.0)};
  CameraSegment seg = segment(SegmentType::orbit, Ease::none);
  seg.center_m = glm::dvec3(0.0, height, 0.0);
  seg.turns = 1;
  p.segments = {seg};
  return p;
}

}  // namespace

SceneData build_cage(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "cage";
  const std::int32_t root = add_node(s, "cage", kNone, glm::vec3(0.0f));
  const std::int32_t stone = add_material(s, opaque("flagstones", {0.45f, 0.43f, 0.40f}, 0.8f));
  const std::int32_t iron = add_material(s, opaque("iron", {0.08f, 0.08f, 0.09f}, 0.5f, 1.0f));
  add_node(s, "floor", root, glm::vec3(0.0f), add_mesh(s, "floor", geometry::plane(24.0f, 24.0f, 24, 24), stone));

  // Bars 4 cm thick, 0.38 m apart; each a few degrees off its even place (seeded: hand-forged).
  Primitive bars;
  const float step = 2.0f * std::numbers::pi_v<float> / kCageBars;
  for (int i = 0; i < kCageBars; ++i) {
    const float a = step * (static_cast<float>(i) + rng.uniform(-0.08f, 0.08f));
    geometry::append(bars, geometry::cylinder(0.02f, kCageHeight, 8, 1),
                     {kCageRadius * std::cos(a), 0.0f, kCageRadius * std::sin(a)});
  }
  // Hoops at the foot, the middle and the top: 16 short straight pieces each.
  for (float y : {0.05f, kCageHeight * 0.5f, kCageHeight - 0.05f}) {
    for (int k = 0; k < 16; ++k) {
      const float a = (static_cast<float>(k) + 0.5f) * 2.0f * std::numbers::pi_v<float> / 16.0f;
      Primitive piece = geometry::box({0.03f, 0.03f, kCageRadius * std::sin(std::numbers::pi_v<float> / 16.0f)});
      // The box's long axis is z: turn it tangent to the circle at a.
      const glm::quat q = glm::angleAxis(-a, glm::vec3(0.0f, 1.0f, 0.0f));
      for (auto& p : piece.positions) p = q * p;
      for (auto& n : piece.normals) n = q * n;
      for (auto& t : piece.tangents) t = glm::vec4(q * glm::vec3(t), t.w);
      geometry::append(bars, piece, {kCageRadius * std::cos(a), y, kCageRadius * std::sin(a)});
    }
  }
  // A solid cap over the cage: the light leaves through the bars only, not up into the dark.
  geometry::append(bars, geometry::cylinder(kCageRadius + 0.05f, 0.04f, 32, 1), {0.0f, kCageHeight, 0.0f});
  add_node(s, "bars", root, glm::vec3(0.0f), add_mesh(s, "bars", std::move(bars), iron));

  Material glow = opaque("lamp-glow", {1.0f, 0.9f, 0.7f}, 0.3f);
  glow.emissive_factor = {1.0f, 0.8f, 0.55f};
  const std::int32_t glow_mat = add_material(s, std::move(glow));
  const glm::vec3 lamp(kCageCentre);
  add_node(s, "lamp", root, lamp, add_mesh(s, "lamp", geometry::sphere(0.06f, 16, 8), glow_mat));
  // Warm, 4 W/sr: bright shafts against fog of 0.06/m at the pictures' exposure.
  Light light{"", PointLight{{4.0f, 3.2f, 2.2f}, 0.0f, {true, 512}}};
  add_light(s, "lamp-light", root, lamp, light);

  ParticipatingMedium fog;
  fog.extinction_per_m = glm::vec3(0.06f);
  fog.albedo = glm::vec3(0.9f);
  fog.g = 0.3f;
  s.media.push_back(fog);

  s.cameras.push_back(Camera{});
  const CameraPath path = cage_camera_path();
  const std::int32_t cam = add_looking_node(s, "camera", path.keyframes[0].position_m, path.keyframes[0].look_at_m);
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

CameraPath cage_camera_path() { return orbit(6.0, 2.2, 24.0); }

}  // namespace brume::scene

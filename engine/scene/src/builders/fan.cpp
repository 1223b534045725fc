// The fan: a spot light under a dark ceiling shines down through a five-bladed ceiling fan onto a
// tiled floor, in haze; the blades' shadows slice the cone into shafts that turn with the blades.
#include "brume/scene/fan.hpp"

#include <cmath>
#include <numbers>

#include "builder_util.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {

using namespace build;

glm::quat fan_blades_rotation(double time_s) {
  const double turns = kFanTurnsPerSecond * time_s;
  const double a = 2.0 * std::numbers::pi * (turns - std::floor(turns));
  return glm::angleAxis(static_cast<float>(a), glm::vec3(0.0f, 1.0f, 0.0f));
}

SceneData build_fan(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "fan";
  const std::int32_t root = add_node(s, "fan", kNone, glm::vec3(0.0f));
  const std::int32_t tiles = add_material(s, opaque("floor-tiles", {0.5f, 0.48f, 0.45f}, 0.7f));
  const std::int32_t wood = add_material(s, opaque("blade-wood", {0.30f, 0.20f, 0.12f}, 0.6f));
  const std::int32_t brass = add_material(s, opaque("brass", {0.6f, 0.45f, 0.2f}, 0.4f, 1.0f));
  add_node(s, "floor", root, glm::vec3(0.0f), add_mesh(s, "floor", geometry::plane(20.0f, 20.0f, 24, 24), tiles));

  // Hub on a rod from above; the blades on their own node so a host can turn them.
  const std::int32_t hub = add_node(s, "fan-hub", root, {0.0f, kFanHeight, 0.0f},
                                    add_mesh(s, "fan-hub", geometry::cylinder(0.18f, 0.16f, 24, 1), brass));
  add_node(s, "fan-rod", hub, {0.0f, 0.16f, 0.0f}, add_mesh(s, "fan-rod", geometry::cylinder(0.03f, 1.2f, 8, 1), brass));
  Primitive blades;
  // Each blade a thin board from the hub to the tip, 0.52 m wide, pitched a little (seeded: the
  // pitch of a hand-set fan is never quite even).
  for (int i = 0; i < kFanBlades; ++i) {
    const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / kFanBlades;
    const float half_len = (kFanRadius - 0.15f) / 2.0f;
    Primitive b = geometry::box({half_len, 0.012f, 0.26f});
    const glm::quat q = glm::angleAxis(a, glm::vec3(0.0f, 1.0f, 0.0f)) *
                        glm::angleAxis(rng.uniform(0.10f, 0.16f), glm::vec3(1.0f, 0.0f, 0.0f));
    for (auto& p : b.positions) p = q * (p + glm::vec3(0.15f + half_len, 0.0f, 0.0f));
    for (auto& n : b.normals) n = q * n;
    for (auto& t : b.tangents) t = glm::vec4(q * glm::vec3(t), t.w);
    geometry::append(blades, b, glm::vec3(0.0f, 0.05f, 0.0f));
  }
  const std::int32_t bn = add_node(s, "fan-blades", hub, glm::vec3(0.0f), add_mesh(s, "fan-blades", std::move(blades), wood));
  s.nodes[static_cast<std::size_t>(bn)].local.rotation = fan_blades_rotation(0.0);

  // The spot straight down: its outer cone reaches past the blade tips at the fan's height.
  Light spot{"", SpotLight{{60.0f, 56.0f, 48.0f}, 0.0f, 0.40f, 0.55f, {true, 1024}}};
  const std::int32_t sp = add_light(s, "fan-spot", root, {0.0f, kFanLightHeight, 0.0f}, spot);
  s.nodes[static_cast<std::size_t>(sp)].local.rotation =
      glm::quat(look_at_rotation({0.0, kFanLightHeight, 0.0}, {0.0, 0.0, 0.001}));

  ParticipatingMedium haze;
  haze.extinction_per_m = glm::vec3(0.05f);
  haze.albedo = glm::vec3(0.9f);
  haze.g = 0.3f;
  s.media.push_back(haze);

  s.cameras.push_back(Camera{});
  const CameraPath path = fan_camera_path();
  const std::int32_t cam = add_looking_node(s, "camera", path.keyframes[0].position_m, path.keyframes[0].look_at_m);
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

CameraPath fan_camera_path() {
  CameraPath p;
  // Low, looking up past the blades at the lamp: the shafts between the blades' shadows fan out
  // across the view instead of lying behind one another.
  const glm::dvec3 target(0.0, 3.8, 0.0), eye(6.0, 0.5, 2.0);
  p.keyframes = {key(0.0, eye, target, 65.0), key(20.0, eye, target, 65.0)};
  CameraSegment seg = segment(SegmentType::orbit, Ease::none);
  seg.center_m = target;
  seg.turns = 1;
  p.segments = {seg};
  return p;
}

}  // namespace brume::scene

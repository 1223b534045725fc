// Every procedural scene: valid, deterministic in its seed, a sensible triangle budget, and a
// default camera path that is C1 in position and turns smoothly.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/procedural_scenes.hpp"
#include "brume/scene/scene_summary.hpp"

using namespace brume::scene;

TEST_CASE("the procedural catalogue lists the README's nine scenes, each found by its name", "[null][scene]") {
  // engine/scene/README.md and `brume-sandbox --help` name these, pavilion first (the default).
  const std::string_view documented[] = {"pavilion", "atrium", "cathedral", "translucent", "slime", "cloudscape", "village",
                                         "fan", "cage"};
  const auto scenes = procedural_scenes();
  REQUIRE(scenes.size() == std::size(documented));
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    INFO(documented[i]);
    CHECK(scenes[i].name == documented[i]);
    CHECK(find_procedural_scene(documented[i]) == &scenes[i]);
  }
  CHECK(find_procedural_scene("") == nullptr);
  CHECK(find_procedural_scene("Pavilion") == nullptr);
  CHECK(find_procedural_scene("pavilion ") == nullptr);
}

TEST_CASE("every builder gives a valid, deterministic scene", "[null][scene]") {
  for (const ProceduralScene& b : procedural_scenes()) {
    INFO(b.name);
    const SceneData a = b.build(3), again = b.build(3), other = b.build(4);
    const auto v = validate(a);
    INFO((v.ok() ? std::string() : v.error().message));
    REQUIRE(v.ok());
    CHECK(a.name == b.name);
    CHECK(scene_summary_json(a) == scene_summary_json(again));
    bool same = a.meshes.size() == again.meshes.size() && a.grids.size() == again.grids.size();
    for (std::size_t m = 0; same && m < a.meshes.size(); ++m)
      same = a.meshes[m].primitives[0].positions == again.meshes[m].primitives[0].positions;
    for (std::size_t g = 0; same && g < a.grids.size(); ++g) same = a.grids[g].values == again.grids[g].values;
    CHECK(same);
    // The seed changes something: a node, a vertex or a grid cell.
    bool differs = a.nodes.size() != other.nodes.size() || a.meshes.size() != other.meshes.size();
    for (std::size_t i = 0; !differs && i < a.nodes.size(); ++i)
      differs = a.nodes[i].local.translation_m != other.nodes[i].local.translation_m;
    for (std::size_t m = 0; !differs && m < a.meshes.size(); ++m)
      differs = a.meshes[m].primitives[0].positions != other.meshes[m].primitives[0].positions;
    for (std::size_t g = 0; !differs && g < a.grids.size(); ++g) differs = a.grids[g].values != other.grids[g].values;
    CHECK(differs);
    const auto j = nlohmann::json::parse(scene_summary_json(a));
    // Cloudscape's content is its density grid; every other scene is made of meshes.
    if (a.cloud_volumes.empty()) CHECK(j["instanced_triangles"].get<int>() >= 1000);
    CHECK(j["instanced_triangles"].get<int>() <= 200000);
    CHECK(j["cameras"] == 1);
  }
}

TEST_CASE("every default camera path is C1 in position and turns smoothly", "[null][scene]") {
  for (const ProceduralScene& b : procedural_scenes()) {
    INFO(b.name);
    const CameraPath path = b.camera_path();
    REQUIRE(validate(path).ok());
    CHECK(non_c1_keyframes(path).empty());
    const CameraPathSampler s(path);
    const double h = 1e-3;
    double worst_accel = 0.0, worst_turn = 0.0;
    glm::dquat prev = s.sample(path.start_time_s()).orientation;
    for (double t = path.start_time_s() + h; t < path.end_time_s() - h; t += 1.0 / 60.0) {
      const glm::dvec3 d = s.sample(t + h).position_m - 2.0 * s.sample(t).position_m + s.sample(t - h).position_m;
      worst_accel = std::max(worst_accel, glm::length(d) / (h * h));
      const glm::dquat q = s.sample(t).orientation;
      worst_turn = std::max(worst_turn, 2.0 * std::acos(std::min(1.0, std::abs(glm::dot(q, prev)))));
      prev = q;
    }
    // A velocity jump of 0.1 m/s would read 100 m/s^2 at h = 1 ms; the cloudscape flight (the
    // fastest, ~70 m/s) curves at well under that.
    CHECK(worst_accel < 100.0);
    // No view jump: under 0.05 rad per 1/60 s frame (< 3 rad/s, a brisk head turn).
    CHECK(worst_turn < 0.05);
  }
}

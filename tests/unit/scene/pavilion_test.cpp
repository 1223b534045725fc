// The pavilion builder: valid, deterministic in its seed, within its triangle budget, with
// closed outward-facing columns (divergence theorem), lights inside their lanterns, and a default
// camera path that keeps clear of the columns.
#include <catch2/catch.hpp>
#include "brume/test/mesh_volume.hpp"
#include <cmath>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <numbers>

#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/scene_summary.hpp"

using namespace brume::scene;

using brume::test::signed_volume;

namespace {

const MeshData& mesh_named(const SceneData& s, const std::string& name) {
  for (const auto& m : s.meshes)
    if (m.name == name) return m;
  FAIL("no mesh named " << name);
  return s.meshes.front();
}

}  // namespace

TEST_CASE("pavilion validates and stays within its triangle budget", "[null][scene]") {
  const SceneData s = build_pavilion(1);
  const auto v = validate(s);
  INFO((v.ok() ? std::string() : v.error().message));
  REQUIRE(v.ok());
  const auto j = nlohmann::json::parse(scene_summary_json(s));
  CHECK(j["instanced_triangles"].get<int>() >= 10000);
  CHECK(j["instanced_triangles"].get<int>() <= 40000);
  CHECK(j["lights"]["point"] == 4);
  CHECK(j["media"]["participating"] == 1);
}

TEST_CASE("pavilion is deterministic in its seed", "[null][scene]") {
  const SceneData a = build_pavilion(7), b = build_pavilion(7), c = build_pavilion(8);
  CHECK(scene_summary_json(a) == scene_summary_json(b));
  bool same_vertices = a.meshes.size() == b.meshes.size();
  for (std::size_t m = 0; same_vertices && m < a.meshes.size(); ++m)
    same_vertices = a.meshes[m].primitives[0].positions == b.meshes[m].primitives[0].positions;
  CHECK(same_vertices);
  // Another seed moves the pumpkins: some node translation differs.
  bool differs = a.nodes.size() != c.nodes.size();
  for (std::size_t i = 0; !differs && i < a.nodes.size(); ++i)
    differs = a.nodes[i].local.translation_m != c.nodes[i].local.translation_m;
  CHECK(differs);
}

TEST_CASE("pavilion column is closed and faces outward", "[null][scene]") {
  const SceneData scene = build_pavilion(1);
  const Primitive& col = mesh_named(scene, "column").primitives[0];
  // Closed form: a 32-sided prism (r 0.3, h 3.4) inscribed in the cylinder, plus two 0.8 x 0.2 x 0.8 boxes.
  const double prism = 0.5 * 32 * 0.09 * std::sin(2.0 * std::numbers::pi / 32) * 3.4;
  const double expected = prism + 2 * 0.8 * 0.2 * 0.8;
  // 1e-5 relative: float vertex positions, summed over ~800 triangles.
  CHECK(signed_volume(col) == Approx(expected).epsilon(1e-5));
  // Stored normals agree with the winding on every non-degenerate triangle.
  for (std::size_t t = 0; t < col.indices.size(); t += 3) {
    const glm::vec3 a = col.positions[col.indices[t]], b = col.positions[col.indices[t + 1]],
                    c = col.positions[col.indices[t + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) < 1e-8f) continue;
    const glm::vec3 avg = col.normals[col.indices[t]] + col.normals[col.indices[t + 1]] + col.normals[col.indices[t + 2]];
    CHECK(glm::dot(n, avg) > 0.0f);
  }
}

TEST_CASE("pavilion pumpkins face outward", "[null][scene]") {
  const SceneData s = build_pavilion(3);
  int pumpkins = 0;
  for (const auto& m : s.meshes) {
    if (m.name.rfind("pumpkin-stem", 0) == 0 || m.name.rfind("pumpkin-", 0) != 0) continue;
    ++pumpkins;
    // A ribbed, squashed sphere of radius r: positive volume below the sphere's 4/3 pi r^3.
    double r = 0.0;
    for (const auto& p : m.primitives[0].positions) r = std::max(r, double(glm::length(glm::vec2(p.x, p.z))));
    const double v = signed_volume(m.primitives[0]);
    CHECK(v > 0.0);
    CHECK(v < 4.0 / 3.0 * std::numbers::pi * r * r * r);
  }
  CHECK(pumpkins >= 3);
}

TEST_CASE("pavilion lights sit at the lantern centres", "[null][scene]") {
  const SceneData s = build_pavilion(1);
  const auto world = world_matrices(s);
  int found = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (s.nodes[i].light < 0) continue;
    ++found;
    const glm::vec3 p = glm::vec3(world[i] * glm::vec4(0, 0, 0, 1));
    CHECK(std::abs(p.x) == kPavilionLanternOffset);
    CHECK(std::abs(p.z) == kPavilionLanternOffset);
    CHECK(p.y == kPavilionLanternHeight);
    const auto& l = std::get<PointLight>(s.lights[static_cast<std::size_t>(s.nodes[i].light)].value);
    CHECK(l.intensity_w_per_sr.x > 0.0f);
  }
  CHECK(found == 4);
}

TEST_CASE("pavilion default path keeps clear of the columns", "[null][scene]") {
  const SceneData s = build_pavilion(1);
  const CameraPathSampler sampler(pavilion_camera_path());
  const auto world = world_matrices(s);
  double closest = 1e9;
  for (const CameraSample& c : sampler.sample_fixed_steps(1.0 / 60.0)) {
    for (std::size_t i = 0; i < s.nodes.size(); ++i) {
      if (s.nodes[i].name.rfind("column-", 0) != 0) continue;
      const glm::dvec3 axis(world[i][3]);
      closest = std::min(closest, glm::length(glm::dvec2(c.position_m.x - axis.x, c.position_m.z - axis.z)));
    }
  }
  // The column's base is 0.4 m square (half-diagonal 0.57 m); a camera near plane is 0.05 m.
  CHECK(closest > 0.7);
  CHECK(non_c1_keyframes(pavilion_camera_path()).empty());
}

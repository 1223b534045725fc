// SceneData: cross-reference validation names the element; world matrices compose parents first;
// the summary JSON counts what was put in by hand.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "brume/scene/scene_data.hpp"
#include "brume/scene/scene_error.hpp"
#include "brume/scene/scene_summary.hpp"

using namespace brume::scene;
using Catch::Matchers::Contains;

namespace {

// One triangle mesh and one quad mesh (2 triangles), two materials, three lights, a fog.
SceneData small_scene() {
  SceneData s;
  s.name = "small";
  Primitive tri;
  tri.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  tri.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  tri.indices = {0, 1, 2};
  tri.material = 0;
  Primitive quad;
  quad.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  quad.normals.assign(4, glm::vec3(0, 0, 1));
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.material = 1;
  s.meshes.push_back({"tri", {tri}});
  s.meshes.push_back({"quad", {quad}});
  s.materials.resize(2);
  s.materials[1].translucent = TranslucentMaterial{};
  s.lights.push_back({"p", PointLight{{1, 1, 1}, 0, {}}});
  s.lights.push_back({"s", SpotLight{}});
  s.lights.push_back({"d", DirectionalLight{}});
  s.media.push_back(ParticipatingMedium{});
  Node root;
  root.name = "root";
  root.local.translation_m = {1, 0, 0};
  root.mesh = 0;
  Node child;
  child.name = "child";
  child.parent = 0;
  child.local.translation_m = {0, 2, 0};
  child.mesh = 1;
  Node grandchild;
  grandchild.parent = 1;
  grandchild.mesh = 1;  // the quad drawn twice
  grandchild.light = 0;
  s.nodes = {root, child, grandchild};
  return s;
}

}  // namespace

TEST_CASE("a consistent scene validates", "[null][scene]") { CHECK(validate(small_scene()).ok()); }

TEST_CASE("scene validation names the offending element", "[null][scene]") {
  SceneData s = small_scene();
  s.nodes[2].parent = 2;  // its own parent: not stored parents-first
  auto st = validate(s);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == code(SceneErrc::invalid_scene));
  CHECK_THAT(st.error().message, Contains("nodes[2].parent = 2"));

  s = small_scene();
  s.nodes[1].mesh = 5;
  st = validate(s);
  REQUIRE_FALSE(st.ok());
  CHECK_THAT(st.error().message, Contains("nodes[1].mesh = 5"));

  s = small_scene();
  s.meshes[1].primitives[0].indices[4] = 9;
  st = validate(s);
  REQUIRE_FALSE(st.ok());
  CHECK_THAT(st.error().message, Contains("meshes[1].primitives[0]: Primitive.indices[4] = 9"));

  s = small_scene();
  s.meshes[0].primitives[0].positions[1].y = std::numeric_limits<float>::quiet_NaN();
  st = validate(s);
  REQUIRE_FALSE(st.ok());
  CHECK_THAT(st.error().message, Contains("meshes[0].primitives[0]: Primitive.positions[1]"));

  s = small_scene();
  std::get<PointLight>(s.lights[0].value).intensity_w_per_sr.x = -1.0f;
  st = validate(s);
  REQUIRE_FALSE(st.ok());
  CHECK_THAT(st.error().message, Contains("lights[0]: PointLight.intensity_w_per_sr = (-1, 1, 1)"));

  s = small_scene();
  s.media[0].g = 1.0f;
  st = validate(s);
  REQUIRE_FALSE(st.ok());
  CHECK_THAT(st.error().message, Contains("media[0]: ParticipatingMedium.g = 1"));
}

TEST_CASE("world matrices compose parent transforms", "[null][scene]") {
  const SceneData s = small_scene();
  const auto world = world_matrices(s);
  // Translations add along the chain: root (1,0,0), child (0,2,0), grandchild none.
  const glm::vec4 origin = world[2] * glm::vec4(0, 0, 0, 1);
  CHECK(origin.x == 1.0f);
  CHECK(origin.y == 2.0f);
  CHECK(origin.z == 0.0f);
}

TEST_CASE("scene summary counts what the scene holds", "[null][scene]") {
  const auto j = nlohmann::json::parse(scene_summary_json(small_scene()));
  CHECK(j["name"] == "small");
  CHECK(j["entities"] == 4);  // 3 nodes + 1 medium, as instantiate() would create
  CHECK(j["nodes"] == 3);
  CHECK(j["meshes"] == 2);
  CHECK(j["triangles"] == 3);             // 1 + 2
  CHECK(j["instanced_triangles"] == 5);   // the triangle once, the quad twice
  CHECK(j["vertices"] == 7);
  CHECK(j["lights"]["point"] == 1);
  CHECK(j["lights"]["spot"] == 1);
  CHECK(j["lights"]["directional"] == 1);
  CHECK(j["materials"] == 2);
  CHECK(j["translucent_materials"] == 1);
  CHECK(j["media"]["participating"] == 1);
  CHECK(j["media"]["cloud"] == 0);
}

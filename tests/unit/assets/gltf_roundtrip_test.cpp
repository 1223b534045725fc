// Export -> load is the identity: every mesh array, material, light, camera, medium and node
// comes back bit for bit (floats travel as shortest round-trip decimal text or raw buffer bytes).
#include <catch2/catch.hpp>
#include <filesystem>
#include <algorithm>

#include "brume/assets/gltf_loader.hpp"
#include "brume/assets/gltf_writer.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/procedural_scenes.hpp"
#include "feature_scene.hpp"
#include "glb_fixture.hpp"
#include "scene_compare.hpp"

using namespace brume;
using namespace brume::scene;

TEST_CASE("feature scene survives export and reload exactly", "[null][assets]") {
  const SceneData s = test::feature_scene();
  REQUIRE(validate(s).ok());
  const auto glb = assets::write_glb(s);
  REQUIRE(glb.ok());
  const auto back = assets::load_gltf_from_memory(*glb, "features.glb", {});
  INFO((back.ok() ? std::string() : back.error().message));
  REQUIRE(back.ok());
  test::check_same_scene(s, *back);
}

TEST_CASE("pavilion survives export to a .glb file and reload exactly", "[null][assets]") {
  const SceneData s = build_pavilion(5);
  const auto file = std::filesystem::temp_directory_path() / "brume_pavilion_roundtrip.glb";
  REQUIRE(assets::save_glb(s, file).ok());
  const auto back = assets::load_gltf(file);
  INFO((back.ok() ? std::string() : back.error().message));
  REQUIRE(back.ok());
  test::check_same_scene(s, *back);
  // Exporting the reloaded scene again gives the same bytes: nothing drifts on a second trip.
  CHECK(*assets::write_glb(*back) == *assets::write_glb(s));
  std::filesystem::remove(file);
}

TEST_CASE("exported files declare what they use and are valid GLB", "[null][assets]") {
  const auto glb = assets::write_glb(test::feature_scene());
  REQUIRE(glb.ok());
  const auto doc = test::glb_json(*glb);
  CHECK(doc["asset"]["version"] == "2.0");
  const auto used = doc["extensionsUsed"].get<std::vector<std::string>>();
  for (const char* e : {"KHR_lights_punctual", "BRUME_media", "KHR_materials_volume", "BRUME_translucent"})
    CHECK(std::find(used.begin(), used.end(), e) != used.end());
  // glTF requires min/max on POSITION accessors.
  const auto& pos = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
  CHECK(pos["min"][1] == Approx(0.0));
  CHECK(pos["max"][1] == Approx(7.125));
  CHECK(glb->size() % 4 == 0);
}

TEST_CASE("every procedural scene exports to .glb and reloads exactly", "[null][assets]") {
  for (const ProceduralScene& p : procedural_scenes()) {
    INFO(p.name);
    const SceneData scene = p.build(2);
    const auto glb = assets::write_glb(scene);
    REQUIRE(glb.ok());
    const auto back = assets::load_gltf_from_memory(*glb, p.name, {});
    INFO((back.ok() ? std::string() : back.error().message));
    REQUIRE(back.ok());
    test::check_same_scene(scene, *back);
  }
}

TEST_CASE("an empty scene exports (no empty arrays, no buffer) and reloads as empty", "[null][assets]") {
  SceneData empty;
  empty.name = "empty";
  const auto glb = assets::write_glb(empty);
  REQUIRE(glb.ok());
  const auto doc = test::glb_json(*glb);
  for (const char* key : {"meshes", "materials", "images", "textures", "cameras", "nodes", "accessors", "bufferViews",
                          "buffers"})
    CHECK_FALSE(doc.contains(key));
  CHECK_FALSE(doc["scenes"][0].contains("nodes"));
  const auto back = assets::load_gltf_from_memory(*glb, "empty.glb", {});
  INFO((back.ok() ? std::string() : back.error().message));
  REQUIRE(back.ok());
  test::check_same_scene(empty, *back);
}

// The schema gives every glTF array minItems 1, and alphaCutoff is defined for MASK only: the two
// rules the Khronos validator reported on this writer's files. Checked here on the JSON itself, for
// every scene the project writes, so a regression shows without the validator installed.
TEST_CASE("written JSON has no empty array and alphaCutoff only on MASK materials", "[null][assets]") {
  std::vector<std::pair<std::string, SceneData>> scenes = {{"features", test::feature_scene()}};
  for (const ProceduralScene& p : procedural_scenes()) scenes.emplace_back(p.name, p.build(1));
  for (const auto& [name, scene] : scenes) {
    for (const bool draco : {false, true}) {
      INFO(name << (draco ? " (Draco)" : ""));
      const auto glb = assets::write_glb(scene, {.draco = draco});
      REQUIRE(glb.ok());
      const auto doc = test::glb_json(*glb);
      for (const auto& [key, value] : doc.items()) {
        INFO(key);
        if (value.is_array()) CHECK_FALSE(value.empty());
      }
      if (doc.contains("extensions") && doc["extensions"].contains("KHR_lights_punctual"))
        CHECK_FALSE(doc["extensions"]["KHR_lights_punctual"]["lights"].empty());
      if (doc["scenes"][0].contains("nodes")) CHECK_FALSE(doc["scenes"][0]["nodes"].empty());
      for (const auto& m : doc.value("materials", nlohmann::json::array())) {
        INFO(m["name"]);
        CHECK(m.contains("alphaCutoff") == (m["alphaMode"] == "MASK"));
      }
    }
  }
}

TEST_CASE("files on disk load: a .gltf with a data URI and the seed corpus", "[null][assets]") {
  const auto dir = std::filesystem::path(BRUME_SOURCE_DIR) / "tests/data/gltf";
  const auto tri = assets::load_gltf(dir / "triangle.gltf");
  INFO((tri.ok() ? std::string() : tri.error().message));
  REQUIRE(tri.ok());
  REQUIRE(tri->meshes.size() == 1);
  CHECK(tri->meshes[0].primitives[0].positions[1] == glm::vec3(1, 0, 0));
  for (const char* f : {"seed_plain.glb", "seed_draco.glb"}) {
    const auto s = assets::load_gltf(dir / f);
    INFO(f << ": " << (s.ok() ? std::string() : s.error().message));
    CHECK(s.ok());
  }
}

// Every loader error path: truncated or corrupt files, missing buffers, out-of-range
// accessors and indices, NaN positions, unknown required extensions, bad Brume extension values.
// Each returns an Error naming the file and the element, and no scene.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "brume/assets/asset_error.hpp"
#include "brume/assets/gltf_loader.hpp"
#include "brume/assets/gltf_writer.hpp"
#include "brume/base/log.hpp"
#include "brume/scene/pavilion.hpp"
#include "glb_fixture.hpp"

using namespace brume;
using assets::AssetErrc;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

void require_error(const Result<scene::SceneData>& r, AssetErrc expected, const std::string& fragment) {
  REQUIRE_FALSE(r.ok());
  INFO(r.error().message);
  CHECK(r.error().code == assets::code(expected));
  CHECK_THAT(r.error().message, Contains(fragment));
}

Result<scene::SceneData> load_doc(const json& doc, const std::vector<std::uint8_t>& bin, const char* name) {
  return assets::load_gltf_from_memory(test::make_glb(doc, bin), name, {});
}

}  // namespace

TEST_CASE("the triangle fixture itself loads", "[null][assets]") {
  // Control for the cases below: each breaks exactly one thing of this valid file.
  const auto r = load_doc(test::triangle_doc(), test::triangle_bin(), "ok.glb");
  INFO((r.ok() ? std::string() : r.error().message));
  REQUIRE(r.ok());
  CHECK(r->meshes[0].primitives[0].triangle_count() == 1);
}

TEST_CASE("truncated and corrupt files", "[null][assets]") {
  const auto glb = *assets::write_glb(scene::build_pavilion(1));
  for (std::size_t keep : {std::size_t(3), std::size_t(16), glb.size() / 2, glb.size() - 1}) {
    const std::vector<std::uint8_t> cut(glb.begin(), glb.begin() + static_cast<std::ptrdiff_t>(keep));
    const auto r = assets::load_gltf_from_memory(cut, "cut.glb", {});
    REQUIRE_FALSE(r.ok());
    INFO(keep << ": " << r.error().message);
    CHECK_THAT(r.error().message, Contains("cut.glb: "));
    // Under 4 bytes it is not recognisably GLB and fails as JSON; otherwise the container check.
    CHECK(r.error().code == assets::code(keep < 4 ? AssetErrc::json : AssetErrc::truncated));
  }
  const std::string garbage = "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [";
  require_error(assets::load_gltf_from_memory({reinterpret_cast<const std::uint8_t*>(garbage.data()), garbage.size()},
                                              "broken.gltf", {}),
                AssetErrc::json, "broken.gltf: JSON:");
  require_error(assets::load_gltf("/nonexistent/scene.glb"), AssetErrc::io, "/nonexistent/scene.glb: cannot open");
  // Found by fuzzing: a number literal beyond a double makes nlohmann throw out_of_range, not a
  // parse error; it must still come back as an Error.
  const std::string huge = R"({"asset": {"version": "2.0"}, "scene": 7e853981852531433})";
  require_error(assets::load_gltf_from_memory({reinterpret_cast<const std::uint8_t*>(huge.data()), huge.size()},
                                              "huge.gltf", {}),
                AssetErrc::json, "huge.gltf: JSON:");
  // Meshes that are not objects (found by fuzzing too).
  json doc = test::triangle_doc();
  doc["meshes"] = json::array({7});
  const auto r = load_doc(doc, test::triangle_bin(), "mesh7.glb");
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Contains("mesh7.glb: "));
}

TEST_CASE("missing buffers name the buffer", "[null][assets]") {
  const auto dir = std::filesystem::temp_directory_path() / "brume_missing_buffer";
  std::filesystem::create_directories(dir);
  json doc = test::triangle_doc();
  doc["buffers"][0]["uri"] = "triangle.bin";
  {
    std::ofstream(dir / "triangle.gltf") << doc.dump();
  }
  std::filesystem::remove(dir / "triangle.bin");
  require_error(assets::load_gltf(dir / "triangle.gltf"), AssetErrc::missing_buffer, "buffers[0].uri 'triangle.bin': file not found");
  // With the file present (and long enough) the same document loads: the check is not spurious.
  {
    const auto bin = test::triangle_bin();
    std::ofstream(dir / "triangle.bin", std::ios::binary).write(reinterpret_cast<const char*>(bin.data()), 44);
  }
  CHECK(assets::load_gltf(dir / "triangle.gltf").ok());
  {
    std::ofstream(dir / "triangle.bin", std::ios::binary).write("abc", 3);
  }
  require_error(assets::load_gltf(dir / "triangle.gltf"), AssetErrc::missing_buffer, "3 bytes, byteLength says 44");
  std::filesystem::remove_all(dir);

  // A GLB whose buffer has no uri and no BIN chunk.
  require_error(load_doc(test::triangle_doc(), {}, "nobin.glb"), AssetErrc::missing_buffer,
                "nobin.glb: buffers[0]: no uri, and no GLB BIN chunk");
}

TEST_CASE("out-of-range accessors and views name the attribute", "[null][assets]") {
  json doc = test::triangle_doc();
  doc["accessors"][0]["count"] = 4;  // 4 * 12 bytes > the 36-byte view
  require_error(load_doc(doc, test::triangle_bin(), "count.glb"), AssetErrc::accessor_out_of_range,
                "count.glb: meshes[0].primitives[0].attributes.POSITION (accessors[0]): 4 elements");
  doc = test::triangle_doc();
  doc["bufferViews"][0]["byteLength"] = 400;  // past the 44-byte buffer
  require_error(load_doc(doc, test::triangle_bin(), "view.glb"), AssetErrc::accessor_out_of_range,
                "bufferViews[0]: bytes [0, 400) exceed buffers[0]");
  doc = test::triangle_doc();
  doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9;
  require_error(load_doc(doc, test::triangle_bin(), "idx.glb"), AssetErrc::accessor_out_of_range,
                "meshes[0].primitives[0].attributes.POSITION: accessor = 9: no such entry in accessors");
  doc = test::triangle_doc();
  doc["accessors"][1]["bufferView"] = 5;
  require_error(load_doc(doc, test::triangle_bin(), "bv.glb"), AssetErrc::accessor_out_of_range,
                "meshes[0].primitives[0].indices (accessors[1]): bufferView = 5");
  doc = test::triangle_doc();
  doc["accessors"][0]["type"] = "VEC2";
  require_error(load_doc(doc, test::triangle_bin(), "type.glb"), AssetErrc::invalid_value,
                "attributes.POSITION: accessors[0] has 2 components, the attribute needs 3");
  // An index past the vertex count.
  auto bin = test::triangle_bin();
  const std::uint16_t bad = 7;
  std::memcpy(bin.data() + 36 + 2, &bad, 2);
  require_error(load_doc(test::triangle_doc(), bin, "index.glb"), AssetErrc::accessor_out_of_range,
                "meshes[0].primitives[0].indices: element 1 = 7 is not below the vertex count 3");
}

TEST_CASE("NaN in positions names the element", "[null][assets]") {
  require_error(load_doc(test::triangle_doc(), test::triangle_bin(std::nanf("")), "nan.glb"), AssetErrc::non_finite,
                "nan.glb: meshes[0].primitives[0].attributes.POSITION: element 1 component 0 is nan");
  require_error(load_doc(test::triangle_doc(), test::triangle_bin(INFINITY), "inf.glb"), AssetErrc::non_finite,
                "element 1 component 0 is inf");
}

TEST_CASE("unknown required extensions are errors, unknown used ones a log line", "[null][assets]") {
  json doc = test::triangle_doc();
  doc["extensionsRequired"] = {"KHR_lights_punctual", "EXT_future_thing", "VENDOR_other"};
  require_error(load_doc(doc, test::triangle_bin(), "req.glb"), AssetErrc::unsupported_extension,
                "req.glb: extensionsRequired: EXT_future_thing, VENDOR_other not supported");

  doc = test::triangle_doc();
  doc["extensionsUsed"] = {"EXT_future_thing"};
  std::vector<std::string> lines;
  auto previous = set_log_sink([&](LogLevel, std::string_view m) { lines.emplace_back(m); });
  const LogLevel level = log_level();
  set_log_level(LogLevel::info);
  const auto r = load_doc(doc, test::triangle_bin(), "used.glb");
  set_log_level(level);
  set_log_sink(previous);
  CHECK(r.ok());
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Contains("ignoring optional extension EXT_future_thing"));
}

TEST_CASE("invalid Brume extension values are rejected at load", "[null][assets]") {
  json doc = test::triangle_doc();
  doc["extensions"]["BRUME_media"]["media"] = json::array({{{"extinction", {0.1, 0.1, 0.1}}, {"g", 1.0}}});
  require_error(load_doc(doc, test::triangle_bin(), "g.glb"), AssetErrc::invalid_value,
                "g.glb: extensions.BRUME_media.media[0]: ParticipatingMedium.g = 1");
  doc = test::triangle_doc();
  doc["extensions"]["BRUME_media"]["media"] = json::array({{{"extinction", {0.1, -0.1, 0.1}}}});
  require_error(load_doc(doc, test::triangle_bin(), "kt.glb"), AssetErrc::invalid_value,
                "ParticipatingMedium.extinction_per_m = (0.1, -0.1, 0.1)");
  doc = test::triangle_doc();
  doc["materials"] = json::array({{{"extensions", {{"BRUME_translucent", {{"g", -1.0}}}}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  require_error(load_doc(doc, test::triangle_bin(), "mat.glb"), AssetErrc::invalid_value,
                "materials[0]: TranslucentMaterial.g = -1");
  doc = test::triangle_doc();
  doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({{{"type", "point"}, {"intensity", -5.0}}});
  require_error(load_doc(doc, test::triangle_bin(), "light.glb"), AssetErrc::invalid_value,
                "extensions.KHR_lights_punctual.lights[0]: PointLight.intensity_w_per_sr");
  doc = test::triangle_doc();
  doc["nodes"] = json::array({{{"children", {1}}}, {{"children", {0}}}});
  require_error(load_doc(doc, test::triangle_bin(), "cycle.glb"), AssetErrc::invalid_value, "cycle.glb: nodes[");
  doc = test::triangle_doc();
  doc["nodes"][0]["mesh"] = 3;
  require_error(load_doc(doc, test::triangle_bin(), "mesh.glb"), AssetErrc::accessor_out_of_range, "nodes[0].mesh = 3");
}

TEST_CASE("an invalid scene is not exported", "[null][assets]") {
  scene::SceneData s = scene::build_pavilion(1);
  s.media[0].g = -1.0f;
  const auto file = std::filesystem::temp_directory_path() / "brume_invalid_export.glb";
  std::filesystem::remove(file);
  const Status st = assets::save_glb(s, file);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == assets::code(AssetErrc::invalid_value));
  CHECK_THAT(st.error().message, Contains("media[0]: ParticipatingMedium.g = -1"));
  CHECK_FALSE(std::filesystem::exists(file));  // nothing half-written
}

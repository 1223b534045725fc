// extras.brume_shadow on glTF lights and nodes: every accepted form, every rejected one named by
// element and field, the node's setting over its light's, and the writer's round trip.
#include <catch2/catch.hpp>
#include <variant>

#include "brume/assets/asset_error.hpp"
#include "brume/assets/gltf_loader.hpp"
#include "brume/assets/gltf_writer.hpp"
#include "brume/scene/cathedral.hpp"
#include "glb_fixture.hpp"

using namespace brume;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

// The triangle fixture plus a spot light on a second node; `light_extras` / `node_extras` are set
// as the light's and the node's extras when not null.
json doc_with_light(const json& light_extras, const json& node_extras) {
  json doc = test::triangle_doc();
  json light = {{"type", "spot"}, {"intensity", 10.0}, {"spot", {{"innerConeAngle", 0.2}, {"outerConeAngle", 0.5}}}};
  if (!light_extras.is_null()) light["extras"] = light_extras;
  doc["extensions"]["KHR_lights_punctual"]["lights"] = json::array({light});
  json node = {{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}};
  if (!node_extras.is_null()) node["extras"] = node_extras;
  doc["nodes"].push_back(node);
  doc["scenes"][0]["nodes"].push_back(1);
  return doc;
}

Result<scene::SceneData> load(const json& doc) {
  return assets::load_gltf_from_memory(test::make_glb(doc, test::triangle_bin()), "shadow.glb", {});
}

scene::LightShadow shadow_of(const scene::SceneData& s) {
  REQUIRE(s.lights.size() == 1);
  return std::get<scene::SpotLight>(s.lights[0].value).shadow;
}

}  // namespace

TEST_CASE("brume_shadow: absent is off, true is on at 1024, false is off, an object sets the resolution", "[null][assets]") {
  const json none;
  auto r = load(doc_with_light(none, none));
  REQUIRE(r.ok());
  CHECK_FALSE(shadow_of(*r).enabled);
  r = load(doc_with_light({{"brume_shadow", true}}, none));
  REQUIRE(r.ok());
  CHECK(shadow_of(*r).enabled);
  CHECK(shadow_of(*r).resolution == 1024);
  r = load(doc_with_light({{"brume_shadow", false}}, none));
  REQUIRE(r.ok());
  CHECK_FALSE(shadow_of(*r).enabled);
  for (std::int64_t res = 64; res <= 4096; res *= 2) {
    r = load(doc_with_light({{"brume_shadow", {{"resolution", res}}}}, none));
    INFO("resolution " << res);
    REQUIRE(r.ok());
    CHECK(shadow_of(*r).enabled);
    CHECK(shadow_of(*r).resolution == res);
  }
  r = load(doc_with_light({{"brume_shadow", json::object()}}, none));
  REQUIRE(r.ok());
  CHECK(shadow_of(*r).resolution == 1024);
}

TEST_CASE("brume_shadow on the node overrides its light's", "[null][assets]") {
  auto r = load(doc_with_light({{"brume_shadow", {{"resolution", 256}}}}, {{"brume_shadow", {{"resolution", 2048}}}}));
  REQUIRE(r.ok());
  CHECK(shadow_of(*r).resolution == 2048);
  r = load(doc_with_light({{"brume_shadow", true}}, {{"brume_shadow", false}}));
  REQUIRE(r.ok());
  CHECK_FALSE(shadow_of(*r).enabled);
}

TEST_CASE("bad brume_shadow values are errors naming the light or node and the field", "[null][assets]") {
  const json none;
  const auto rejected = [](const json& doc, const std::string& fragment) {
    const auto r = load(doc);
    REQUIRE_FALSE(r.ok());
    INFO(r.error().message);
    CHECK(r.error().code == assets::code(assets::AssetErrc::invalid_value));
    CHECK_THAT(r.error().message, Contains("shadow.glb") && Contains(fragment));
  };
  for (const std::int64_t bad : {0, 32, 1000, 8192, -64}) {
    INFO("resolution " << bad);
    rejected(doc_with_light({{"brume_shadow", {{"resolution", bad}}}}, none),
             "extensions.KHR_lights_punctual.lights[0].extras.brume_shadow.resolution");
  }
  rejected(doc_with_light(none, {{"brume_shadow", {{"resolution", 1000}}}}), "nodes[1].extras.brume_shadow.resolution = 1000");
  rejected(doc_with_light({{"brume_shadow", {{"resolution", 512.5}}}}, none), "brume_shadow.resolution: expected an integer");
  rejected(doc_with_light({{"brume_shadow", "yes"}}, none), "lights[0].extras.brume_shadow = \"yes\": expected true, false or an object");
  rejected(doc_with_light({{"brume_shadow", 1}}, none), "extras.brume_shadow = 1");
  rejected(doc_with_light({{"brume_shadow", {{"size", 512}}}}, none), "extras.brume_shadow.size: unknown field");
}

TEST_CASE("the writer stores each light's shadow setting and the loader reads it back (cathedral)", "[null][assets]") {
  const scene::SceneData s = scene::build_cathedral(1);
  int shadowed = 0;
  for (const auto& l : s.lights) shadowed += std::visit([](const auto& x) { return x.shadow.enabled ? 1 : 0; }, l.value);
  REQUIRE(shadowed >= 2);  // the sun and the vault spot
  auto glb = assets::write_glb(s);
  REQUIRE(glb.ok());
  auto back = assets::load_gltf_from_memory(*glb, "cathedral.glb", {});
  REQUIRE(back.ok());
  REQUIRE(back->lights.size() == s.lights.size());
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const auto a = std::visit([](const auto& x) { return x.shadow; }, s.lights[i].value);
    const auto b = std::visit([](const auto& x) { return x.shadow; }, back->lights[i].value);
    INFO("light " << i);
    CHECK(a.enabled == b.enabled);
    CHECK(a.resolution == b.resolution);
  }
}

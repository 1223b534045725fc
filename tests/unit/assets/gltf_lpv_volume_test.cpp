// BRUME_media.lpvVolumes carries LpvVolume's follow mode: boundsMode ("fixed" | "follow", fixed when
// absent) and followMarginCells; they survive export and reload, and a bad value is an error naming
// the volume and the field.
#include <catch2/catch.hpp>

#include "brume/assets/gltf_loader.hpp"
#include "brume/assets/gltf_writer.hpp"
#include "glb_fixture.hpp"

using namespace brume;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

Result<scene::SceneData> load_with_volume(const json& volume) {
  json doc = test::triangle_doc();
  doc["extensions"]["BRUME_media"] = {{"lpvVolumes", json::array({volume})}};
  doc["extensionsUsed"] = json::array({"BRUME_media"});
  return assets::load_gltf_from_memory(test::make_glb(doc, test::triangle_bin()), "lpv.glb", {});
}

json volume(json extra) {
  json v = {{"bounds", {{"min", {-1.0, 0.0, -1.0}}, {"max", {1.0, 2.0, 1.0}}}}, {"resolution", {32, 32, 32}},
            {"propagationIterations", 8}};
  for (auto& [k, val] : extra.items()) v[k] = val;
  return v;
}

}  // namespace

TEST_CASE("LpvVolume follow fields load from BRUME_media, fixed with one margin cell when absent", "[null][assets]") {
  auto plain = load_with_volume(volume(json::object()));
  INFO((plain ? std::string() : plain.error().message));
  REQUIRE(plain.ok());
  REQUIRE(plain->lpv_volumes.size() == 1);
  CHECK(plain->lpv_volumes[0].bounds_mode == scene::LpvBoundsMode::fixed);
  CHECK(plain->lpv_volumes[0].follow_margin_cells == 1);
  // The whole valid margin range at resolution 32: 0 .. 15.
  for (const int m : {0, 3, 15}) {
    auto s = load_with_volume(volume({{"boundsMode", "follow"}, {"followMarginCells", m}}));
    INFO("margin " << m << (s ? std::string() : ": " + s.error().message));
    REQUIRE(s.ok());
    CHECK(s->lpv_volumes[0].bounds_mode == scene::LpvBoundsMode::follow);
    CHECK(s->lpv_volumes[0].follow_margin_cells == static_cast<std::uint32_t>(m));
  }
}

TEST_CASE("LpvVolume follow fields survive export and reload", "[null][assets]") {
  auto s = load_with_volume(volume({{"boundsMode", "follow"}, {"followMarginCells", 2}}));
  REQUIRE(s.ok());
  auto glb = assets::write_glb(*s);
  REQUIRE(glb.ok());
  auto back = assets::load_gltf_from_memory(*glb, "lpv-back.glb", {});
  INFO((back ? std::string() : back.error().message));
  REQUIRE(back.ok());
  REQUIRE(back->lpv_volumes.size() == 1);
  CHECK(back->lpv_volumes[0].bounds_mode == scene::LpvBoundsMode::follow);
  CHECK(back->lpv_volumes[0].follow_margin_cells == 2);
}

TEST_CASE("Bad LpvVolume follow fields are errors naming the volume and the field", "[null][assets]") {
  const std::string w = "extensions.BRUME_media.lpvVolumes[0]";
  struct Case {
    json extra;
    std::string names;
  };
  const Case cases[] = {
      {{{"boundsMode", "sticky"}}, w + ".boundsMode = \"sticky\": expected \"fixed\" or \"follow\""},
      {{{"boundsMode", 1}}, w + ".boundsMode = 1"},
      {{{"followMarginCells", -1}}, w + ".followMarginCells = -1: must be >= 0"},
      {{{"followMarginCells", 2.5}}, w + ".followMarginCells: expected an integer"},
      // Half the resolution leaves no cell for the object.
      {{{"boundsMode", "follow"}, {"followMarginCells", 16}}, "follow_margin_cells = 16"},
  };
  for (const Case& c : cases) {
    INFO(c.extra.dump());
    auto s = load_with_volume(volume(c.extra));
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(s.error().message, Contains(c.names));
    if (c.names.rfind("follow_margin_cells", 0) == 0) CHECK_THAT(s.error().message, Contains(w));
  }
}

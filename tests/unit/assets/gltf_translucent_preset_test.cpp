// BRUME_translucent.preset: a measured material by name gives the published coefficients in 1/m,
// explicit fields and KHR_materials_ior override it, and a bad name is an error naming the field.
#include <catch2/catch.hpp>

#include "brume/assets/gltf_loader.hpp"
#include "glb_fixture.hpp"

using namespace brume;
using Catch::Matchers::Contains;
using nlohmann::json;

namespace {

// The triangle fixture with one material carrying `extensions`.
Result<scene::SceneData> load_with_material_extensions(const json& extensions) {
  json doc = test::triangle_doc();
  doc["materials"] = json::array({{{"extensions", extensions}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  doc["extensionsUsed"] = json::array({"BRUME_translucent"});
  if (extensions.contains("KHR_materials_ior")) doc["extensionsUsed"].push_back("KHR_materials_ior");
  return assets::load_gltf_from_memory(test::make_glb(doc, test::triangle_bin()), "preset.glb", {});
}

const scene::TranslucentMaterial& translucent_of(const scene::SceneData& s) {
  REQUIRE(s.materials.size() == 1);
  REQUIRE(s.materials[0].translucent.has_value());
  return *s.materials[0].translucent;
}

}  // namespace

TEST_CASE("BRUME_translucent.preset names a measured material: Jensen et al.'s marble in 1/m, eta 1.5", "[null][assets]") {
  // Jensen et al. 2001, Fig. 5, marble: sigma_s' = 2.19 2.62 3.00 /mm, sigma_a = 0.0021 0.0041 0.0071 /mm;
  // its diffuse reflectance column needs eta = 1.5.
  auto s = load_with_material_extensions({{"BRUME_translucent", {{"preset", "Marble"}}}});
  INFO((s ? std::string() : s.error().message));
  REQUIRE(s.ok());
  const scene::TranslucentMaterial& t = translucent_of(*s);
  CHECK(t.sigma_s_reduced_per_m.x == Approx(2190.0f));
  CHECK(t.sigma_s_reduced_per_m.y == Approx(2620.0f));
  CHECK(t.sigma_s_reduced_per_m.z == Approx(3000.0f));
  CHECK(t.sigma_a_per_m.x == Approx(2.1f));
  CHECK(t.sigma_a_per_m.y == Approx(4.1f));
  CHECK(t.sigma_a_per_m.z == Approx(7.1f));
  CHECK(t.ior == Approx(1.5f));
}

TEST_CASE("BRUME_translucent's explicit fields and KHR_materials_ior override the preset's", "[null][assets]") {
  // Wang et al.'s Table 1 "Bunny": sigma_s' 7.38 5.47 3.15 /mm, sigma_a 0.0002 0.0028 0.0163 /mm, eta 1.3.
  auto s = load_with_material_extensions(
      {{"BRUME_translucent", {{"preset", "Bunny"}, {"sigmaA", {1.0, 2.0, 3.0}}}}, {"KHR_materials_ior", {{"ior", 1.45}}}});
  INFO((s ? std::string() : s.error().message));
  REQUIRE(s.ok());
  const scene::TranslucentMaterial& t = translucent_of(*s);
  CHECK(t.sigma_a_per_m == glm::vec3(1.0f, 2.0f, 3.0f));
  CHECK(t.sigma_s_reduced_per_m.x == Approx(7380.0f));
  CHECK(t.sigma_s_reduced_per_m.z == Approx(3150.0f));
  CHECK(t.ior == Approx(1.45f));
}

TEST_CASE("A bad BRUME_translucent.preset is an error naming the material, the field and the known names", "[null][assets]") {
  auto unknown = load_with_material_extensions({{"BRUME_translucent", {{"preset", "jade"}}}});
  REQUIRE_FALSE(unknown.ok());
  CHECK_THAT(unknown.error().message, Contains("preset.glb: materials[0].extensions.BRUME_translucent.preset") && Contains("'jade'") &&
                                          Contains("marble"));
  auto not_a_name = load_with_material_extensions({{"BRUME_translucent", {{"preset", 3}}}});
  REQUIRE_FALSE(not_a_name.ok());
  CHECK_THAT(not_a_name.error().message, Contains("BRUME_translucent.preset") && Contains("expected a preset name"));
}

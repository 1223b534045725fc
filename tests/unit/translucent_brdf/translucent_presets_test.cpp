// The presets against the published tables: the unit conversion, and Jensen's diffuse-reflectance
// column, which the dipole's closed-form total reproduces from each row's own coefficients.
#include <catch2/catch.hpp>
#include <set>
#include <string>

#include "brume/translucent_brdf/dipole.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"
#include "brume/scene/scene_error.hpp"
#include "brume/scene/translucent_presets.hpp"

using namespace brume;
using namespace brume::translucent_brdf;

TEST_CASE("Presets convert the tables' 1/mm to 1/m and carry the table's eta", "[null][translucent_brdf]") {
  const Result<scene::TranslucentMaterial> marble = scene::find_translucent_preset("marble");
  REQUIRE(marble.ok());
  CHECK(marble->sigma_s_reduced_per_m.x == Approx(2190.0f));
  CHECK(marble->sigma_s_reduced_per_m.y == Approx(2620.0f));
  CHECK(marble->sigma_s_reduced_per_m.z == Approx(3000.0f));
  CHECK(marble->sigma_a_per_m.x == Approx(2.1f));
  CHECK(marble->sigma_a_per_m.z == Approx(7.1f));
  CHECK(marble->ior == Approx(1.5f));
  const Result<scene::TranslucentMaterial> bunny = scene::find_translucent_preset("Bunny");
  REQUIRE(bunny.ok());
  CHECK(bunny->sigma_s_reduced_per_m.x == Approx(7380.0f));
  CHECK(bunny->sigma_a_per_m.x == Approx(0.2f));
  CHECK(bunny->ior == Approx(1.3f));
  // Every preset is a valid scene material.
  for (const scene::TranslucentPresetRow& row : scene::translucent_preset_rows()) {
    INFO(row.name);
    CHECK(scene::validate(scene::to_translucent_material(row)).ok());
  }
}

TEST_CASE("Preset names: all of the two tables, case-insensitive, unknown names rejected by name", "[null][translucent_brdf]") {
  std::set<std::string> names;
  for (const scene::TranslucentPresetRow& row : scene::translucent_preset_rows()) names.insert(std::string(row.name));
  CHECK(names.size() == scene::translucent_preset_rows().size());  // no duplicates
  for (const char* n : {"Sphere", "Dinosaur", "Bunny", "Dragon", "apple", "chicken1", "chicken2", "cream", "ketchup",
                        "marble", "potato", "skimmilk", "skin1", "skin2", "spectralon", "wholemilk"})
    CHECK(names.count(n) == 1);
  CHECK(scene::find_translucent_preset("SKIN1").ok());
  CHECK(scene::find_translucent_preset("dragon").ok());
  const Result<scene::TranslucentMaterial> bad = scene::find_translucent_preset("jade");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().code == static_cast<int>(scene::SceneErrc::unknown_preset));
  CHECK_THAT(bad.error().message, Catch::Contains("'jade'") && Catch::Contains("marble"));
  CHECK_FALSE(scene::find_translucent_preset("").ok());
  CHECK_FALSE(scene::find_translucent_preset("marble ").ok());
}

TEST_CASE("The dipole's Rd_total reproduces each table's diffuse reflectance column", "[null][translucent_brdf]") {
  for (const scene::TranslucentPresetRow& row : scene::translucent_preset_rows()) {
    for (std::size_t ch = 0; ch < 3; ++ch) {
      INFO(row.name << " channel " << ch);
      const DipoleMaterial m{row.sigma_s_prime_per_mm[ch], row.sigma_a_per_mm[ch], row.eta};
      REQUIRE(validate(m).ok());
      const double rd = dipole_rd_total(m);
      const std::string_view n = row.name;
      // Two printed columns do not belong to their row: Dragon's (Wang et al.) is skimmilk's, and
      // chicken1's blue (copied as Dinosaur's) is 0.10 where its sigma give 0.126 at any eta in [1, 1.5].
      if (n == "Dragon") {
        const double skin2[] = {0.63, 0.44, 0.34};
        CHECK(std::fabs(rd - skin2[ch]) < 0.01);
        CHECK(std::fabs(rd - row.diffuse_reflectance[ch]) > 0.15);
        continue;
      }
      if ((n == "Dinosaur" || n == "chicken1") && ch == 2) {
        CHECK(rd == Approx(0.1264).margin(5e-4));
        continue;
      }
      // The column is printed to two digits (+-0.005); Jensen's Fdr fit is within ~1e-3 of the
      // integral, which moves Rd_total by less than 0.003 here.
      CHECK(std::fabs(rd - row.diffuse_reflectance[ch]) < 0.01);
    }
  }
}

TEST_CASE("Marble's column needs eta = 1.5: at 1.3 the dipole misses it by 0.05", "[null][translucent_brdf]") {
  const Result<scene::TranslucentPresetRow> row = scene::find_translucent_preset_row("marble");
  REQUIRE(row.ok());
  const DipoleMaterial at13{row->sigma_s_prime_per_mm[2], row->sigma_a_per_mm[2], 1.3};
  const DipoleMaterial at15{row->sigma_s_prime_per_mm[2], row->sigma_a_per_mm[2], 1.5};
  CHECK(std::fabs(dipole_rd_total(at13) - 0.75) > 0.04);
  CHECK(std::fabs(dipole_rd_total(at15) - 0.75) < 0.005);
}

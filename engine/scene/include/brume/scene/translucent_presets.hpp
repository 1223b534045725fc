// Named translucent materials: the BRDF-SSS paper's Table 1 (Wang et al.: Sphere, Dinosaur, Bunny,
// Dragon) and Jensen et al. 2001's measured set (Fig. 5 of "A Practical Model for Subsurface Light
// Transport": apple, chicken1, chicken2, cream, ketchup, marble, potato, skimmilk, skin1, skin2,
// spectralon, wholemilk).
//
// The tables give sigma_s' and sigma_a per RGB in 1/mm; TranslucentMaterial holds 1/m, so every
// coefficient is multiplied by 1000 here. Wang et al. list eta = 1.3 for all four. Jensen's
// diffuse-reflectance column is the dipole's total reflectance at eta = 1.3 for every row but
// marble, whose column needs eta = 1.5 (the presets test shows both): marble carries 1.5, the
// rest 1.3. Two columns are not the dipole of their own row: chicken1's (= Dinosaur's) blue 0.10
// (the row gives 0.126 at any eta) and Dragon's 0.81 0.81 0.69 (skimmilk's; the row is skin2's).
// Names match case-insensitively. They are scene data (any technique renders them; glTF's
// BRUME_translucent names them with "preset"), so they live with the components.
#pragma once

#include <array>
#include <span>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/scene/translucent_material.hpp"

namespace brume::scene {

// One row of a table as published (1/mm), with the table's diffuse reflectance column.
struct TranslucentPresetRow {
  std::string_view name;
  std::array<double, 3> sigma_s_prime_per_mm;
  std::array<double, 3> sigma_a_per_mm;
  std::array<double, 3> diffuse_reflectance;  // the table's Rd column (two digits)
  double eta;
  std::string_view source;  // "Wang et al. 2012, Table 1" or "Jensen et al. 2001, Fig. 5"
};

[[nodiscard]] std::span<const TranslucentPresetRow> translucent_preset_rows();

// The row as a scene material: sigma in 1/m, ior = eta, g = 0 (the tables give reduced
// scattering only), transmission 0, homogeneous.
[[nodiscard]] TranslucentMaterial to_translucent_material(const TranslucentPresetRow& row);

// The preset called `name`; an unknown name is an error naming it and listing the known ones.
[[nodiscard]] Result<TranslucentMaterial> find_translucent_preset(std::string_view name);
[[nodiscard]] Result<TranslucentPresetRow> find_translucent_preset_row(std::string_view name);

}  // namespace brume::scene

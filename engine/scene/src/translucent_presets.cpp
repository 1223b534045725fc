// The published tables, as printed (1/mm), and their conversion to scene materials (1/m).
#include "brume/scene/translucent_presets.hpp"

#include <cctype>
#include <string>

#include "brume/scene/scene_error.hpp"

namespace brume::scene {
namespace {

constexpr std::string_view kWang = "Wang et al. 2012, Table 1";
constexpr std::string_view kJensen = "Jensen et al. 2001, Fig. 5";

constexpr TranslucentPresetRow kRows[] = {
    {"Sphere", {2.29, 2.39, 1.97}, {0.003, 0.0034, 0.046}, {0.85, 0.84, 0.53}, 1.3, kWang},
    {"Dinosaur", {0.15, 0.21, 0.38}, {0.015, 0.077, 0.19}, {0.31, 0.15, 0.10}, 1.3, kWang},
    {"Bunny", {7.38, 5.47, 3.15}, {0.0002, 0.0028, 0.0163}, {0.98, 0.90, 0.73}, 1.3, kWang},
    {"Dragon", {1.09, 1.59, 1.79}, {0.013, 0.07, 0.145}, {0.81, 0.81, 0.69}, 1.3, kWang},
    {"apple", {2.29, 2.39, 1.97}, {0.0030, 0.0034, 0.046}, {0.85, 0.84, 0.53}, 1.3, kJensen},
    {"chicken1", {0.15, 0.21, 0.38}, {0.015, 0.077, 0.19}, {0.31, 0.15, 0.10}, 1.3, kJensen},
    {"chicken2", {0.19, 0.25, 0.32}, {0.018, 0.088, 0.20}, {0.32, 0.16, 0.10}, 1.3, kJensen},
    {"cream", {7.38, 5.47, 3.15}, {0.0002, 0.0028, 0.0163}, {0.98, 0.90, 0.73}, 1.3, kJensen},
    {"ketchup", {0.18, 0.07, 0.03}, {0.061, 0.97, 1.45}, {0.16, 0.01, 0.00}, 1.3, kJensen},
    {"marble", {2.19, 2.62, 3.00}, {0.0021, 0.0041, 0.0071}, {0.83, 0.79, 0.75}, 1.5, kJensen},
    {"potato", {0.68, 0.70, 0.55}, {0.0024, 0.0090, 0.12}, {0.77, 0.62, 0.21}, 1.3, kJensen},
    {"skimmilk", {0.70, 1.22, 1.90}, {0.0014, 0.0025, 0.0142}, {0.81, 0.81, 0.69}, 1.3, kJensen},
    {"skin1", {0.74, 0.88, 1.01}, {0.032, 0.17, 0.48}, {0.44, 0.22, 0.13}, 1.3, kJensen},
    {"skin2", {1.09, 1.59, 1.79}, {0.013, 0.070, 0.145}, {0.63, 0.44, 0.34}, 1.3, kJensen},
    {"spectralon", {11.6, 20.4, 14.9}, {0.00, 0.00, 0.00}, {1.00, 1.00, 1.00}, 1.3, kJensen},
    {"wholemilk", {2.55, 3.21, 3.77}, {0.0011, 0.0024, 0.014}, {0.91, 0.88, 0.76}, 1.3, kJensen},
};

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  return true;
}

}  // namespace

std::span<const TranslucentPresetRow> translucent_preset_rows() { return kRows; }

TranslucentMaterial to_translucent_material(const TranslucentPresetRow& row) {
  constexpr double kPerMmToPerM = 1000.0;
  TranslucentMaterial m;
  m.ior = static_cast<float>(row.eta);
  for (int c = 0; c < 3; ++c) {
    const auto i = static_cast<std::size_t>(c);
    m.sigma_s_reduced_per_m[c] = static_cast<float>(row.sigma_s_prime_per_mm[i] * kPerMmToPerM);
    m.sigma_a_per_m[c] = static_cast<float>(row.sigma_a_per_mm[i] * kPerMmToPerM);
  }
  return m;
}

Result<TranslucentPresetRow> find_translucent_preset_row(std::string_view name) {
  for (const TranslucentPresetRow& r : kRows)
    if (same_name(r.name, name)) return r;
  std::string known;
  for (const TranslucentPresetRow& r : kRows) {
    if (!known.empty()) known += ", ";
    known += r.name;
  }
  return make_error(SceneErrc::unknown_preset, "translucent preset '{}' is not known (known: {})", name,
                    known);
}

Result<TranslucentMaterial> find_translucent_preset(std::string_view name) {
  auto row = find_translucent_preset_row(name);
  if (!row) return row.error();
  return to_translucent_material(*row);
}

}  // namespace brume::scene

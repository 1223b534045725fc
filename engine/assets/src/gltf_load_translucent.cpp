// The translucency extensions of a material: Khronos's transmission, IOR and volume, then
// BRUME_translucent's subsurface coefficients over the defaults they imply.
#include <limits>

#include "brume/assets/light_units.hpp"
#include "brume/scene/translucent_presets.hpp"
#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

Status load_translucent(const json& ext, const std::string& w, Material& m) {
  const json* tr = jf::find(ext, "KHR_materials_transmission");
  const json* ior = jf::find(ext, "KHR_materials_ior");
  const json* vol = jf::find(ext, "KHR_materials_volume");
  const json* brume = jf::find(ext, "BRUME_translucent");
  if (tr == nullptr && ior == nullptr && vol == nullptr && brume == nullptr) return {};
  TranslucentMaterial t;
  if (tr != nullptr) {
    auto f = jf::number_f(*tr, w + ".KHR_materials_transmission", "transmissionFactor", 0.0);
    if (!f) return f.error();
    t.transmission = *f;
  }
  if (ior != nullptr) {
    auto f = jf::number_f(*ior, w + ".KHR_materials_ior", "ior", 1.5);
    if (!f) return f.error();
    t.ior = *f;
  }
  if (vol != nullptr) {
    const std::string vw = w + ".KHR_materials_volume";
    auto th = jf::number_f(*vol, vw, "thicknessFactor", 0.0);
    if (!th) return th.error();
    t.thickness_m = *th;
    auto dist = jf::number_f(*vol, vw, "attenuationDistance", std::numeric_limits<double>::infinity());
    if (!dist) {
      // number() rejects non-finite values; an absent distance is the spec's +infinity.
      return dist.error();
    }
    t.attenuation_distance_m = *dist;
    auto col = jf::vec<3>(*vol, vw, "attenuationColor", glm::vec3(1.0f));
    if (!col) return col.error();
    t.attenuation_color = *col;
  }
  // Defaults from the Khronos extensions; BRUME_translucent then overrides them.
  t.sigma_a_per_m = sigma_a_from_volume(t.attenuation_color, t.attenuation_distance_m);
  if (brume != nullptr) {
    const std::string bw = w + ".BRUME_translucent";
    // A measured material by name (Wang et al.'s Table 1, Jensen et al.'s set): its coefficients and
    // eta are the defaults the explicit fields below override; KHR_materials_ior, if given, keeps its ior.
    glm::vec3 sigma_s_default(0.0f);
    if (const json* preset = jf::find(*brume, "preset")) {
      if (!preset->is_string()) return make_error(jf::kInvalid, "{}.preset: expected a preset name, got {}", bw, preset->dump());
      auto named = find_translucent_preset(preset->get<std::string>());
      if (!named) return make_error(jf::kInvalid, "{}.preset: {}", bw, named.error().message);
      t.sigma_a_per_m = named->sigma_a_per_m;
      sigma_s_default = named->sigma_s_reduced_per_m;
      if (ior == nullptr) t.ior = named->ior;
    }
    auto sa = jf::vec<3>(*brume, bw, "sigmaA", t.sigma_a_per_m);
    if (!sa) return sa.error();
    t.sigma_a_per_m = *sa;
    auto ss = jf::vec<3>(*brume, bw, "sigmaSReduced", sigma_s_default);
    if (!ss) return ss.error();
    t.sigma_s_reduced_per_m = *ss;
    auto g = jf::number_f(*brume, bw, "g", 0.0);
    if (!g) return g.error();
    t.g = *g;
    auto grid = jf::integer(*brume, bw, "densityGrid", -1, -1);
    if (!grid) return grid.error();
    t.density_grid = static_cast<std::int32_t>(*grid);
  }
  m.translucent = t;
  return {};
}

}  // namespace brume::assets::gltf_load

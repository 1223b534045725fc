// KHR_lights_punctual: photometric glTF units to Brume's radiometric ones, BRUME_light on
// directional lights, extras.brume_shadow (gltf_light_shadow.hpp).
#include <variant>

#include "brume/assets/light_units.hpp"
#include "gltf_light_shadow.hpp"
#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

Status load_lights(const LoadContext& cx, SceneData& s) {
  const json& ext = jf::object_or_empty(cx.root, "extensions");
  const json& punctual = jf::object_or_empty(ext, "KHR_lights_punctual");
  const json* lights = jf::find(punctual, "lights");
  if (lights == nullptr) return {};
  if (!lights->is_array()) return make_error(jf::kInvalid, "extensions.KHR_lights_punctual.lights: expected an array");
  for (std::size_t i = 0; i < lights->size(); ++i) {
    const json& lj = (*lights)[i];
    const std::string w = fmt::format("extensions.KHR_lights_punctual.lights[{}]", i);
    Light l;
    if (const json* n = jf::find(lj, "name"); n != nullptr && n->is_string()) l.name = n->get<std::string>();
    double colour[3] = {1.0, 1.0, 1.0};
    if (const json* c = jf::find(lj, "color"); c != nullptr) {
      if (!c->is_array() || c->size() != 3) return make_error(jf::kInvalid, "{}.color: expected 3 numbers", w);
      for (std::size_t k = 0; k < 3; ++k) {
        if (!(*c)[k].is_number()) return make_error(jf::kInvalid, "{}.color[{}]: expected a number", w, k);
        colour[k] = (*c)[k].get<double>();
      }
    }
    auto intensity = jf::number(lj, w, "intensity", 1.0);
    if (!intensity) return intensity.error();
    auto range = jf::number_f(lj, w, "range", 0.0);
    if (!range) return range.error();
    const glm::vec3 radiometric = gltf_to_radiometric(colour, *intensity);
    const json* type = jf::find(lj, "type");
    const std::string t = type != nullptr && type->is_string() ? type->get<std::string>() : "";
    if (t == "point") {
      l.value = PointLight{radiometric, *range, {}};
    } else if (t == "spot") {
      const json& spot = jf::object_or_empty(lj, "spot");
      auto inner = jf::number_f(spot, w + ".spot", "innerConeAngle", 0.0);
      if (!inner) return inner.error();
      auto outer = jf::number_f(spot, w + ".spot", "outerConeAngle", 0.7853981633974483);
      if (!outer) return outer.error();
      l.value = SpotLight{radiometric, *range, *inner, *outer, {}};
    } else if (t == "directional") {
      const json& bl = jf::object_or_empty(jf::object_or_empty(lj, "extensions"), "BRUME_light");
      auto radius = jf::number_f(bl, w + ".extensions.BRUME_light", "angularRadius", 0.0);
      if (!radius) return radius.error();
      l.value = DirectionalLight{radiometric, *radius, {}};
    } else {
      return make_error(jf::kInvalid, "{}.type = '{}': expected point, spot or directional", w, t);
    }
    BRUME_TRY(std::visit([&](auto& x) { return read_light_shadow(lj, w, x.shadow); }, l.value));
    const Status v = std::visit([](const auto& x) { return validate(x); }, l.value);
    if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
    s.lights.push_back(std::move(l));
  }
  return {};
}

}  // namespace brume::assets::gltf_load

// `extras.brume_shadow` on a glTF light or on the node that instances it: a light's shadow setting.
//
//   "brume_shadow": true                  on, the default resolution (1024)
//   "brume_shadow": false                 off
//   "brume_shadow": {"resolution": 2048}  on, 2048 texels per side (a power of two in [64, 4096])
//
// A node's setting overrides its light's (glTF lights may be shared: the last node read wins).
#pragma once

#include <string>

#include "brume/scene/light_shadow.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

// Reads obj.extras.brume_shadow into `shadow`; leaves it unchanged when absent. `where` names obj.
inline Status read_light_shadow(const nlohmann::json& obj, const std::string& where, scene::LightShadow& shadow) {
  namespace jf = json_fields;
  const nlohmann::json* v = jf::find(jf::object_or_empty(obj, "extras"), "brume_shadow");
  if (v == nullptr) return {};
  const std::string field = where + ".extras.brume_shadow";
  if (v->is_boolean()) {
    shadow = scene::LightShadow{v->get<bool>(), scene::LightShadow{}.resolution};
    return {};
  }
  if (!v->is_object())
    return make_error(jf::kInvalid, "{} = {}: expected true, false or an object {{\"resolution\": N}}", field, v->dump());
  for (const auto& [key, value] : v->items()) {
    if (key != "resolution") return make_error(jf::kInvalid, "{}.{}: unknown field (expected resolution)", field, key);
  }
  auto r = jf::integer(*v, field, "resolution", std::int64_t{scene::LightShadow{}.resolution}, 0);
  if (!r) return r.error();
  const std::int64_t n = *r;
  if (n < scene::kMinShadowResolution || n > scene::kMaxShadowResolution || (n & (n - 1)) != 0)
    return make_error(jf::kInvalid, "{}.resolution = {}: must be a power of two in [{}, {}]", field, n,
                      scene::kMinShadowResolution, scene::kMaxShadowResolution);
  shadow = scene::LightShadow{true, static_cast<std::uint32_t>(n)};
  return {};
}

// The extras value the writer stores for an enabled shadow (none is written for a disabled one).
inline nlohmann::json light_shadow_json(const scene::LightShadow& s) { return {{"resolution", s.resolution}}; }

}  // namespace brume::assets::gltf_load

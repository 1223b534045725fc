// Material: glTF 2.0 metallic-roughness parameters, plus optional subsurface (TranslucentMaterial).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <optional>
#include <string>

#include "brume/base/error.hpp"
#include "brume/scene/translucent_material.hpp"

namespace brume::scene {

enum class AlphaMode { opaque, mask, blend };

struct Material {
  std::string name;
  glm::vec4 base_color_factor{1.0f};  // linear RGBA
  float metallic_factor = 1.0f;       // glTF's defaults, so an empty glTF material reads back the same
  float roughness_factor = 1.0f;
  glm::vec3 emissive_factor{0.0f};    // linear RGB multiplier of the emissive texture (or 1)
  std::int32_t base_color_texture = -1;  // indices into SceneData::textures, -1 = none
  std::int32_t metallic_roughness_texture = -1;
  std::int32_t normal_texture = -1;
  std::int32_t occlusion_texture = -1;
  std::int32_t emissive_texture = -1;
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;
  bool double_sided = false;
  std::optional<TranslucentMaterial> translucent;
};

// Factors finite and within glTF's ranges; the translucent block validated when present.
[[nodiscard]] Status validate(const Material& m);

}  // namespace brume::scene

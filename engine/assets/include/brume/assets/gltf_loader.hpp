// glTF 2.0 loading (.gltf / .glb, tinygltf + Draco) into a plain scene::SceneData.
//
// Either the whole scene loads or an Error names the file and the element
// ("pavilion.glb: meshes[2].primitives[0].attributes.POSITION: ..."); nothing partial is returned.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::assets {

// Chooses GLB or JSON by the content's first bytes, not by the extension.
[[nodiscard]] Result<scene::SceneData> load_gltf(const std::filesystem::path& file);

// The same from memory; `name` prefixes errors, `base_dir` resolves external URIs (may be empty:
// then external buffers fail as missing).
[[nodiscard]] Result<scene::SceneData> load_gltf_from_memory(std::span<const std::uint8_t> bytes, std::string_view name,
                                                             const std::filesystem::path& base_dir);

}  // namespace brume::assets

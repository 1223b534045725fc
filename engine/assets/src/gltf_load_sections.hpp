// The glTF loader's sections, one per part of the file, each reading the JSON (every field
// type-checked, every error naming its element) into a SceneData. gltf_loader.cpp runs them in the
// order their references need: meshes, materials, images and textures, cameras, lights, media, nodes.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "accessor_reader.hpp"
#include "brume/base/error.hpp"
#include "brume/scene/scene_data.hpp"

namespace tinygltf {
class Model;
}

namespace brume::assets::gltf_load {

struct LoadContext {
  const nlohmann::json& root;  // the file's JSON, Draco extensions moved aside (defer_draco)
  BufferSource src;

  // root[key] when it is an array; otherwise an empty one (an absent section has no elements).
  [[nodiscard]] const nlohmann::json& array(const char* key) const {
    static const nlohmann::json kEmpty = nlohmann::json::array();
    const auto it = root.find(key);
    return it != root.end() && it->is_array() ? *it : kEmpty;
  }
};

// gltf_load_meshes.cpp: meshes and their primitives (accessors or a Draco stream, triangle lists).
[[nodiscard]] Status load_meshes(const LoadContext& cx, scene::SceneData& s);

// gltf_load_draco.cpp: KHR_draco_mesh_compression. tinygltf's own Draco decoder indexes buffer views
// and attributes without bounds checks, so defer_draco renames the extension (and moves the
// primitive's indices into it) before tinygltf parses the file, and decode_draco decodes it here.
inline constexpr const char* kDeferredDraco = "BRUME_draco_deferred";
[[nodiscard]] Status defer_draco(nlohmann::json& root);
[[nodiscard]] Status decode_draco(const BufferSource& src, const nlohmann::json& ext, const nlohmann::json& attrs,
                                  const std::string& pw, scene::Primitive& prim, std::vector<std::uint32_t>& indices);

// gltf_load_materials.cpp: materials (metallic-roughness, textures slots, alpha), then images and
// textures (after materials: a texture's colour space follows from the slots that use it).
[[nodiscard]] Status load_materials(const LoadContext& cx, scene::SceneData& s);
[[nodiscard]] Status load_images(const LoadContext& cx, const tinygltf::Model& model, scene::SceneData& s);

// gltf_load_translucent.cpp: KHR_materials_transmission / _ior / _volume and BRUME_translucent on
// one material's `extensions` object (`w` names it in errors).
[[nodiscard]] Status load_translucent(const nlohmann::json& ext, const std::string& w, scene::Material& m);

// gltf_load_lights.cpp: KHR_lights_punctual, with BRUME_light's angular radius on directional lights.
[[nodiscard]] Status load_lights(const LoadContext& cx, scene::SceneData& s);

// gltf_load_media.cpp: the BRUME_media extension (density grids, media, LPV and cloud volumes, sky).
[[nodiscard]] Status load_media(const LoadContext& cx, scene::SceneData& s);

// gltf_load_nodes.cpp: cameras, and the node forest (parents first, TRS or matrix, references checked).
[[nodiscard]] Status load_cameras(const LoadContext& cx, scene::SceneData& s);
[[nodiscard]] Status load_nodes(const LoadContext& cx, scene::SceneData& s);

// Groups a flat float array into N-component vectors (accessor and Draco reads).
template <int N>
[[nodiscard]] std::vector<glm::vec<N, float>> to_vecs(const std::vector<float>& f) {
  std::vector<glm::vec<N, float>> out(f.size() / N);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < N; ++c) out[i][c] = f[i * N + static_cast<std::size_t>(c)];
  return out;
}

}  // namespace brume::assets::gltf_load

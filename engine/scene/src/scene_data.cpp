// SceneData validation (components and cross-references) and world transforms.
#include "brume/scene/scene_data.hpp"

#include "brume/scene/scene_error.hpp"

namespace brume::scene {
namespace {

constexpr int kInvalid = code(SceneErrc::invalid_scene);

Status index_in_range(std::string_view where, const char* field, std::int32_t index, std::size_t count,
                      const char* array) {
  if (index < kNone || (index >= 0 && static_cast<std::size_t>(index) >= count)) {
    return make_error(kInvalid, "{}.{} = {}: not -1 and not an index into {} ({} entries)", where, field, index, array,
                      count);
  }
  return {};
}

template <class T>
Status validate_each(const std::vector<T>& items, const char* array) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Status s = validate(items[i]);
    if (!s) return s.error().with_context(fmt::format("{}[{}]", array, i));
  }
  return {};
}

}  // namespace

Status validate(const SceneData& s) {
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const Node& n = s.nodes[i];
    const std::string where = fmt::format("nodes[{}]", i);
    if (n.parent != kNone && (n.parent < 0 || static_cast<std::size_t>(n.parent) >= i)) {
      return make_error(kInvalid, "{}.parent = {}: parents must come before their children", where, n.parent);
    }
    BRUME_TRY(index_in_range(where, "mesh", n.mesh, s.meshes.size(), "meshes"));
    BRUME_TRY(index_in_range(where, "camera", n.camera, s.cameras.size(), "cameras"));
    BRUME_TRY(index_in_range(where, "light", n.light, s.lights.size(), "lights"));
    const Status t = validate(n.local);
    if (!t) return t.error().with_context(where);
  }
  for (std::size_t m = 0; m < s.meshes.size(); ++m) {
    for (std::size_t p = 0; p < s.meshes[m].primitives.size(); ++p) {
      const Primitive& prim = s.meshes[m].primitives[p];
      const std::string where = fmt::format("meshes[{}].primitives[{}]", m, p);
      const Status st = validate(prim);
      if (!st) return st.error().with_context(where);
      BRUME_TRY(index_in_range(where, "material", prim.material, s.materials.size(), "materials"));
    }
  }
  BRUME_TRY(validate_each(s.materials, "materials"));
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const Material& m = s.materials[i];
    const std::string where = fmt::format("materials[{}]", i);
    for (const auto& [field, tex] :
         {std::pair{"base_color_texture", m.base_color_texture}, std::pair{"metallic_roughness_texture", m.metallic_roughness_texture},
          std::pair{"normal_texture", m.normal_texture}, std::pair{"occlusion_texture", m.occlusion_texture},
          std::pair{"emissive_texture", m.emissive_texture}}) {
      BRUME_TRY(index_in_range(where, field, tex, s.textures.size(), "textures"));
    }
    if (m.translucent) {
      BRUME_TRY(index_in_range(where, "translucent.density_grid", m.translucent->density_grid, s.grids.size(), "grids"));
    }
  }
  for (std::size_t i = 0; i < s.textures.size(); ++i) {
    if (s.textures[i].image < 0) {
      return make_error(kInvalid, "textures[{}].image = {}: a texture needs an image", i, s.textures[i].image);
    }
    BRUME_TRY(index_in_range(fmt::format("textures[{}]", i), "image", s.textures[i].image, s.images.size(), "images"));
  }
  for (std::size_t i = 0; i < s.images.size(); ++i) {
    const ImageData& im = s.images[i];
    if (im.rgba8.size() != static_cast<std::size_t>(im.width) * im.height * 4) {
      return make_error(kInvalid, "images[{}]: {} bytes for {}x{} RGBA8", i, im.rgba8.size(), im.width, im.height);
    }
  }
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Status st = std::visit([](const auto& l) { return validate(l); }, s.lights[i].value);
    if (!st) return st.error().with_context(fmt::format("lights[{}]", i));
  }
  BRUME_TRY(validate_each(s.cameras, "cameras"));
  BRUME_TRY(validate_each(s.media, "media"));
  BRUME_TRY(validate_each(s.lpv_volumes, "lpv_volumes"));
  BRUME_TRY(validate_each(s.cloud_volumes, "cloud_volumes"));
  for (std::size_t i = 0; i < s.cloud_volumes.size(); ++i) {
    BRUME_TRY(index_in_range(fmt::format("cloud_volumes[{}]", i), "density_grid", s.cloud_volumes[i].density_grid,
                             s.grids.size(), "grids"));
  }
  BRUME_TRY(validate_each(s.grids, "grids"));
  if (s.sky) {
    const Status st = validate(*s.sky);
    if (!st) return st.error().with_context("sky");
  }
  return {};
}

std::vector<glm::mat4> world_matrices(const SceneData& s) {
  std::vector<glm::mat4> world(s.nodes.size());
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const Node& n = s.nodes[i];
    BRUME_ASSERT(n.parent < static_cast<std::int32_t>(i), "nodes must be stored parents first");
    const glm::mat4 local = to_matrix(n.local);
    world[i] = n.parent == kNone ? local : world[static_cast<std::size_t>(n.parent)] * local;
  }
  return world;
}

}  // namespace brume::scene

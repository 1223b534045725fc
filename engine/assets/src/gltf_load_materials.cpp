// glTF materials (core metallic-roughness, texture slots, alpha, double-sided), images and textures.
#include <tiny_gltf.h>

#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

namespace {

Status texture_ref(const LoadContext& cx, const json& obj, const std::string& where, const char* key, std::int32_t& out) {
  const json* t = jf::find(obj, key);
  if (t == nullptr) return {};
  auto index = jf::integer(*t, where + "." + key, "index", std::nullopt);
  if (!index) return index.error();
  BRUME_TRY(jf::check_index(*index, cx.array("textures").size(), where + "." + key + ".index", "textures"));
  out = static_cast<std::int32_t>(*index);
  return {};
}

}  // namespace

Status load_materials(const LoadContext& cx, SceneData& s) {
  const json& mats = cx.array("materials");
  for (std::size_t i = 0; i < mats.size(); ++i) {
    const json& mj = mats[i];
    const std::string w = fmt::format("materials[{}]", i);
    Material m;
    if (const json* n = jf::find(mj, "name"); n != nullptr && n->is_string()) m.name = n->get<std::string>();
    const json& pbr = jf::object_or_empty(mj, "pbrMetallicRoughness");
    const std::string pw = w + ".pbrMetallicRoughness";
    auto base = jf::vec<4>(pbr, pw, "baseColorFactor", glm::vec4(1.0f));
    if (!base) return base.error();
    m.base_color_factor = *base;
    auto metallic = jf::number_f(pbr, pw, "metallicFactor", 1.0);
    if (!metallic) return metallic.error();
    m.metallic_factor = *metallic;
    auto rough = jf::number_f(pbr, pw, "roughnessFactor", 1.0);
    if (!rough) return rough.error();
    m.roughness_factor = *rough;
    BRUME_TRY(texture_ref(cx, pbr, pw, "baseColorTexture", m.base_color_texture));
    BRUME_TRY(texture_ref(cx, pbr, pw, "metallicRoughnessTexture", m.metallic_roughness_texture));
    BRUME_TRY(texture_ref(cx, mj, w, "normalTexture", m.normal_texture));
    BRUME_TRY(texture_ref(cx, mj, w, "occlusionTexture", m.occlusion_texture));
    BRUME_TRY(texture_ref(cx, mj, w, "emissiveTexture", m.emissive_texture));
    auto emissive = jf::vec<3>(mj, w, "emissiveFactor", glm::vec3(0.0f));
    if (!emissive) return emissive.error();
    m.emissive_factor = *emissive;
    if (const json* a = jf::find(mj, "alphaMode"); a != nullptr) {
      const std::string mode = a->is_string() ? a->get<std::string>() : a->dump();
      if (mode == "OPAQUE") m.alpha_mode = AlphaMode::opaque;
      else if (mode == "MASK") m.alpha_mode = AlphaMode::mask;
      else if (mode == "BLEND") m.alpha_mode = AlphaMode::blend;
      else return make_error(jf::kInvalid, "{}.alphaMode = {}: expected OPAQUE, MASK or BLEND", w, mode);
    }
    auto cutoff = jf::number_f(mj, w, "alphaCutoff", 0.5);
    if (!cutoff) return cutoff.error();
    m.alpha_cutoff = *cutoff;
    if (const json* d = jf::find(mj, "doubleSided"); d != nullptr && d->is_boolean()) m.double_sided = d->get<bool>();
    BRUME_TRY(load_translucent(jf::object_or_empty(mj, "extensions"), w + ".extensions", m));
    const Status v = validate(m);
    if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
    s.materials.push_back(std::move(m));
  }
  // Texture colour spaces follow from use: colour-valued slots are sRGB-encoded (glTF 3.9.2).
  return {};
}

Status load_images(const LoadContext& cx, const tinygltf::Model& model, SceneData& s) {
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& im = model.images[i];
    ImageData out;
    out.name = im.name;
    if (im.width <= 0 || im.height <= 0 || (im.bits != 8 && im.bits != 16) || im.component < 1 || im.component > 4) {
      return make_error(jf::kInvalid, "images[{}]: unsupported image ({}x{}, {} channels of {} bits)", i, im.width,
                        im.height, im.component, im.bits);
    }
    out.width = static_cast<std::uint32_t>(im.width);
    out.height = static_cast<std::uint32_t>(im.height);
    const std::size_t px = std::size_t(out.width) * out.height, bpc = static_cast<std::size_t>(im.bits / 8);
    const auto comps = static_cast<std::size_t>(im.component);
    if (im.image.size() < px * comps * bpc) return make_error(jf::kInvalid, "images[{}]: decoded data is short", i);
    out.rgba8.resize(px * 4);
    for (std::size_t p = 0; p < px; ++p) {
      for (std::size_t c = 0; c < 4; ++c) {
        // Missing channels: grey replicates, alpha is opaque. 16-bit keeps its high byte.
        const std::size_t src_c = comps >= 3 ? c : (c < 3 ? 0 : 1);
        std::uint8_t v = 255;
        if (src_c < comps) v = im.image[(p * comps + src_c) * bpc + (bpc - 1)];
        out.rgba8[p * 4 + c] = v;
      }
    }
    s.images.push_back(std::move(out));
  }
  const json& textures = cx.array("textures");
  for (std::size_t i = 0; i < textures.size(); ++i) {
    TextureRef t;
    auto source = jf::integer(textures[i], fmt::format("textures[{}]", i), "source", std::nullopt);
    if (!source) return source.error();
    BRUME_TRY(jf::check_index(*source, s.images.size(), fmt::format("textures[{}].source", i), "images"));
    t.image = static_cast<std::int32_t>(*source);
    s.textures.push_back(t);
  }
  for (const Material& m : s.materials) {
    for (std::int32_t tex : {m.base_color_texture, m.emissive_texture}) {
      if (tex >= 0) s.textures[static_cast<std::size_t>(tex)].srgb = true;
    }
  }
  return {};
}

}  // namespace brume::assets::gltf_load

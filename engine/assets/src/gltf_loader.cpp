// glTF 2.0 loader: container and buffer checks, Draco decoding, accessors, materials, lights and
// Brume's extensions, all before anything is returned (a scene loads whole or not at all).
//
// tinygltf resolves buffers (GLB chunk, files, data URIs) and decodes images through stb. The
// JSON structure is read here with nlohmann, so every error can name its element. Draco streams
// are decoded here too, not by tinygltf: its decoder indexes buffer views and attributes without
// bounds checks, so the loader renames the extension before tinygltf sees it.
#include "brume/assets/gltf_loader.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <draco/compression/decode.h>
#include <fstream>
#include <glm/gtc/type_ptr.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/matrix_decompose.hpp>
#include <set>

#include "accessor_reader.hpp"
#include "brume/assets/asset_error.hpp"
#include "brume/assets/light_units.hpp"
#include "brume/base/log.hpp"
#include "brume/scene/mesh_ops.hpp"
#include "glb_container.hpp"
#include "json_fields.hpp"

namespace brume::assets {
namespace {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

constexpr const char* kDeferredDraco = "BRUME_draco_deferred";
constexpr float kDefaultFarM = 10000.0f;  // glTF's infinite zfar, made finite for Camera

const std::set<std::string>& supported_extensions() {
  static const std::set<std::string> s = {"KHR_draco_mesh_compression", "KHR_lights_punctual", "KHR_materials_volume",
                                          "KHR_materials_transmission", "KHR_materials_ior", "KHR_mesh_quantization",
                                          "BRUME_translucent", "BRUME_media", "BRUME_light"};
  return s;
}

Status check_extensions(const json& root) {
  std::vector<std::string> missing;
  if (const json* req = jf::find(root, "extensionsRequired"); req != nullptr) {
    if (!req->is_array()) return make_error(jf::kInvalid, "extensionsRequired: expected an array");
    for (const json& e : *req) {
      if (!e.is_string()) return make_error(jf::kInvalid, "extensionsRequired: {} is not a string", e.dump());
      if (!supported_extensions().contains(e.get<std::string>())) missing.push_back(e.get<std::string>());
    }
  }
  if (!missing.empty()) {
    return make_error(code(AssetErrc::unsupported_extension), "extensionsRequired: {} not supported by this loader",
                      fmt::join(missing, ", "));
  }
  if (const json* used = jf::find(root, "extensionsUsed"); used != nullptr && used->is_array()) {
    for (const json& e : *used) {
      if (e.is_string() && !supported_extensions().contains(e.get<std::string>())) {
        BRUME_LOG_INFO("glTF: ignoring optional extension {}", e.get<std::string>());
      }
    }
  }
  return {};
}

// Checks each buffer's data is there before tinygltf goes looking (its errors name no element).
Status check_buffers(const json& root, const GlbParts* glb, const std::filesystem::path& base_dir) {
  const json* buffers = jf::find(root, "buffers");
  if (buffers == nullptr) return {};
  if (!buffers->is_array()) return make_error(jf::kInvalid, "buffers: expected an array");
  for (std::size_t i = 0; i < buffers->size(); ++i) {
    const json& b = (*buffers)[i];
    const std::string where = fmt::format("buffers[{}]", i);
    auto length = jf::integer(b, where, "byteLength", std::nullopt, 1);
    if (!length) return length.error();
    const json* uri = jf::find(b, "uri");
    if (uri == nullptr) {
      if (glb == nullptr || i != 0 || !glb->has_bin) {
        return make_error(code(AssetErrc::missing_buffer), "{}: no uri, and no GLB BIN chunk to take the data from", where);
      }
      if (static_cast<std::size_t>(*length) > glb->bin.size()) {
        return make_error(code(AssetErrc::missing_buffer), "{}.byteLength = {}: the GLB BIN chunk holds only {} bytes",
                          where, *length, glb->bin.size());
      }
      continue;
    }
    if (!uri->is_string()) return make_error(jf::kInvalid, "{}.uri: expected a string", where);
    const std::string u = uri->get<std::string>();
    if (u.rfind("data:", 0) == 0) continue;  // tinygltf decodes base64 and checks its length
    const std::filesystem::path file = base_dir / u;
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    if (ec) return make_error(code(AssetErrc::missing_buffer), "{}.uri '{}': file not found ({})", where, u, file.string());
    if (size < static_cast<std::uintmax_t>(*length)) {
      return make_error(code(AssetErrc::missing_buffer), "{}.uri '{}': {} bytes, byteLength says {}", where, u, size, *length);
    }
  }
  return {};
}

// tinygltf rejects a primitive's accessor with a dangling bufferView before we could name the
// primitive: check those references first.
Status check_accessor_refs(const json& root, const json& prim, const std::string& pw) {
  const json* accessors = jf::find(root, "accessors");
  const json* views = jf::find(root, "bufferViews");
  const std::size_t n_acc = accessors != nullptr && accessors->is_array() ? accessors->size() : 0;
  const std::size_t n_views = views != nullptr && views->is_array() ? views->size() : 0;
  auto check = [&](const json& ref, const std::string& where) -> Status {
    if (!ref.is_number_integer()) return make_error(jf::kInvalid, "{}: expected an accessor index, got {}", where, ref.dump());
    const auto a = ref.get<std::int64_t>();
    BRUME_TRY(jf::check_index(a, n_acc, where + ": accessor", "accessors"));
    const json& acc = (*accessors)[static_cast<std::size_t>(a)];
    if (const json* bv = jf::find(acc, "bufferView"); bv != nullptr) {
      if (!bv->is_number_integer()) return make_error(jf::kInvalid, "{} (accessors[{}]).bufferView: expected an integer", where, a);
      BRUME_TRY(jf::check_index(bv->get<std::int64_t>(), n_views, fmt::format("{} (accessors[{}]): bufferView", where, a),
                                "bufferViews"));
    }
    return {};
  };
  if (!prim.is_object()) return make_error(jf::kInvalid, "{}: expected an object", pw);
  if (const json* idx = jf::find(prim, "indices"); idx != nullptr) BRUME_TRY(check(*idx, pw + ".indices"));
  if (const json* attrs = jf::find(prim, "attributes"); attrs != nullptr && attrs->is_object()) {
    for (const auto& [name, ref] : attrs->items()) BRUME_TRY(check(ref, pw + ".attributes." + name));
  }
  return {};
}

// Moves KHR_draco_mesh_compression (and the primitive's indices) out of tinygltf's sight.
Status defer_draco(json& root) {
  json* meshes = root.contains("meshes") ? &root["meshes"] : nullptr;
  if (meshes == nullptr || !meshes->is_array()) return {};
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    json& mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives")) continue;  // reported when meshes load
    json& prims = mesh["primitives"];
    if (!prims.is_array()) continue;
    for (std::size_t p = 0; p < prims.size(); ++p) {
      json& prim = prims[p];
      BRUME_TRY(check_accessor_refs(root, prim, fmt::format("meshes[{}].primitives[{}]", m, p)));
      if (!prim.is_object() || !prim.contains("extensions") || !prim["extensions"].is_object()) continue;
      json& ext = prim["extensions"];
      if (!ext.contains("KHR_draco_mesh_compression")) continue;
      json draco = ext["KHR_draco_mesh_compression"];
      if (!draco.is_object()) {
        return make_error(jf::kInvalid, "meshes[{}].primitives[{}].extensions.KHR_draco_mesh_compression: expected an object", m, p);
      }
      if (prim.contains("indices")) draco["indices"] = prim["indices"];
      prim.erase("indices");
      ext.erase("KHR_draco_mesh_compression");
      ext[kDeferredDraco] = draco;
    }
  }
  return {};
}

Result<std::vector<std::uint8_t>> read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(code(AssetErrc::io), "cannot open");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes;
}

template <int N>
std::vector<glm::vec<N, float>> to_vecs(const std::vector<float>& f) {
  std::vector<glm::vec<N, float>> out(f.size() / N);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int c = 0; c < N; ++c) out[i][c] = f[i * N + static_cast<std::size_t>(c)];
  return out;
}

// Triangle lists from glTF's three triangle modes (strips and fans keep their winding).
Result<std::vector<std::uint32_t>> to_triangle_list(std::vector<std::uint32_t> idx, std::int64_t mode, const std::string& where) {
  if (mode == 4) {
    if (idx.size() % 3 != 0) return make_error(jf::kInvalid, "{}: {} indices is not a whole number of triangles", where, idx.size());
    return idx;
  }
  std::vector<std::uint32_t> out;
  for (std::size_t i = 2; i < idx.size(); ++i) {
    if (mode == 5) {
      if (i % 2 == 0) out.insert(out.end(), {idx[i - 2], idx[i - 1], idx[i]});
      else out.insert(out.end(), {idx[i - 1], idx[i - 2], idx[i]});
    } else {
      out.insert(out.end(), {idx[0], idx[i - 1], idx[i]});
    }
  }
  return out;
}

class Loader {
 public:
  Loader(const json& root, BufferSource src) : root_(root), src_(std::move(src)) {}

  Result<SceneData> run(const tinygltf::Model& model) {
    SceneData s;
    if (const json* asset = jf::find(root_, "asset"); asset != nullptr) {
      const json& extras = jf::object_or_empty(*asset, "extras");
      if (const json* n = jf::find(extras, "name"); n != nullptr && n->is_string()) s.name = n->get<std::string>();
    }
    BRUME_TRY(load_meshes(s));
    BRUME_TRY(load_materials(s));
    BRUME_TRY(load_images(s, model));
    BRUME_TRY(load_cameras(s));
    BRUME_TRY(load_lights(s));
    BRUME_TRY(load_media(s));
    BRUME_TRY(load_nodes(s));
    return s;
  }

 private:
  const json& array(const char* key) const {
    static const json kEmpty = json::array();
    const json* a = jf::find(root_, key);
    return a != nullptr && a->is_array() ? *a : kEmpty;
  }

  Status load_meshes(SceneData& s) {
    const json& meshes = array("meshes");
    for (std::size_t m = 0; m < meshes.size(); ++m) {
      MeshData mesh;
      const std::string mw = fmt::format("meshes[{}]", m);
      if (const json* n = jf::find(meshes[m], "name"); n != nullptr && n->is_string()) mesh.name = n->get<std::string>();
      const json* prims = jf::find(meshes[m], "primitives");
      if (prims == nullptr || !prims->is_array()) return make_error(jf::kInvalid, "{}.primitives: missing or not an array", mw);
      for (std::size_t p = 0; p < prims->size(); ++p) {
        const std::string pw = fmt::format("{}.primitives[{}]", mw, p);
        auto prim = load_primitive((*prims)[p], pw);
        if (!prim) return prim.error();
        if (prim->positions.empty()) continue;  // points and lines: not drawn by Brume
        mesh.primitives.push_back(std::move(*prim));
      }
      s.meshes.push_back(std::move(mesh));
    }
    return {};
  }

  Result<Primitive> load_primitive(const json& pj, const std::string& pw) {
    Primitive prim;
    auto mode = jf::integer(pj, pw, "mode", 4);
    if (!mode) return mode.error();
    if (*mode < 4) {
      BRUME_LOG_INFO("glTF: {} has mode {} (points/lines), skipped", pw, *mode);
      return prim;
    }
    if (*mode > 6) return make_error(jf::kInvalid, "{}.mode = {}: not a glTF primitive mode", pw, *mode);
    auto material = jf::integer(pj, pw, "material", -1, -1);
    if (!material) return material.error();
    prim.material = static_cast<std::int32_t>(*material);
    const json& attrs = jf::object_or_empty(pj, "attributes");
    const json& ext = jf::object_or_empty(pj, "extensions");
    std::vector<std::uint32_t> indices;
    bool has_indices = false;
    if (const json* draco = jf::find(ext, kDeferredDraco); draco != nullptr) {
      BRUME_TRY(decode_draco(*draco, attrs, pw, prim, indices));
      has_indices = true;
    } else {
      auto attr = [&](const char* name, int comps) -> Result<std::vector<float>> {
        auto index = jf::integer(attrs, pw + ".attributes", name, std::nullopt);
        if (!index) return index.error();
        return read_float_accessor(src_, *index, comps, fmt::format("{}.attributes.{}", pw, name));
      };
      if (jf::find(attrs, "POSITION") == nullptr) return make_error(jf::kInvalid, "{}.attributes.POSITION: missing", pw);
      auto pos = attr("POSITION", 3);
      if (!pos) return pos.error();
      prim.positions = to_vecs<3>(*pos);
      if (jf::find(attrs, "NORMAL") != nullptr) {
        auto n = attr("NORMAL", 3);
        if (!n) return n.error();
        prim.normals = to_vecs<3>(*n);
      }
      if (jf::find(attrs, "TANGENT") != nullptr) {
        auto t = attr("TANGENT", 4);
        if (!t) return t.error();
        prim.tangents = to_vecs<4>(*t);
      }
      if (jf::find(attrs, "TEXCOORD_0") != nullptr) {
        auto uv = attr("TEXCOORD_0", 2);
        if (!uv) return uv.error();
        prim.uvs = to_vecs<2>(*uv);
      }
      if (jf::find(pj, "indices") != nullptr) {
        auto index = jf::integer(pj, pw, "indices", std::nullopt);
        if (!index) return index.error();
        auto idx = read_index_accessor(src_, *index, pw + ".indices");
        if (!idx) return idx.error();
        indices = std::move(*idx);
        has_indices = true;
      }
    }
    const std::size_t n = prim.positions.size();
    for (const auto& [name, size] : {std::pair{"NORMAL", prim.normals.size()}, std::pair{"TANGENT", prim.tangents.size()},
                                     std::pair{"TEXCOORD_0", prim.uvs.size()}}) {
      if (size != 0 && size != n) {
        return make_error(code(AssetErrc::accessor_out_of_range), "{}.attributes.{}: {} elements for {} positions", pw,
                          name, size, n);
      }
    }
    if (!has_indices) {
      indices.resize(n);
      for (std::size_t i = 0; i < n; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    for (std::size_t i = 0; i < indices.size(); ++i) {
      if (indices[i] >= n) {
        return make_error(code(AssetErrc::accessor_out_of_range), "{}.indices: element {} = {} is not below the vertex count {}",
                          pw, i, indices[i], n);
      }
    }
    auto list = to_triangle_list(std::move(indices), *mode, pw + ".indices");
    if (!list) return list.error();
    prim.indices = std::move(*list);
    if (prim.normals.empty()) compute_normals(prim);
    return prim;
  }

  Status decode_draco(const json& ext, const json& attrs, const std::string& pw, Primitive& prim,
                      std::vector<std::uint32_t>& indices) {
    const std::string dw = pw + ".extensions.KHR_draco_mesh_compression";
    auto view = jf::integer(ext, dw, "bufferView", std::nullopt);
    if (!view) return view.error();
    auto bytes = buffer_view_bytes(src_, *view, dw);
    if (!bytes) return bytes.error();
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes->data()), bytes->size());
    draco::Decoder decoder;
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
      return make_error(code(AssetErrc::draco), "{}: Draco decoding failed: {}", dw, decoded.status().error_msg_string());
    }
    const std::unique_ptr<draco::Mesh>& mesh = decoded.value();
    const json& dattrs = jf::object_or_empty(ext, "attributes");
    if (jf::find(dattrs, "POSITION") == nullptr) return make_error(jf::kInvalid, "{}.attributes.POSITION: missing", dw);
    const std::uint32_t points = mesh->num_points();
    auto read = [&](const char* name, int comps, std::vector<float>& out) -> Status {
      auto id = jf::integer(dattrs, dw + ".attributes", name, std::nullopt);
      if (!id) return id.error();
      if (jf::find(attrs, name) == nullptr) {
        return make_error(jf::kInvalid, "{}.attributes.{}: compressed, but the primitive has no such attribute", dw, name);
      }
      const draco::PointAttribute* a = mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(*id));
      if (a == nullptr) return make_error(code(AssetErrc::draco), "{}.attributes.{} = {}: no such attribute in the stream", dw, name, *id);
      if (a->num_components() != comps) {
        return make_error(code(AssetErrc::draco), "{}.attributes.{}: {} components in the stream, {} expected", dw, name,
                          int(a->num_components()), comps);
      }
      out.resize(static_cast<std::size_t>(points) * static_cast<std::size_t>(comps));
      for (std::uint32_t i = 0; i < points; ++i) {
        if (!a->ConvertValue<float>(a->mapped_index(draco::PointIndex(i)), static_cast<std::int8_t>(comps),
                                    out.data() + static_cast<std::size_t>(i) * static_cast<std::size_t>(comps))) {
          return make_error(code(AssetErrc::draco), "{}.attributes.{}: value {} cannot be converted", dw, name, i);
        }
      }
      for (std::size_t i = 0; i < out.size(); ++i) {
        if (!std::isfinite(out[i])) {
          return make_error(code(AssetErrc::non_finite), "{}.attributes.{}: element {} is {}", pw, name,
                            i / static_cast<std::size_t>(comps), out[i]);
        }
      }
      return {};
    };
    std::vector<float> f;
    BRUME_TRY(read("POSITION", 3, f));
    prim.positions = to_vecs<3>(f);
    if (jf::find(dattrs, "NORMAL") != nullptr) {
      BRUME_TRY(read("NORMAL", 3, f));
      prim.normals = to_vecs<3>(f);
    }
    if (jf::find(dattrs, "TANGENT") != nullptr) {
      BRUME_TRY(read("TANGENT", 4, f));
      prim.tangents = to_vecs<4>(f);
    }
    if (jf::find(dattrs, "TEXCOORD_0") != nullptr) {
      BRUME_TRY(read("TEXCOORD_0", 2, f));
      prim.uvs = to_vecs<2>(f);
    }
    indices.resize(static_cast<std::size_t>(mesh->num_faces()) * 3);
    for (std::uint32_t t = 0; t < mesh->num_faces(); ++t) {
      const auto& face = mesh->face(draco::FaceIndex(t));
      for (int k = 0; k < 3; ++k) indices[t * 3 + static_cast<std::size_t>(k)] = face[static_cast<std::size_t>(k)].value();
    }
    return {};
  }

  Status texture_ref(const json& obj, const std::string& where, const char* key, std::int32_t& out) {
    const json* t = jf::find(obj, key);
    if (t == nullptr) return {};
    auto index = jf::integer(*t, where + "." + key, "index", std::nullopt);
    if (!index) return index.error();
    BRUME_TRY(jf::check_index(*index, array("textures").size(), where + "." + key + ".index", "textures"));
    out = static_cast<std::int32_t>(*index);
    return {};
  }

  Status load_materials(SceneData& s) {
    const json& mats = array("materials");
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
      BRUME_TRY(texture_ref(pbr, pw, "baseColorTexture", m.base_color_texture));
      BRUME_TRY(texture_ref(pbr, pw, "metallicRoughnessTexture", m.metallic_roughness_texture));
      BRUME_TRY(texture_ref(mj, w, "normalTexture", m.normal_texture));
      BRUME_TRY(texture_ref(mj, w, "occlusionTexture", m.occlusion_texture));
      BRUME_TRY(texture_ref(mj, w, "emissiveTexture", m.emissive_texture));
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
      auto sa = jf::vec<3>(*brume, bw, "sigmaA", t.sigma_a_per_m);
      if (!sa) return sa.error();
      t.sigma_a_per_m = *sa;
      auto ss = jf::vec<3>(*brume, bw, "sigmaSReduced", glm::vec3(0.0f));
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

  Status load_images(SceneData& s, const tinygltf::Model& model) {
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
    const json& textures = array("textures");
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

  Status load_cameras(SceneData& s) {
    const json& cams = array("cameras");
    for (std::size_t i = 0; i < cams.size(); ++i) {
      const std::string w = fmt::format("cameras[{}]", i);
      Camera c;
      const json* type = jf::find(cams[i], "type");
      if (type != nullptr && *type == "perspective") {
        const json& p = jf::object_or_empty(cams[i], "perspective");
        const std::string pw = w + ".perspective";
        auto yfov = jf::number_f(p, pw, "yfov", std::nullopt);
        if (!yfov) return yfov.error();
        auto znear = jf::number_f(p, pw, "znear", std::nullopt);
        if (!znear) return znear.error();
        auto zfar = jf::number_f(p, pw, "zfar", kDefaultFarM);
        if (!zfar) return zfar.error();
        auto aspect = jf::number_f(p, pw, "aspectRatio", 0.0);
        if (!aspect) return aspect.error();
        c = Camera{*yfov, *znear, *zfar, *aspect};
      } else {
        BRUME_LOG_INFO("glTF: {} is not perspective; using Brume's default perspective camera", w);
      }
      const Status v = validate(c);
      if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
      s.cameras.push_back(c);
    }
    return {};
  }

  Status load_lights(SceneData& s) {
    const json& ext = jf::object_or_empty(root_, "extensions");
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
        l.value = PointLight{radiometric, *range};
      } else if (t == "spot") {
        const json& spot = jf::object_or_empty(lj, "spot");
        auto inner = jf::number_f(spot, w + ".spot", "innerConeAngle", 0.0);
        if (!inner) return inner.error();
        auto outer = jf::number_f(spot, w + ".spot", "outerConeAngle", 0.7853981633974483);
        if (!outer) return outer.error();
        l.value = SpotLight{radiometric, *range, *inner, *outer};
      } else if (t == "directional") {
        const json& bl = jf::object_or_empty(jf::object_or_empty(lj, "extensions"), "BRUME_light");
        auto radius = jf::number_f(bl, w + ".extensions.BRUME_light", "angularRadius", 0.0);
        if (!radius) return radius.error();
        l.value = DirectionalLight{radiometric, *radius};
      } else {
        return make_error(jf::kInvalid, "{}.type = '{}': expected point, spot or directional", w, t);
      }
      const Status v = std::visit([](const auto& x) { return validate(x); }, l.value);
      if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
      s.lights.push_back(std::move(l));
    }
    return {};
  }

  Result<glm::vec3> bounds_corner(const json& obj, const std::string& w, const char* key) {
    const json& b = jf::object_or_empty(obj, "bounds");
    if (jf::find(b, key) == nullptr) return make_error(jf::kInvalid, "{}.bounds.{}: missing", w, key);
    return jf::vec<3>(b, w + ".bounds", key, glm::vec3(0.0f));
  }

  Status load_media(SceneData& s) {
    const json& ext = jf::object_or_empty(jf::object_or_empty(root_, "extensions"), "BRUME_media");
    const std::string root_w = "extensions.BRUME_media";
    auto list = [&](const char* key) -> const json& {
      static const json kEmpty = json::array();
      const json* a = jf::find(ext, key);
      return a != nullptr && a->is_array() ? *a : kEmpty;
    };
    const json& grids = list("grids");
    for (std::size_t i = 0; i < grids.size(); ++i) {
      const std::string w = fmt::format("{}.grids[{}]", root_w, i);
      DensityGrid g;
      if (const json* n = jf::find(grids[i], "name"); n != nullptr && n->is_string()) g.name = n->get<std::string>();
      const json* size = jf::find(grids[i], "size");
      if (size == nullptr || !size->is_array() || size->size() != 3) return make_error(jf::kInvalid, "{}.size: expected 3 integers", w);
      std::size_t n = 1;
      for (std::size_t k = 0; k < 3; ++k) {
        if (!(*size)[k].is_number_unsigned() || (*size)[k].get<std::uint64_t>() == 0 || (*size)[k].get<std::uint64_t>() > 4096) {
          return make_error(jf::kInvalid, "{}.size[{}]: expected an integer in [1, 4096]", w, k);
        }
        g.size[k] = (*size)[k].get<std::uint32_t>();
        n *= g.size[k];
      }
      auto view = jf::integer(grids[i], w, "bufferView", std::nullopt);
      if (!view) return view.error();
      auto bytes = buffer_view_bytes(src_, *view, w);
      if (!bytes) return bytes.error();
      if (bytes->size() < n * sizeof(float)) {
        return make_error(code(AssetErrc::accessor_out_of_range), "{}: {} cells need {} bytes, bufferViews[{}] has {}", w,
                          n, n * sizeof(float), *view, bytes->size());
      }
      g.values.resize(n);
      std::memcpy(g.values.data(), bytes->data(), n * sizeof(float));
      const Status v = validate(g);
      if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
      s.grids.push_back(std::move(g));
    }
    const json& media = list("media");
    for (std::size_t i = 0; i < media.size(); ++i) {
      const std::string w = fmt::format("{}.media[{}]", root_w, i);
      const json& mj = media[i];
      ParticipatingMedium m;
      auto kt = jf::vec<3>(mj, w, "extinction", glm::vec3(0.0f));
      if (!kt) return kt.error();
      m.extinction_per_m = *kt;
      auto albedo = jf::vec<3>(mj, w, "albedo", glm::vec3(1.0f));
      if (!albedo) return albedo.error();
      m.albedo = *albedo;
      auto g = jf::number_f(mj, w, "g", 0.0);
      if (!g) return g.error();
      m.g = *g;
      if (const json* ph = jf::find(mj, "phase"); ph != nullptr) {
        if (*ph == "legendre") m.phase_mode = PhaseMode::legendre;
        else if (*ph == "exact") m.phase_mode = PhaseMode::exact;
        else return make_error(jf::kInvalid, "{}.phase = {}: expected \"legendre\" or \"exact\"", w, ph->dump());
      }
      auto order = jf::integer(mj, w, "legendreOrder", 3);
      if (!order) return order.error();
      m.legendre_order = static_cast<int>(std::min<std::int64_t>(*order, 1 << 20));
      if (jf::find(mj, "bounds") != nullptr) {
        m.bounded = true;
        auto lo = bounds_corner(mj, w, "min");
        if (!lo) return lo.error();
        auto hi = bounds_corner(mj, w, "max");
        if (!hi) return hi.error();
        m.bounds_min_m = *lo;
        m.bounds_max_m = *hi;
      }
      const Status v = validate(m);
      if (!v) return make_error(jf::kInvalid, "{}: {}", w, v.error().message);
      s.media.push_back(m);
    }
    const json& lpv = list("lpvVolumes");
    for (std::size_t i = 0; i < lpv.size(); ++i) {
      const std::string w = fmt::format("{}.lpvVolumes[{}]", root_w, i);
      LpvVolume v;
      auto lo = bounds_corner(lpv[i], w, "min");
      if (!lo) return lo.error();
      auto hi = bounds_corner(lpv[i], w, "max");
      if (!hi) return hi.error();
      v.bounds_min_m = *lo;
      v.bounds_max_m = *hi;
      const json* res = jf::find(lpv[i], "resolution");
      if (res == nullptr || !res->is_array() || res->size() != 3) return make_error(jf::kInvalid, "{}.resolution: expected 3 integers", w);
      for (std::size_t k = 0; k < 3; ++k) {
        if (!(*res)[k].is_number_unsigned()) return make_error(jf::kInvalid, "{}.resolution[{}]: expected an integer", w, k);
        v.resolution[k] = static_cast<std::uint32_t>(std::min<std::uint64_t>((*res)[k].get<std::uint64_t>(), 1u << 20));
      }
      auto it = jf::integer(lpv[i], w, "propagationIterations", 8);
      if (!it) return it.error();
      v.propagation_iterations = static_cast<std::uint32_t>(std::min<std::int64_t>(*it, 1 << 20));
      const Status st = validate(v);
      if (!st) return make_error(jf::kInvalid, "{}: {}", w, st.error().message);
      s.lpv_volumes.push_back(v);
    }
    const json& clouds = list("cloudVolumes");
    for (std::size_t i = 0; i < clouds.size(); ++i) {
      const std::string w = fmt::format("{}.cloudVolumes[{}]", root_w, i);
      CloudVolume c;
      auto lo = bounds_corner(clouds[i], w, "min");
      if (!lo) return lo.error();
      auto hi = bounds_corner(clouds[i], w, "max");
      if (!hi) return hi.error();
      c.bounds_min_m = *lo;
      c.bounds_max_m = *hi;
      auto grid = jf::integer(clouds[i], w, "densityGrid", std::nullopt);
      if (!grid) return grid.error();
      BRUME_TRY(jf::check_index(*grid, s.grids.size(), w + ".densityGrid", "grids"));
      c.density_grid = static_cast<std::int32_t>(*grid);
      auto kt = jf::number_f(clouds[i], w, "extinction", 0.05);
      if (!kt) return kt.error();
      c.extinction_per_m = *kt;
      auto albedo = jf::number_f(clouds[i], w, "albedo", 0.99);
      if (!albedo) return albedo.error();
      c.albedo = *albedo;
      auto g = jf::number_f(clouds[i], w, "g", 0.85);
      if (!g) return g.error();
      c.g = *g;
      const Status st = validate(c);
      if (!st) return make_error(jf::kInvalid, "{}: {}", w, st.error().message);
      s.cloud_volumes.push_back(c);
    }
    if (const json* sky = jf::find(ext, "sky"); sky != nullptr) {
      const std::string w = root_w + ".sky";
      auto zenith = jf::vec<3>(*sky, w, "zenithRadiance", glm::vec3(0.0f));
      if (!zenith) return zenith.error();
      auto horizon = jf::vec<3>(*sky, w, "horizonRadiance", glm::vec3(0.0f));
      if (!horizon) return horizon.error();
      Sky k{*zenith, *horizon};
      const Status st = validate(k);
      if (!st) return make_error(jf::kInvalid, "{}: {}", w, st.error().message);
      s.sky = k;
    }
    return {};
  }

  Status load_nodes(SceneData& s) {
    const json& nodes = array("nodes");
    const std::size_t n = nodes.size();
    std::vector<std::int64_t> parent(n, -1);
    for (std::size_t i = 0; i < n; ++i) {
      const json* children = jf::find(nodes[i], "children");
      if (children == nullptr) continue;
      if (!children->is_array()) return make_error(jf::kInvalid, "nodes[{}].children: expected an array", i);
      for (std::size_t k = 0; k < children->size(); ++k) {
        const json& c = (*children)[k];
        if (!c.is_number_integer()) return make_error(jf::kInvalid, "nodes[{}].children[{}]: expected an integer", i, k);
        const auto ci = c.get<std::int64_t>();
        BRUME_TRY(jf::check_index(ci, n, fmt::format("nodes[{}].children[{}]", i, k), "nodes"));
        if (parent[static_cast<std::size_t>(ci)] != -1 || ci == static_cast<std::int64_t>(i)) {
          return make_error(jf::kInvalid, "nodes[{}].children[{}] = {}: node already has a parent (the hierarchy must be a forest)",
                            i, k, ci);
        }
        parent[static_cast<std::size_t>(ci)] = static_cast<std::int64_t>(i);
      }
    }
    // Parents-first order that keeps file order where the file already has it (round trips).
    std::vector<std::int32_t> new_index(n, -1);
    std::vector<std::size_t> order;
    std::vector<char> visiting(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::size_t> chain;
      for (std::int64_t cur = static_cast<std::int64_t>(i); cur != -1 && new_index[static_cast<std::size_t>(cur)] == -1;
           cur = parent[static_cast<std::size_t>(cur)]) {
        if (visiting[static_cast<std::size_t>(cur)]) return make_error(jf::kInvalid, "nodes[{}]: part of a cycle of children", cur);
        visiting[static_cast<std::size_t>(cur)] = 1;
        chain.push_back(static_cast<std::size_t>(cur));
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        new_index[*it] = static_cast<std::int32_t>(order.size());
        order.push_back(*it);
      }
    }
    for (std::size_t old : order) {
      const json& nj = nodes[old];
      const std::string w = fmt::format("nodes[{}]", old);
      Node node;
      if (const json* nm = jf::find(nj, "name"); nm != nullptr && nm->is_string()) node.name = nm->get<std::string>();
      node.parent = parent[old] == -1 ? kNone : new_index[static_cast<std::size_t>(parent[old])];
      if (const json* mat = jf::find(nj, "matrix"); mat != nullptr) {
        if (!mat->is_array() || mat->size() != 16) return make_error(jf::kInvalid, "{}.matrix: expected 16 numbers", w);
        glm::mat4 m;
        for (std::size_t k = 0; k < 16; ++k) {
          if (!(*mat)[k].is_number()) return make_error(jf::kInvalid, "{}.matrix[{}]: expected a number", w, k);
          glm::value_ptr(m)[k] = static_cast<float>((*mat)[k].get<double>());  // column-major, as glTF
        }
        glm::vec3 skew;
        glm::vec4 perspective;
        if (!glm::decompose(m, node.local.scale, node.local.rotation, node.local.translation_m, skew, perspective)) {
          return make_error(jf::kInvalid, "{}.matrix: not decomposable into translation, rotation and scale", w);
        }
      } else {
        auto t = jf::vec<3>(nj, w, "translation", glm::vec3(0.0f));
        if (!t) return t.error();
        auto r = jf::vec<4>(nj, w, "rotation", glm::vec4(0, 0, 0, 1));
        if (!r) return r.error();
        auto sc = jf::vec<3>(nj, w, "scale", glm::vec3(1.0f));
        if (!sc) return sc.error();
        node.local.translation_m = *t;
        node.local.rotation = glm::quat(r->w, r->x, r->y, r->z);
        node.local.scale = *sc;
      }
      const Status tv = validate(node.local);
      if (!tv) return make_error(jf::kInvalid, "{}: {}", w, tv.error().message);
      auto mesh = jf::integer(nj, w, "mesh", -1, 0);
      if (!mesh) return mesh.error();
      if (*mesh >= 0) BRUME_TRY(jf::check_index(*mesh, s.meshes.size(), w + ".mesh", "meshes"));
      node.mesh = static_cast<std::int32_t>(*mesh);
      auto cam = jf::integer(nj, w, "camera", -1, 0);
      if (!cam) return cam.error();
      if (*cam >= 0) BRUME_TRY(jf::check_index(*cam, s.cameras.size(), w + ".camera", "cameras"));
      node.camera = static_cast<std::int32_t>(*cam);
      const json& lp = jf::object_or_empty(jf::object_or_empty(nj, "extensions"), "KHR_lights_punctual");
      auto light = jf::integer(lp, w + ".extensions.KHR_lights_punctual", "light", -1, 0);
      if (!light) return light.error();
      if (*light >= 0) {
        BRUME_TRY(jf::check_index(*light, s.lights.size(), w + ".extensions.KHR_lights_punctual.light", "lights"));
      }
      node.light = static_cast<std::int32_t>(*light);
      s.nodes.push_back(std::move(node));
    }
    return {};
  }

  const json& root_;
  BufferSource src_;
};

Result<SceneData> load_impl(std::span<const std::uint8_t> bytes, const std::filesystem::path& base_dir) {
  GlbParts glb;
  const bool is_glb = looks_like_glb(bytes);
  std::string_view text;
  if (is_glb) {
    auto parts = split_glb(bytes);
    if (!parts) return parts.error();
    glb = *parts;
    text = glb.json;
  } else {
    text = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  }
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    return make_error(code(AssetErrc::json), "JSON: {} (byte {})", e.what(), e.byte);
  } catch (const json::exception& e) {  // e.g. out_of_range: a number literal beyond a double (found by fuzzing)
    return make_error(code(AssetErrc::json), "JSON: {}", e.what());
  }
  if (!root.is_object()) return make_error(code(AssetErrc::json), "JSON: the root is not an object");
  BRUME_TRY(check_extensions(root));
  BRUME_TRY(check_buffers(root, is_glb ? &glb : nullptr, base_dir));
  BRUME_TRY(defer_draco(root));

  tinygltf::TinyGLTF gltf;
  tinygltf::Model model;
  std::string err, warn;
  const std::string patched = root.dump();
  bool ok = false;
  if (is_glb) {
    const auto rebuilt = join_glb(patched, glb.bin);
    ok = gltf.LoadBinaryFromMemory(&model, &err, &warn, rebuilt.data(), static_cast<unsigned int>(rebuilt.size()),
                                   base_dir.string());
  } else {
    ok = gltf.LoadASCIIFromString(&model, &err, &warn, patched.data(), static_cast<unsigned int>(patched.size()),
                                  base_dir.string());
  }
  if (!warn.empty()) BRUME_LOG_DEBUG("tinygltf: {}", warn);
  if (!ok) return make_error(code(AssetErrc::gltf), "tinygltf: {}", err);

  BufferSource src;
  src.root = &root;
  for (const tinygltf::Buffer& b : model.buffers) src.buffers.emplace_back(b.data.data(), b.data.size());
  Loader loader(root, std::move(src));
  return loader.run(model);
}

}  // namespace

Result<SceneData> load_gltf_from_memory(std::span<const std::uint8_t> bytes, std::string_view name,
                                        const std::filesystem::path& base_dir) {
  Result<SceneData> scene = make_error(code(AssetErrc::json), "not loaded");
  try {
    scene = load_impl(bytes, base_dir);
  } catch (const nlohmann::json::exception& e) {
    // Every field is type-checked before use; this is the net under a missed check, so a
    // malformed file still gives an Error rather than terminating the program.
    return make_error(code(AssetErrc::invalid_value), "{}: unexpected JSON structure: {}", name, e.what());
  }
  if (!scene) return scene.error().with_context(name);
  const Status v = validate(*scene);
  if (!v) return make_error(code(AssetErrc::invalid_value), "{}: {}", name, v.error().message);
  return scene;
}

Result<SceneData> load_gltf(const std::filesystem::path& file) {
  auto bytes = read_file(file);
  if (!bytes) return bytes.error().with_context(file.string());
  return load_gltf_from_memory(*bytes, file.string(), file.parent_path());
}

}  // namespace brume::assets

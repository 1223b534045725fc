// KHR_draco_mesh_compression: moved aside before tinygltf parses the file, decoded here with every
// index and component count checked against the stream.
#include <cmath>
#include <draco/compression/decode.h>

#include "brume/assets/asset_error.hpp"
#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

namespace {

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

}  // namespace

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

Status decode_draco(const BufferSource& src, const json& ext, const json& attrs, const std::string& pw,
                    Primitive& prim, std::vector<std::uint32_t>& indices) {
  const std::string dw = pw + ".extensions.KHR_draco_mesh_compression";
  auto view = jf::integer(ext, dw, "bufferView", std::nullopt);
  if (!view) return view.error();
  auto bytes = buffer_view_bytes(src, *view, dw);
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

}  // namespace brume::assets::gltf_load

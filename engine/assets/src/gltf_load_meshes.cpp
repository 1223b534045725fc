// glTF meshes: each primitive's attributes from its accessors (or its Draco stream), its indices
// turned into a triangle list, normals computed where the file has none.
#include "brume/base/log.hpp"
#include "brume/scene/mesh_ops.hpp"
#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

namespace {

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

Result<Primitive> load_primitive(const LoadContext& cx, const json& pj, const std::string& pw) {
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
    BRUME_TRY(decode_draco(cx.src, *draco, attrs, pw, prim, indices));
    has_indices = true;
  } else {
    auto attr = [&](const char* name, int comps) -> Result<std::vector<float>> {
      auto index = jf::integer(attrs, pw + ".attributes", name, std::nullopt);
      if (!index) return index.error();
      return read_float_accessor(cx.src, *index, comps, fmt::format("{}.attributes.{}", pw, name));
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
      auto idx = read_index_accessor(cx.src, *index, pw + ".indices");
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

}  // namespace

Status load_meshes(const LoadContext& cx, SceneData& s) {
  const json& meshes = cx.array("meshes");
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    MeshData mesh;
    const std::string mw = fmt::format("meshes[{}]", m);
    if (const json* n = jf::find(meshes[m], "name"); n != nullptr && n->is_string()) mesh.name = n->get<std::string>();
    const json* prims = jf::find(meshes[m], "primitives");
    if (prims == nullptr || !prims->is_array()) return make_error(jf::kInvalid, "{}.primitives: missing or not an array", mw);
    for (std::size_t p = 0; p < prims->size(); ++p) {
      const std::string pw = fmt::format("{}.primitives[{}]", mw, p);
      auto prim = load_primitive(cx, (*prims)[p], pw);
      if (!prim) return prim.error();
      if (prim->positions.empty()) continue;  // points and lines: not drawn by Brume
      mesh.primitives.push_back(std::move(*prim));
    }
    s.meshes.push_back(std::move(mesh));
  }
  return {};
}

}  // namespace brume::assets::gltf_load

// glTF 2.0 loader: container, extension and buffer checks, then tinygltf for buffers and images,
// then the sections (gltf_load_sections.hpp) read the JSON into a SceneData; a scene loads whole or
// not at all.
//
// tinygltf resolves buffers (GLB chunk, files, data URIs) and decodes images through stb. The
// JSON structure is read with nlohmann, so every error can name its element.
#include "brume/assets/gltf_loader.hpp"

#include <tiny_gltf.h>

#include <fstream>
#include <set>

#include "brume/assets/asset_error.hpp"
#include "brume/base/log.hpp"
#include "glb_container.hpp"
#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets {
namespace {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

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
Result<std::vector<std::uint8_t>> read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(code(AssetErrc::io), "cannot open");
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return bytes;
}

// The sections in the order their references need (gltf_load_sections.hpp).
Result<SceneData> load_sections(const json& root, BufferSource src, const tinygltf::Model& model) {
  const gltf_load::LoadContext cx{root, std::move(src)};
  SceneData s;
  if (const json* asset = jf::find(root, "asset"); asset != nullptr) {
    const json& extras = jf::object_or_empty(*asset, "extras");
    if (const json* n = jf::find(extras, "name"); n != nullptr && n->is_string()) s.name = n->get<std::string>();
  }
  BRUME_TRY(gltf_load::load_meshes(cx, s));
  BRUME_TRY(gltf_load::load_materials(cx, s));
  BRUME_TRY(gltf_load::load_images(cx, model, s));
  BRUME_TRY(gltf_load::load_cameras(cx, s));
  BRUME_TRY(gltf_load::load_lights(cx, s));
  BRUME_TRY(gltf_load::load_media(cx, s));
  BRUME_TRY(gltf_load::load_nodes(cx, s));
  return s;
}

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
  BRUME_TRY(gltf_load::defer_draco(root));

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
  return load_sections(root, std::move(src), model);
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

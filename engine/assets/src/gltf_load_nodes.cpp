// glTF cameras and nodes: the node forest in parents-first order, each node's TRS (or decomposed
// matrix), and its mesh, camera and light references checked.
#include <glm/gtc/type_ptr.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtx/matrix_decompose.hpp>

#include <variant>

#include "brume/base/log.hpp"
#include "gltf_light_shadow.hpp"
#include "gltf_load_sections.hpp"
#include "json_fields.hpp"

namespace brume::assets::gltf_load {

using nlohmann::json;
using namespace brume::scene;
namespace jf = json_fields;

namespace {

constexpr float kDefaultFarM = 10000.0f;  // glTF's infinite zfar, made finite for Camera

}  // namespace

Status load_cameras(const LoadContext& cx, SceneData& s) {
  const json& cams = cx.array("cameras");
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

Status load_nodes(const LoadContext& cx, SceneData& s) {
  const json& nodes = cx.array("nodes");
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
      BRUME_TRY(std::visit([&](auto& l) { return read_light_shadow(nj, w, l.shadow); },
                           s.lights[static_cast<std::size_t>(*light)].value));
    }
    node.light = static_cast<std::int32_t>(*light);
    s.nodes.push_back(std::move(node));
  }
  return {};
}

}  // namespace brume::assets::gltf_load

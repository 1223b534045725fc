// glTF 2.0 writer: builds the JSON with nlohmann and packs one GLB; optional Draco compression.
//
// Every value is written explicitly (also glTF defaults), so loading gives back the same floats:
// a float widened to double prints as the shortest text that parses back to that double. Two
// exceptions keep the file valid for other tools (the Khronos validator): a top-level array with no
// element is left out (the schema gives every array minItems 1), and alphaCutoff is written only for
// MASK materials (it means nothing in the other modes; a reader takes 0.5 there).
#include "brume/assets/gltf_writer.hpp"

#include <stb_image_write.h>

#include <cmath>
#include <cstring>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <fstream>
#include <nlohmann/json.hpp>

#include "brume/assets/asset_error.hpp"
#include "brume/assets/light_units.hpp"
#include "gltf_light_shadow.hpp"
#include "glb_container.hpp"

namespace brume::assets {
namespace {

using nlohmann::json;
using namespace brume::scene;

constexpr int kFloat = 5126, kUint = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

json vec(glm::vec3 v) { return json::array({double(v.x), double(v.y), double(v.z)}); }
json vec(glm::vec4 v) { return json::array({double(v.x), double(v.y), double(v.z), double(v.w)}); }

class GlbBuilder {
 public:
  json root = json::object();
  std::vector<std::uint8_t> bin;

  int add_view(const void* data, std::size_t bytes, int target) {
    while (bin.size() % 4 != 0) bin.push_back(0);  // accessors of 4-byte components need 4-byte alignment
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (target != 0) v["target"] = target;
    const auto* p = static_cast<const std::uint8_t*>(data);
    bin.insert(bin.end(), p, p + bytes);
    root["bufferViews"].push_back(v);
    return static_cast<int>(root["bufferViews"].size() - 1);
  }

  template <class V>
  int add_accessor(const std::vector<V>& values, const char* type, int comps, int target, bool min_max) {
    const int view = add_view(values.data(), values.size() * sizeof(V), target);
    json a = {{"bufferView", view}, {"componentType", kFloat}, {"count", values.size()}, {"type", type}};
    if (min_max) add_min_max(a, values, comps);
    root["accessors"].push_back(a);
    return static_cast<int>(root["accessors"].size() - 1);
  }

  // An accessor whose data lives in a Draco stream: no bufferView, only the declared shape.
  template <class V>
  int add_draco_accessor(const std::vector<V>& values, const char* type, int comps, bool min_max) {
    json a = {{"componentType", kFloat}, {"count", values.size()}, {"type", type}};
    if (min_max) add_min_max(a, values, comps);
    root["accessors"].push_back(a);
    return static_cast<int>(root["accessors"].size() - 1);
  }

  int add_indices(const std::vector<std::uint32_t>& idx) {
    const int view = add_view(idx.data(), idx.size() * 4, kElementArrayBuffer);
    root["accessors"].push_back({{"bufferView", view}, {"componentType", kUint}, {"count", idx.size()}, {"type", "SCALAR"}});
    return static_cast<int>(root["accessors"].size() - 1);
  }

 private:
  template <class V>
  static void add_min_max(json& a, const std::vector<V>& values, int comps) {
    json lo = json::array(), hi = json::array();
    for (int c = 0; c < comps; ++c) {
      float mn = values.empty() ? 0.0f : values[0][c], mx = mn;
      for (const V& v : values) {
        mn = std::min(mn, v[c]);
        mx = std::max(mx, v[c]);
      }
      lo.push_back(double(mn));
      hi.push_back(double(mx));
    }
    a["min"] = lo;
    a["max"] = hi;
  }
};

template <class V>
int add_draco_attribute(draco::Mesh& mesh, draco::GeometryAttribute::Type type, const std::vector<V>& values, int comps) {
  draco::GeometryAttribute ga;
  ga.Init(type, nullptr, static_cast<std::uint8_t>(comps), draco::DT_FLOAT32, false, sizeof(float) * comps, 0);
  const int id = mesh.AddAttribute(ga, true, static_cast<std::uint32_t>(values.size()));
  draco::PointAttribute* att = mesh.attribute(id);
  for (std::size_t i = 0; i < values.size(); ++i) {
    att->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), &values[i][0]);
  }
  return static_cast<int>(att->unique_id());
}

Result<json> write_primitive_draco(GlbBuilder& b, const Primitive& p, const GlbWriteOptions& opt, std::size_t mi,
                                   std::size_t pi) {
  draco::Mesh mesh;
  mesh.set_num_points(static_cast<std::uint32_t>(p.positions.size()));
  json draco_attrs = json::object(), attrs = json::object();
  draco_attrs["POSITION"] = add_draco_attribute(mesh, draco::GeometryAttribute::POSITION, p.positions, 3);
  attrs["POSITION"] = b.add_draco_accessor(p.positions, "VEC3", 3, true);
  draco_attrs["NORMAL"] = add_draco_attribute(mesh, draco::GeometryAttribute::NORMAL, p.normals, 3);
  attrs["NORMAL"] = b.add_draco_accessor(p.normals, "VEC3", 3, false);
  if (!p.uvs.empty()) {
    draco_attrs["TEXCOORD_0"] = add_draco_attribute(mesh, draco::GeometryAttribute::TEX_COORD, p.uvs, 2);
    attrs["TEXCOORD_0"] = b.add_draco_accessor(p.uvs, "VEC2", 2, false);
  }
  if (!p.tangents.empty()) {
    draco_attrs["TANGENT"] = add_draco_attribute(mesh, draco::GeometryAttribute::GENERIC, p.tangents, 4);
    attrs["TANGENT"] = b.add_draco_accessor(p.tangents, "VEC4", 4, false);
  }
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    mesh.AddFace({draco::PointIndex(p.indices[t]), draco::PointIndex(p.indices[t + 1]), draco::PointIndex(p.indices[t + 2])});
  }
  draco::Encoder enc;
  if (opt.draco_position_bits > 0) enc.SetAttributeQuantization(draco::GeometryAttribute::POSITION, opt.draco_position_bits);
  if (opt.draco_attribute_bits > 0) {
    enc.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, opt.draco_attribute_bits);
    enc.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, opt.draco_attribute_bits);
    enc.SetAttributeQuantization(draco::GeometryAttribute::GENERIC, opt.draco_attribute_bits);
  }
  draco::EncoderBuffer out;
  const draco::Status st = enc.EncodeMeshToBuffer(mesh, &out);
  if (!st.ok()) {
    return make_error(code(AssetErrc::draco), "meshes[{}].primitives[{}]: Draco encoding failed: {}", mi, pi,
                      st.error_msg_string());
  }
  const int view = b.add_view(out.data(), out.size(), 0);
  json prim = {{"attributes", attrs}, {"mode", 4}};
  b.root["accessors"].push_back({{"componentType", kUint}, {"count", p.indices.size()}, {"type", "SCALAR"}});
  prim["indices"] = b.root["accessors"].size() - 1;
  prim["extensions"]["KHR_draco_mesh_compression"] = {{"bufferView", view}, {"attributes", draco_attrs}};
  return prim;
}

json write_material(const Material& m) {
  json j = {{"name", m.name}};
  json pbr = {{"baseColorFactor", vec(m.base_color_factor)},
              {"metallicFactor", double(m.metallic_factor)},
              {"roughnessFactor", double(m.roughness_factor)}};
  if (m.base_color_texture >= 0) pbr["baseColorTexture"] = {{"index", m.base_color_texture}};
  if (m.metallic_roughness_texture >= 0) pbr["metallicRoughnessTexture"] = {{"index", m.metallic_roughness_texture}};
  j["pbrMetallicRoughness"] = pbr;
  if (m.normal_texture >= 0) j["normalTexture"] = {{"index", m.normal_texture}};
  if (m.occlusion_texture >= 0) j["occlusionTexture"] = {{"index", m.occlusion_texture}};
  if (m.emissive_texture >= 0) j["emissiveTexture"] = {{"index", m.emissive_texture}};
  j["emissiveFactor"] = vec(m.emissive_factor);
  j["alphaMode"] = m.alpha_mode == AlphaMode::opaque ? "OPAQUE" : m.alpha_mode == AlphaMode::mask ? "MASK" : "BLEND";
  if (m.alpha_mode == AlphaMode::mask) j["alphaCutoff"] = double(m.alpha_cutoff);
  j["doubleSided"] = m.double_sided;
  if (m.translucent) {
    const TranslucentMaterial& t = *m.translucent;
    j["extensions"]["KHR_materials_transmission"] = {{"transmissionFactor", double(t.transmission)}};
    j["extensions"]["KHR_materials_ior"] = {{"ior", double(t.ior)}};
    json vol = {{"thicknessFactor", double(t.thickness_m)}, {"attenuationColor", vec(t.attenuation_color)}};
    if (std::isfinite(t.attenuation_distance_m)) vol["attenuationDistance"] = double(t.attenuation_distance_m);
    j["extensions"]["KHR_materials_volume"] = vol;
    j["extensions"]["BRUME_translucent"] = {{"sigmaA", vec(t.sigma_a_per_m)},
                                            {"sigmaSReduced", vec(t.sigma_s_reduced_per_m)},
                                            {"g", double(t.g)},
                                            {"densityGrid", t.density_grid}};
  }
  return j;
}

json write_light(const Light& l) {
  json j = {{"name", l.name}};
  double colour[3], photometric = 0.0;
  auto put = [&](glm::vec3 radiometric) {
    radiometric_to_gltf(radiometric, colour, &photometric);
    j["color"] = json::array({colour[0], colour[1], colour[2]});
    j["intensity"] = photometric;
  };
  if (const auto* p = std::get_if<PointLight>(&l.value)) {
    j["type"] = "point";
    put(p->intensity_w_per_sr);
    if (p->range_m > 0.0f) j["range"] = double(p->range_m);
  } else if (const auto* s = std::get_if<SpotLight>(&l.value)) {
    j["type"] = "spot";
    put(s->intensity_w_per_sr);
    if (s->range_m > 0.0f) j["range"] = double(s->range_m);
    j["spot"] = {{"innerConeAngle", double(s->inner_cone_rad)}, {"outerConeAngle", double(s->outer_cone_rad)}};
  } else {
    const auto& d = std::get<DirectionalLight>(l.value);
    j["type"] = "directional";
    put(d.irradiance_w_per_m2);
    j["extensions"]["BRUME_light"] = {{"angularRadius", double(d.angular_radius_rad)}};
  }
  const scene::LightShadow shadow = std::visit([](const auto& x) { return x.shadow; }, l.value);
  if (shadow.enabled) j["extras"]["brume_shadow"] = gltf_load::light_shadow_json(shadow);
  return j;
}

json write_media(GlbBuilder& b, const SceneData& s) {
  json media = json::array(), lpv = json::array(), clouds = json::array(), grids = json::array();
  for (const ParticipatingMedium& m : s.media) {
    json j = {{"extinction", vec(m.extinction_per_m)}, {"albedo", vec(m.albedo)}, {"g", double(m.g)},
              {"phase", m.phase_mode == PhaseMode::legendre ? "legendre" : "exact"},
              {"legendreOrder", m.legendre_order}};
    if (m.bounded) j["bounds"] = {{"min", vec(m.bounds_min_m)}, {"max", vec(m.bounds_max_m)}};
    media.push_back(j);
  }
  for (const LpvVolume& v : s.lpv_volumes) {
    lpv.push_back({{"bounds", {{"min", vec(v.bounds_min_m)}, {"max", vec(v.bounds_max_m)}}},
                   {"resolution", {v.resolution[0], v.resolution[1], v.resolution[2]}},
                   {"propagationIterations", v.propagation_iterations},
                   {"boundsMode", v.bounds_mode == LpvBoundsMode::follow ? "follow" : "fixed"},
                   {"followMarginCells", v.follow_margin_cells}});
  }
  for (const CloudVolume& c : s.cloud_volumes) {
    clouds.push_back({{"bounds", {{"min", vec(c.bounds_min_m)}, {"max", vec(c.bounds_max_m)}}},
                      {"densityGrid", c.density_grid},
                      {"extinction", double(c.extinction_per_m)},
                      {"albedo", double(c.albedo)},
                      {"g", double(c.g)}});
  }
  for (const DensityGrid& g : s.grids) {
    const int view = b.add_view(g.values.data(), g.values.size() * sizeof(float), 0);
    grids.push_back({{"name", g.name}, {"size", {g.size[0], g.size[1], g.size[2]}}, {"bufferView", view}});
  }
  json out = {{"media", media}, {"lpvVolumes", lpv}, {"cloudVolumes", clouds}, {"grids", grids}};
  if (s.sky) {
    out["sky"] = {{"zenithRadiance", vec(s.sky->zenith_radiance_w_per_m2_sr)},
                  {"horizonRadiance", vec(s.sky->horizon_radiance_w_per_m2_sr)}};
  }
  return out;
}

void png_to_vector(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* p = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

}  // namespace

Result<std::vector<std::uint8_t>> write_glb(const SceneData& s, const GlbWriteOptions& opt) {
  if (const Status v = validate(s); !v) {
    return make_error(code(AssetErrc::invalid_value), "scene '{}' is not valid, not written: {}", s.name, v.error().message);
  }
  GlbBuilder b;
  json& r = b.root;
  r["asset"] = {{"version", "2.0"}, {"generator", "Brume engine/assets"}};
  if (!s.name.empty()) r["asset"]["extras"] = {{"name", s.name}};
  r["accessors"] = json::array();
  r["bufferViews"] = json::array();
  std::vector<std::string> used = {"BRUME_media"};

  r["meshes"] = json::array();
  for (std::size_t mi = 0; mi < s.meshes.size(); ++mi) {
    json prims = json::array();
    for (std::size_t pi = 0; pi < s.meshes[mi].primitives.size(); ++pi) {
      const Primitive& p = s.meshes[mi].primitives[pi];
      json prim;
      if (opt.draco) {
        auto d = write_primitive_draco(b, p, opt, mi, pi);
        if (!d) return d.error();
        prim = *d;
      } else {
        json attrs = {{"POSITION", b.add_accessor(p.positions, "VEC3", 3, kArrayBuffer, true)},
                      {"NORMAL", b.add_accessor(p.normals, "VEC3", 3, kArrayBuffer, false)}};
        if (!p.uvs.empty()) attrs["TEXCOORD_0"] = b.add_accessor(p.uvs, "VEC2", 2, kArrayBuffer, false);
        if (!p.tangents.empty()) attrs["TANGENT"] = b.add_accessor(p.tangents, "VEC4", 4, kArrayBuffer, false);
        prim = {{"attributes", attrs}, {"indices", b.add_indices(p.indices)}, {"mode", 4}};
      }
      if (p.material >= 0) prim["material"] = p.material;
      prims.push_back(prim);
    }
    r["meshes"].push_back({{"name", s.meshes[mi].name}, {"primitives", prims}});
  }
  if (opt.draco) {
    used.push_back("KHR_draco_mesh_compression");
    r["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
  }

  r["materials"] = json::array();
  bool translucent = false;
  for (const Material& m : s.materials) {
    r["materials"].push_back(write_material(m));
    translucent = translucent || m.translucent.has_value();
  }
  if (translucent) {
    for (const char* e : {"KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_volume", "BRUME_translucent"})
      used.emplace_back(e);
  }

  r["images"] = json::array();
  for (const ImageData& im : s.images) {
    std::vector<std::uint8_t> png;
    if (im.width == 0 || im.height == 0 ||
        stbi_write_png_to_func(png_to_vector, &png, static_cast<int>(im.width), static_cast<int>(im.height), 4,
                               im.rgba8.data(), static_cast<int>(im.width * 4)) == 0) {
      return make_error(code(AssetErrc::invalid_value), "images '{}': PNG encoding failed ({}x{})", im.name, im.width,
                        im.height);
    }
    r["images"].push_back({{"name", im.name}, {"mimeType", "image/png"}, {"bufferView", b.add_view(png.data(), png.size(), 0)}});
  }
  r["textures"] = json::array();
  for (const TextureRef& t : s.textures) r["textures"].push_back({{"source", t.image}});

  r["cameras"] = json::array();
  for (const Camera& c : s.cameras) {
    json p = {{"yfov", double(c.vertical_fov_rad)}, {"znear", double(c.near_m)}, {"zfar", double(c.far_m)}};
    if (c.aspect_ratio > 0.0f) p["aspectRatio"] = double(c.aspect_ratio);
    r["cameras"].push_back({{"type", "perspective"}, {"perspective", p}});
  }

  if (!s.lights.empty()) {
    json lights = json::array();
    for (const Light& l : s.lights) lights.push_back(write_light(l));
    r["extensions"]["KHR_lights_punctual"] = {{"lights", lights}};
    used.emplace_back("KHR_lights_punctual");
  }
  if (std::any_of(s.lights.begin(), s.lights.end(), [](const Light& l) { return std::holds_alternative<DirectionalLight>(l.value); }))
    used.emplace_back("BRUME_light");
  r["extensions"]["BRUME_media"] = write_media(b, s);

  r["nodes"] = json::array();
  json roots = json::array();
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const Node& n = s.nodes[i];
    json j = {{"name", n.name},
              {"translation", vec(n.local.translation_m)},
              {"rotation", json::array({double(n.local.rotation.x), double(n.local.rotation.y),
                                        double(n.local.rotation.z), double(n.local.rotation.w)})},
              {"scale", vec(n.local.scale)}};
    if (n.mesh >= 0) j["mesh"] = n.mesh;
    if (n.camera >= 0) j["camera"] = n.camera;
    if (n.light >= 0) j["extensions"]["KHR_lights_punctual"] = {{"light", n.light}};
    r["nodes"].push_back(j);
    if (n.parent == kNone) roots.push_back(i);
    else r["nodes"][static_cast<std::size_t>(n.parent)]["children"].push_back(i);
  }
  json scene = json::object();
  if (!roots.empty()) scene["nodes"] = roots;
  r["scenes"] = json::array({scene});
  r["scene"] = 0;
  r["extensionsUsed"] = used;
  if (!b.bin.empty()) r["buffers"] = json::array({{{"byteLength", b.bin.size()}}});
  for (const char* key : {"accessors", "bufferViews", "meshes", "materials", "images", "textures", "cameras", "nodes"}) {
    if (r[key].empty()) r.erase(key);
  }
  return join_glb(r.dump(), b.bin);
}

Status save_glb(const SceneData& s, const std::filesystem::path& file, const GlbWriteOptions& opt) {
  auto bytes = write_glb(s, opt);
  if (!bytes) return bytes.error().with_context(file.string());
  // Write beside the target and rename, so a failed write never leaves a half file under the name.
  const std::filesystem::path tmp = file.string() + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out || !out.write(reinterpret_cast<const char*>(bytes->data()), static_cast<std::streamsize>(bytes->size()))) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return make_error(code(AssetErrc::io), "{}: cannot write", file.string());
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) return make_error(code(AssetErrc::io), "{}: cannot write ({})", file.string(), ec.message());
  return {};
}

}  // namespace brume::assets

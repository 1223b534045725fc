// KHR_draco_mesh_compression: files our own Draco encoding writes decode to the same triangles;
// a corrupt Draco stream is rejected with an error naming the primitive's extension.
#include <catch2/catch.hpp>
#include "brume/test/mesh_volume.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/assets/asset_error.hpp"
#include "brume/assets/gltf_loader.hpp"
#include "brume/assets/gltf_writer.hpp"
#include "brume/scene/pavilion.hpp"
#include "glb_fixture.hpp"

using namespace brume;
using namespace brume::scene;
using Catch::Matchers::Contains;

using brume::test::signed_volume;

namespace {

using Tri = std::array<std::array<float, 8>, 3>;  // per corner: position, normal, uv

// Triangles as sets of corner attributes, each rotated to start at its smallest corner (keeping
// the winding), then sorted: equal for two meshes exactly when they draw the same triangles,
// whatever order or vertex sharing the encoder chose.
std::vector<Tri> canonical_triangles(const Primitive& p) {
  std::vector<Tri> out;
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    Tri tri;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = p.indices[t + static_cast<std::size_t>(k)];
      const glm::vec3 pos = p.positions[i], n = p.normals[i];
      const glm::vec2 uv = p.uvs.empty() ? glm::vec2(0.0f) : p.uvs[i];
      tri[static_cast<std::size_t>(k)] = {pos.x, pos.y, pos.z, n.x, n.y, n.z, uv.x, uv.y};
    }
    const auto first = std::min_element(tri.begin(), tri.end()) - tri.begin();
    std::rotate(tri.begin(), tri.begin() + first, tri.end());
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

SceneData two_meshes() {
  const SceneData pav = build_pavilion(2);
  SceneData s;
  for (const MeshData& m : pav.meshes) {
    if (m.name == "column" || m.name == "pumpkin-0") s.meshes.push_back(m);
  }
  for (auto& m : s.meshes) m.primitives[0].material = -1;
  for (std::int32_t i = 0; i < 2; ++i) {
    Node n;
    n.mesh = i;
    s.nodes.push_back(n);
  }
  return s;
}

}  // namespace

TEST_CASE("lossless Draco files decode to the same triangles", "[null][assets]") {
  const SceneData s = two_meshes();
  REQUIRE(s.meshes.size() == 2);
  assets::GlbWriteOptions opt;
  opt.draco = true;
  const auto glb = assets::write_glb(s, opt);
  REQUIRE(glb.ok());
  // The file really is Draco-compressed: required extension, no plain POSITION buffer view.
  const auto doc = test::glb_json(*glb);
  CHECK(doc["extensionsRequired"][0] == "KHR_draco_mesh_compression");
  CHECK_FALSE(doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()].contains("bufferView"));

  const auto back = assets::load_gltf_from_memory(*glb, "draco.glb", {});
  INFO((back.ok() ? std::string() : back.error().message));
  REQUIRE(back.ok());
  for (std::size_t m = 0; m < 2; ++m) {
    const Primitive& a = s.meshes[m].primitives[0];
    const Primitive& b = back->meshes[m].primitives[0];
    CHECK(b.triangle_count() == a.triangle_count());
    CHECK(canonical_triangles(a) == canonical_triangles(b));
  }
}

TEST_CASE("quantised Draco files stay within the quantisation step", "[null][assets]") {
  const SceneData s = two_meshes();
  assets::GlbWriteOptions opt;
  opt.draco = true;
  opt.draco_position_bits = 14;
  opt.draco_attribute_bits = 12;
  const auto back = assets::load_gltf_from_memory(*assets::write_glb(s, opt), "q.glb", {});
  REQUIRE(back.ok());
  for (std::size_t m = 0; m < 2; ++m) {
    const Primitive& a = s.meshes[m].primitives[0];
    const Primitive& b = back->meshes[m].primitives[0];
    REQUIRE(b.triangle_count() == a.triangle_count());
    // Draco quantises over the bounding cube: step = extent / (2^14 - 1). Each vertex moves by at
    // most half a step per axis, so the volume moves by at most area * step * sqrt(3) / 2.
    float extent = 0.0f;
    glm::vec3 lo(1e9f), hi(-1e9f);
    for (const auto& v : a.positions) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
    double area = 0.0;
    for (std::size_t t = 0; t < a.indices.size(); t += 3) {
      area += 0.5 * glm::length(glm::cross(a.positions[a.indices[t + 1]] - a.positions[a.indices[t]],
                                           a.positions[a.indices[t + 2]] - a.positions[a.indices[t]]));
    }
    const double step = extent / 16383.0;
    CHECK(std::abs(signed_volume(b) - signed_volume(a)) <= area * step * std::sqrt(3.0) / 2.0);
    CHECK(std::abs(signed_volume(b) - signed_volume(a)) > 0.0);  // it really was quantised
  }
}

TEST_CASE("a corrupt Draco stream is an error naming the primitive", "[null][assets]") {
  SceneData s = two_meshes();
  assets::GlbWriteOptions opt;
  opt.draco = true;
  const auto glb = assets::write_glb(s, opt);
  REQUIRE(glb.ok());
  auto doc = test::glb_json(*glb);
  auto bin = test::glb_bin(*glb);
  const auto& ext = doc["meshes"][1]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
  const auto& view = doc["bufferViews"][ext["bufferView"].get<std::size_t>()];
  const std::size_t off = view["byteOffset"], len = view["byteLength"];
  // Keep Draco's 5-byte "DRACO" magic, scramble the rest: the decoder must fail, not crash.
  for (std::size_t i = off + 5; i < off + len; ++i) bin[i] = static_cast<std::uint8_t>(i * 131u + 7u);
  const auto r = assets::load_gltf_from_memory(test::make_glb(doc, bin), "bad_draco.glb", {});
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == assets::code(assets::AssetErrc::draco));
  CHECK_THAT(r.error().message, Contains("bad_draco.glb: meshes[1].primitives[0].extensions.KHR_draco_mesh_compression"));

  // A Draco attribute id the stream does not have.
  doc = test::glb_json(*glb);
  doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["NORMAL"] = 17;
  const auto r2 = assets::load_gltf_from_memory(test::make_glb(doc, test::glb_bin(*glb)), "bad_id.glb", {});
  REQUIRE_FALSE(r2.ok());
  CHECK_THAT(r2.error().message, Contains("meshes[0].primitives[0].extensions.KHR_draco_mesh_compression.attributes.NORMAL = 17"));

  // A Draco buffer view index past the end.
  doc = test::glb_json(*glb);
  doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"] = 999;
  const auto r3 = assets::load_gltf_from_memory(test::make_glb(doc, test::glb_bin(*glb)), "bad_view.glb", {});
  REQUIRE_FALSE(r3.ok());
  CHECK(r3.error().code == assets::code(assets::AssetErrc::accessor_out_of_range));
  CHECK_THAT(r3.error().message, Contains("KHR_draco_mesh_compression: bufferView = 999"));
}

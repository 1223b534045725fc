// Accessor decoding against the glTF 2.0 specification's own formulas: interleaved (strided)
// views, normalised BYTE/UNSIGNED_SHORT, UNSIGNED_BYTE indices, sparse substitution, and the
// triangle strip/fan orderings of section 3.7.2.1.
#include <catch2/catch.hpp>
#include <cstring>

#include "brume/assets/gltf_loader.hpp"
#include "glb_fixture.hpp"

using namespace brume;
using nlohmann::json;

namespace {

struct Vertex {  // 24-byte interleaved layout: float3 position, byte3 normal + pad, ushort2 uv, pad
  float pos[3];
  std::int8_t normal[4];
  std::uint16_t uv[2];
  std::uint32_t pad;
};
static_assert(sizeof(Vertex) == 24);

std::vector<std::uint8_t> strip_bin() {
  const std::vector<Vertex> v = {{{0, 0, 0}, {0, 0, 127, 0}, {0, 0}, 0},
                                 {{1, 0, 0}, {0, -128, 0, 0}, {65535, 0}, 0},
                                 {{0, 1, 0}, {-127, 0, 0, 0}, {0, 65535}, 0},
                                 {{1, 1, 0}, {64, 0, 0, 0}, {32768, 1}, 0}};
  std::vector<std::uint8_t> bin;
  test::append_bytes(bin, v);                                        // 96 bytes at 0
  test::append_bytes(bin, std::vector<std::uint8_t>{0, 1, 2, 3});    // indices at 96
  test::append_bytes(bin, std::vector<std::uint8_t>{3, 0, 0, 0});    // sparse index (u8) at 100
  test::append_bytes(bin, std::vector<float>{5.0f, 6.0f, 7.0f});     // sparse value at 104
  return bin;                                                        // 116 bytes
}

json strip_doc(int mode) {
  json d = json::parse(R"({
    "asset": {"version": "2.0"},
    "buffers": [{"byteLength": 116}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 96, "byteStride": 24},
                    {"buffer": 0, "byteOffset": 96, "byteLength": 4},
                    {"buffer": 0, "byteOffset": 100, "byteLength": 1},
                    {"buffer": 0, "byteOffset": 104, "byteLength": 12}],
    "accessors": [
      {"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 4, "type": "VEC3",
       "sparse": {"count": 1, "indices": {"bufferView": 2, "componentType": 5121}, "values": {"bufferView": 3}}},
      {"bufferView": 0, "byteOffset": 12, "componentType": 5120, "normalized": true, "count": 4, "type": "VEC3"},
      {"bufferView": 0, "byteOffset": 16, "componentType": 5123, "normalized": true, "count": 4, "type": "VEC2"},
      {"bufferView": 1, "componentType": 5121, "count": 4, "type": "SCALAR"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3}]}],
    "nodes": [{"mesh": 0}]})");
  d["meshes"][0]["primitives"][0]["mode"] = mode;
  return d;
}

}  // namespace

TEST_CASE("strided, normalised and sparse accessors decode as the specification defines", "[null][assets]") {
  const auto r = assets::load_gltf_from_memory(test::make_glb(strip_doc(5), strip_bin()), "strip.glb", {});
  INFO((r.ok() ? std::string() : r.error().message));
  REQUIRE(r.ok());
  const auto& p = r->meshes[0].primitives[0];
  REQUIRE(p.positions.size() == 4);
  CHECK(p.positions[1] == glm::vec3(1, 0, 0));
  CHECK(p.positions[3] == glm::vec3(5, 6, 7));  // replaced by the sparse substitution
  // Signed normalised: f = max(c / 127, -1), so -128 and -127 both give -1.
  CHECK(p.normals[0] == glm::vec3(0, 0, 1));
  CHECK(p.normals[1] == glm::vec3(0, -1, 0));
  CHECK(p.normals[2] == glm::vec3(-1, 0, 0));
  CHECK(p.normals[3].x == 64.0f / 127.0f);
  // Unsigned normalised: f = c / 65535.
  CHECK(p.uvs[1] == glm::vec2(1, 0));
  CHECK(p.uvs[3] == glm::vec2(32768.0f / 65535.0f, 1.0f / 65535.0f));
  // Strip 0,1,2,3: triangles {v0, v1, v2} and {v1, v3, v2} (section 3.7.2.1), up to rotation.
  REQUIRE(p.indices.size() == 6);
  CHECK(std::vector<std::uint32_t>(p.indices.begin(), p.indices.begin() + 3) == std::vector<std::uint32_t>{0, 1, 2});
  const std::vector<std::uint32_t> second(p.indices.begin() + 3, p.indices.end());
  CHECK((second == std::vector<std::uint32_t>{1, 3, 2} || second == std::vector<std::uint32_t>{3, 2, 1} ||
         second == std::vector<std::uint32_t>{2, 1, 3}));
}

TEST_CASE("triangle fans become {v0, vi, vi+1}", "[null][assets]") {
  const auto r = assets::load_gltf_from_memory(test::make_glb(strip_doc(6), strip_bin()), "fan.glb", {});
  REQUIRE(r.ok());
  CHECK(r->meshes[0].primitives[0].indices == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
}

TEST_CASE("missing normals are computed from the triangles", "[null][assets]") {
  const auto r = assets::load_gltf_from_memory(test::make_glb(test::triangle_doc(), test::triangle_bin()), "t.glb", {});
  REQUIRE(r.ok());
  // Triangle (0,0,0), (1,0,0), (0,1,0) wound counter-clockwise seen from +Z.
  for (const auto& n : r->meshes[0].primitives[0].normals) CHECK(n == glm::vec3(0, 0, 1));
}

TEST_CASE("node matrices decompose into translation, rotation and scale", "[null][assets]") {
  json d = test::triangle_doc();
  // Column-major: scale 2 on x, then translate by (1, 2, 3).
  d["nodes"][0]["matrix"] = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1};
  const auto r = assets::load_gltf_from_memory(test::make_glb(d, test::triangle_bin()), "m.glb", {});
  REQUIRE(r.ok());
  const auto& t = r->nodes[0].local;
  CHECK(t.translation_m == glm::vec3(1, 2, 3));
  CHECK(t.scale.x == Approx(2.0f).margin(1e-6));  // decomposition works in float: 1e-6
  CHECK(t.rotation.w == Approx(1.0f).margin(1e-6));
}

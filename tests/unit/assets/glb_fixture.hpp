// Test fixtures: GLB files assembled by hand (independently of the writer under test).
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace brume::test {

// GLB 2.0 as the specification lays it out: header, JSON chunk padded with spaces, BIN chunk
// padded with zeros.
inline std::vector<std::uint8_t> make_glb(const nlohmann::json& doc, const std::vector<std::uint8_t>& bin) {
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  std::vector<std::uint8_t> b = bin;
  while (b.size() % 4 != 0) b.push_back(0);
  std::vector<std::uint8_t> out;
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  const std::size_t total = 12 + 8 + text.size() + (b.empty() ? 0 : 8 + b.size());
  u32(0x46546C67);
  u32(2);
  u32(static_cast<std::uint32_t>(total));
  u32(static_cast<std::uint32_t>(text.size()));
  u32(0x4E4F534A);
  out.insert(out.end(), text.begin(), text.end());
  if (!b.empty()) {
    u32(static_cast<std::uint32_t>(b.size()));
    u32(0x004E4942);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

// The JSON chunk and the BIN chunk of a GLB (for tests that edit a written file).
inline nlohmann::json glb_json(const std::vector<std::uint8_t>& glb) {
  std::uint32_t len = 0;
  std::memcpy(&len, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + len);
}
inline std::vector<std::uint8_t> glb_bin(const std::vector<std::uint8_t>& glb) {
  std::uint32_t len = 0, bin_len = 0;
  std::memcpy(&len, glb.data() + 12, 4);
  std::memcpy(&bin_len, glb.data() + 20 + len, 4);
  const auto start = glb.begin() + 20 + len + 8;
  return {start, start + bin_len};
}

template <class T>
void append_bytes(std::vector<std::uint8_t>& bin, const std::vector<T>& values) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(values.data());
  bin.insert(bin.end(), p, p + values.size() * sizeof(T));
}

// One triangle: 3 float positions at byte 0 (36 bytes), 3 uint16 indices at byte 36.
inline nlohmann::json triangle_doc() {
  return nlohmann::json::parse(R"({
    "asset": {"version": "2.0"},
    "buffers": [{"byteLength": 44}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                    {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
                  {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "nodes": [{"mesh": 0}],
    "scenes": [{"nodes": [0]}], "scene": 0})");
}
inline std::vector<std::uint8_t> triangle_bin(float second_x = 1.0f) {
  std::vector<std::uint8_t> bin;
  append_bytes(bin, std::vector<float>{0, 0, 0, second_x, 0, 0, 0, 1, 0});
  append_bytes(bin, std::vector<std::uint16_t>{0, 1, 2});
  bin.resize(44, 0);
  return bin;
}

}  // namespace brume::test

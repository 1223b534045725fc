// The GLB container (glTF 2.0 binary): 12-byte header, a JSON chunk, an optional BIN chunk.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::assets {

inline constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
inline constexpr std::uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"
inline constexpr std::uint32_t kGlbChunkBin = 0x004E4942;   // "BIN\0"

struct GlbParts {
  std::string_view json;
  std::span<const std::uint8_t> bin;  // empty when the file has no BIN chunk
  bool has_bin = false;
};

[[nodiscard]] bool looks_like_glb(std::span<const std::uint8_t> bytes);

// Checks every length against the data; errors name the field (header length, chunk 0 length...).
[[nodiscard]] Result<GlbParts> split_glb(std::span<const std::uint8_t> bytes);

// JSON padded with spaces and BIN with zeros to 4 bytes, as the specification requires.
[[nodiscard]] std::vector<std::uint8_t> join_glb(std::string_view json, std::span<const std::uint8_t> bin);

}  // namespace brume::assets

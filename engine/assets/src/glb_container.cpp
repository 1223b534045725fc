// GLB split/join with every length checked before it is used.
#include "glb_container.hpp"

#include <cstring>

#include "brume/assets/asset_error.hpp"

namespace brume::assets {
namespace {

std::uint32_t read_u32(std::span<const std::uint8_t> b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);  // GLB is little-endian, as is every platform Brume targets
  return v;
}

void put_u32(std::vector<std::uint8_t>& out, std::size_t at, std::uint32_t v) { std::memcpy(out.data() + at, &v, 4); }

}  // namespace

bool looks_like_glb(std::span<const std::uint8_t> bytes) { return bytes.size() >= 4 && read_u32(bytes, 0) == kGlbMagic; }

Result<GlbParts> split_glb(std::span<const std::uint8_t> bytes) {
  const int kTrunc = code(AssetErrc::truncated);
  if (bytes.size() < 20) return make_error(kTrunc, "GLB: {} bytes, shorter than header and first chunk header", bytes.size());
  if (read_u32(bytes, 0) != kGlbMagic) return make_error(code(AssetErrc::invalid_value), "GLB: bad magic");
  if (read_u32(bytes, 4) != 2) {
    return make_error(code(AssetErrc::invalid_value), "GLB header version = {}: only 2 is defined", read_u32(bytes, 4));
  }
  const std::uint32_t total = read_u32(bytes, 8);
  if (total > bytes.size()) return make_error(kTrunc, "GLB header length = {}: the data has only {} bytes", total, bytes.size());
  const auto data = bytes.first(total);
  GlbParts parts;
  std::size_t at = 12;
  for (int chunk = 0; at < data.size(); ++chunk) {
    if (data.size() - at < 8) return make_error(kTrunc, "GLB chunk {}: header cut off at byte {}", chunk, at);
    const std::uint32_t len = read_u32(data, at), type = read_u32(data, at + 4);
    at += 8;
    if (len > data.size() - at) {
      return make_error(kTrunc, "GLB chunk {} length = {}: only {} bytes remain", chunk, len, data.size() - at);
    }
    if (chunk == 0) {
      if (type != kGlbChunkJson) return make_error(code(AssetErrc::invalid_value), "GLB chunk 0: not a JSON chunk");
      parts.json = std::string_view(reinterpret_cast<const char*>(data.data() + at), len);
    } else if (chunk == 1 && type == kGlbChunkBin) {
      parts.bin = data.subspan(at, len);
      parts.has_bin = true;
    }  // later chunks of unknown type are skipped, as the specification allows
    at += len;
  }
  if (parts.json.empty()) return make_error(kTrunc, "GLB: no JSON chunk");
  return parts;
}

std::vector<std::uint8_t> join_glb(std::string_view json, std::span<const std::uint8_t> bin) {
  const std::size_t json_len = (json.size() + 3) & ~std::size_t(3);
  const std::size_t bin_len = (bin.size() + 3) & ~std::size_t(3);
  const std::size_t total = 12 + 8 + json_len + (bin.empty() ? 0 : 8 + bin_len);
  // Sized up front and filled by offset (padding bytes preset): no incremental inserts.
  std::vector<std::uint8_t> out(total, 0);
  put_u32(out, 0, kGlbMagic);
  put_u32(out, 4, 2);
  put_u32(out, 8, static_cast<std::uint32_t>(total));
  put_u32(out, 12, static_cast<std::uint32_t>(json_len));
  put_u32(out, 16, kGlbChunkJson);
  std::memset(out.data() + 20, ' ', json_len);
  if (!json.empty()) std::memcpy(out.data() + 20, json.data(), json.size());
  if (!bin.empty()) {
    const std::size_t at = 20 + json_len;
    put_u32(out, at, static_cast<std::uint32_t>(bin_len));
    put_u32(out, at + 4, kGlbChunkBin);
    std::memcpy(out.data() + at + 8, bin.data(), bin.size());
  }
  return out;
}

}  // namespace brume::assets

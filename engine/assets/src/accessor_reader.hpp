// Reads glTF accessors (every component type, normalised or not, strided, sparse) into floats or
// uint32 indices, checking every offset against the buffer view and buffer first.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "brume/base/error.hpp"

namespace brume::assets {

struct BufferSource {
  const nlohmann::json* root = nullptr;                  // accessors, bufferViews
  std::vector<std::span<const std::uint8_t>> buffers;  // resolved data of buffers[i]
};

// `components` is what the attribute needs (3 for POSITION...); `where` names it in errors.
[[nodiscard]] Result<std::vector<float>> read_float_accessor(const BufferSource& src, std::int64_t accessor,
                                                             int components, const std::string& where);

[[nodiscard]] Result<std::vector<std::uint32_t>> read_index_accessor(const BufferSource& src, std::int64_t accessor,
                                                                     const std::string& where);

// The bytes of bufferViews[view], bounds-checked against its buffer.
[[nodiscard]] Result<std::span<const std::uint8_t>> buffer_view_bytes(const BufferSource& src, std::int64_t view,
                                                                      const std::string& where);

}  // namespace brume::assets

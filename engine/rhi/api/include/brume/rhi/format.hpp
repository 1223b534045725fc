// Texel formats of RHI textures and their host-memory layout (what uploads, readbacks and CPU kernels see).
#pragma once

#include <cstdint>
#include <string_view>

namespace brume::rhi {

enum class Format : std::uint8_t {
  undefined,
  r8, rg8, rgba8,           // unorm
  r16f, rg16f, rgba16f,
  r32f, rg32f, rgba32f,
  r32ui,
  depth24, depth32f,
};
[[nodiscard]] std::string_view to_string(Format f);
[[nodiscard]] std::uint32_t texel_size(Format f);  // bytes per texel in host memory (both depth formats: one float)
[[nodiscard]] std::uint32_t channel_count(Format f);
[[nodiscard]] bool is_depth(Format f);
[[nodiscard]] bool is_integer(Format f);
[[nodiscard]] bool is_float16(Format f);

// IEEE 754 binary16 <-> binary32, round to nearest even (what GL does for 16F image stores).
[[nodiscard]] std::uint16_t float_to_half(float f);
[[nodiscard]] float half_to_float(std::uint16_t h);

}  // namespace brume::rhi

// BufferDesc: what a frame-graph buffer is (size in bytes, usage bits), independent of any RHI.
#pragma once

#include <cstdint>

namespace brume::graph {

// Bit set of what a buffer is bound as.
enum class BufferUsage : std::uint32_t {
  kStorage = 1u << 0,
  kUniform = 1u << 1,
  kVertex = 1u << 2,
  kIndex = 1u << 3,
  kIndirect = 1u << 4,
  kReadback = 1u << 5,
};

[[nodiscard]] constexpr BufferUsage operator|(BufferUsage a, BufferUsage b) {
  return static_cast<BufferUsage>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
[[nodiscard]] constexpr bool has_usage(BufferUsage set, BufferUsage bit) {
  return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(bit)) != 0;
}

// Default values describe a valid 256-byte storage buffer.
struct BufferDesc {
  std::uint64_t size = 256;  // bytes
  BufferUsage usage = BufferUsage::kStorage;

  friend bool operator==(const BufferDesc&, const BufferDesc&) = default;
};

}  // namespace brume::graph

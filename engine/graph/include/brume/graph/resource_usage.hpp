// TextureUsage / BufferUsage: how a pass uses a resource it reads or writes; BarrierFlags: the memory barriers derived from them.
#pragma once

#include <cstdint>
#include <string>

namespace brume::graph {

// What a pass does with a texture in one read() or write(). A read takes only reading usages
// (sampled, storage_read, copy_src, or a target the pass loads, blends into or depth-tests
// against); a write takes only writing ones (storage_write, copy_dst, a target), plus
// storage_read together with storage_write for a read-modify-write image.
enum class TextureUsage : std::uint32_t {
  none = 0,
  sampled = 1u << 0,        // through a sampler
  storage_read = 1u << 1,   // image load
  storage_write = 1u << 2,  // image store (incoherent: later uses need a barrier)
  color_target = 1u << 3,
  depth_target = 1u << 4,
  copy_src = 1u << 5,
  copy_dst = 1u << 6,
};

// What a pass does with a buffer in one read() or write(); the same rules as TextureUsage.
enum class BufferUsage : std::uint32_t {
  none = 0,
  uniform = 1u << 0,
  storage_read = 1u << 1,
  storage_write = 1u << 2,  // shader storage store (incoherent: later uses need a barrier)
  vertex = 1u << 3,
  index = 1u << 4,
  copy_src = 1u << 5,
  copy_dst = 1u << 6,
};

// Which kinds of later access must see earlier incoherent shader writes; the same meanings as
// rhi::BarrierFlags, which the render layer maps them to.
enum class BarrierFlags : std::uint32_t {
  none = 0,
  storage_buffer = 1u << 0,
  image = 1u << 1,
  texture_fetch = 1u << 2,
  uniform = 1u << 3,
  vertex_index = 1u << 4,
  framebuffer = 1u << 5,
  transfer = 1u << 6,
};

template <class E>
inline constexpr bool kGraphFlagEnum = false;
template <>
inline constexpr bool kGraphFlagEnum<TextureUsage> = true;
template <>
inline constexpr bool kGraphFlagEnum<BufferUsage> = true;
template <>
inline constexpr bool kGraphFlagEnum<BarrierFlags> = true;

template <class E>
  requires kGraphFlagEnum<E>
[[nodiscard]] constexpr E operator|(E a, E b) {
  return static_cast<E>(static_cast<std::uint32_t>(a) | static_cast<std::uint32_t>(b));
}
template <class E>
  requires kGraphFlagEnum<E>
[[nodiscard]] constexpr E operator&(E a, E b) {
  return static_cast<E>(static_cast<std::uint32_t>(a) & static_cast<std::uint32_t>(b));
}
template <class E>
  requires kGraphFlagEnum<E>
constexpr E& operator|=(E& a, E b) {
  return a = a | b;
}
// True when `set` has any of the bits in `bits`.
template <class E>
  requires kGraphFlagEnum<E>
[[nodiscard]] constexpr bool has_any(E set, E bits) {
  return (static_cast<std::uint32_t>(set) & static_cast<std::uint32_t>(bits)) != 0;
}

inline constexpr TextureUsage kAllTextureUsages = static_cast<TextureUsage>((1u << 7) - 1);
inline constexpr BufferUsage kAllBufferUsages = static_cast<BufferUsage>((1u << 7) - 1);
inline constexpr BarrierFlags kAllBarrierFlags = static_cast<BarrierFlags>((1u << 7) - 1);

// The usages a read() may name; a write() may name the others' complement (see TextureUsage).
inline constexpr TextureUsage kTextureReadUsages = TextureUsage::sampled | TextureUsage::storage_read |
                                                   TextureUsage::copy_src | TextureUsage::color_target |
                                                   TextureUsage::depth_target;
inline constexpr TextureUsage kTextureWriteUsages = TextureUsage::storage_write | TextureUsage::copy_dst |
                                                    TextureUsage::color_target | TextureUsage::depth_target;
inline constexpr BufferUsage kBufferReadUsages = BufferUsage::uniform | BufferUsage::storage_read |
                                                 BufferUsage::vertex | BufferUsage::index | BufferUsage::copy_src;
inline constexpr BufferUsage kBufferWriteUsages = BufferUsage::storage_write | BufferUsage::copy_dst;

// The barrier bits a later access of these usages needs after an incoherent write.
[[nodiscard]] BarrierFlags barrier_flags_for(TextureUsage usage);
[[nodiscard]] BarrierFlags barrier_flags_for(BufferUsage usage);

// "sampled|storage_read", "none": for messages, the Graphviz export and tests.
[[nodiscard]] std::string to_string(TextureUsage usage);
[[nodiscard]] std::string to_string(BufferUsage usage);
[[nodiscard]] std::string to_string(BarrierFlags flags);

}  // namespace brume::graph

// Handle<Tag>: a strong 32-bit index + 32-bit generation, so a handle to a freed slot is detected, never aliased.
#pragma once

#include <cstdint>
#include <functional>

namespace brume {

template <class Tag>
struct Handle {
  static constexpr std::uint32_t kInvalidIndex = 0xffffffffu;

  std::uint32_t index = kInvalidIndex;
  std::uint32_t generation = 0;

  [[nodiscard]] constexpr bool valid() const { return index != kInvalidIndex; }
  constexpr explicit operator bool() const { return valid(); }
  friend constexpr bool operator==(Handle, Handle) = default;
  [[nodiscard]] constexpr std::uint64_t bits() const {
    return (std::uint64_t{generation} << 32) | index;
  }
};

}  // namespace brume

template <class Tag>
struct std::hash<brume::Handle<Tag>> {
  std::size_t operator()(brume::Handle<Tag> h) const noexcept {
    return std::hash<std::uint64_t>{}(h.bits());
  }
};

// ResourceHandle<Tag>: one version of a frame-graph texture or buffer; writing returns the next version.
#pragma once

#include <cstdint>

namespace brume::graph {

struct TextureTag {};
struct BufferTag {};

// Names one version of one virtual resource in one frame. A write produces a new handle; the
// old one then names a superseded version, and reading it is a kStaleVersion error. `epoch`
// ties the handle to the frame (FrameGraph::reset) that made it: last frame's handles are
// kUnknownHandle, never silently reused.
template <class Tag>
struct ResourceHandle {
  static constexpr std::uint32_t kInvalid = 0xffffffffu;

  std::uint32_t node = kInvalid;  // index of the version node in the frame's graph
  std::uint32_t version = 0;      // 0 = as created or imported, +1 per write
  std::uint32_t epoch = 0;

  [[nodiscard]] constexpr bool valid() const { return node != kInvalid; }
  constexpr explicit operator bool() const { return valid(); }
  friend constexpr bool operator==(ResourceHandle, ResourceHandle) = default;
};

using TextureHandle = ResourceHandle<TextureTag>;
using BufferHandle = ResourceHandle<BufferTag>;

}  // namespace brume::graph

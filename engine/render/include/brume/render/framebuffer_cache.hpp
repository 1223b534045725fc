// FramebufferCache: framebuffers for graph textures, made on the device thread between compile and execute.
//
// A pass's setup requests its attachments (graph handles) and keeps the ticket; after compile()
// the renderer calls realize() on the device's thread, which maps each request to the physical
// textures the graph assigned and finds or creates a framebuffer for them; the pass's execute
// (any thread) reads it with get(). Framebuffers unused for kIdleFrames frames are destroyed,
// before the graph's pool can destroy their textures.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

// One attachment: a texture and, for 2-D arrays, the layer drawn into.
struct AttachmentLayer {
  graph::TextureHandle texture;
  std::uint32_t layer = 0;
};

class FramebufferCache {
 public:
  static constexpr std::uint64_t kIdleFrames = 2;

  explicit FramebufferCache(rhi::Device& device) : device_(device) {}
  ~FramebufferCache();

  // Setup time. colors: leading colour attachments; depth may be invalid.
  std::uint32_t request(std::initializer_list<graph::TextureHandle> colors, graph::TextureHandle depth = {});
  // Setup time, attachments on chosen layers (a shadow map's face in the frame's depth array).
  std::uint32_t request_layers(std::initializer_list<AttachmentLayer> colors, AttachmentLayer depth = {});
  // After compile, before execute, on the device's thread.
  Status realize(const graph::FrameGraph& graph, std::uint64_t frame);
  // Execute time; invalid when the requesting pass was culled.
  [[nodiscard]] rhi::FramebufferHandle get(std::uint32_t ticket) const;
  // Drops this frame's requests (call when the graph is reset).
  void new_frame() { requests_.clear(); resolved_.clear(); }

 private:
  // Physical ids of the colour attachments and the depth, then their layers.
  using Key = std::array<std::uint64_t, 2 * (rhi::kMaxColorTargets + 1)>;
  struct Request {
    std::vector<AttachmentLayer> colors;
    AttachmentLayer depth;
  };
  struct Entry {
    rhi::FramebufferHandle fb;
    std::uint64_t last_used = 0;
  };
  rhi::Device& device_;
  std::vector<Request> requests_;
  std::vector<rhi::FramebufferHandle> resolved_;
  std::map<Key, Entry> cache_;
};

}  // namespace brume::render

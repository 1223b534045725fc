// ResourceAllocator: the backend side of frame-graph resources; the render layer implements it over the RHI.
#pragma once

#include <cstdint>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/graph/buffer_desc.hpp"
#include "brume/graph/resource_usage.hpp"
#include "brume/graph/texture_desc.hpp"

namespace brume::graph {

// Creates and destroys backend resources and names them by opaque ids, which passes get
// back through PassResources. The graph pools what it creates: a physical resource lives
// across frames and is destroyed only after it sat unused for FrameGraph::kPoolIdleFrames
// frames, or with the graph. Called only from the thread that calls compile()/reset().
class ResourceAllocator {
 public:
  virtual ~ResourceAllocator() = default;

  // `usage` is everything the resource will be used as: for a transient the union of what the
  // passes sharing it declare, for a history texture what it was registered with. An error
  // (unsupported format, out of memory) fails compile() with kAllocationFailed.
  virtual Result<std::uint64_t> create_texture(const TextureDesc& desc, TextureUsage usage,
                                               std::string_view debug_name) = 0;
  virtual Result<std::uint64_t> create_buffer(const BufferDesc& desc, BufferUsage usage,
                                              std::string_view debug_name) = 0;
  virtual void destroy_texture(std::uint64_t id) = 0;
  virtual void destroy_buffer(std::uint64_t id) = 0;
};

}  // namespace brume::graph

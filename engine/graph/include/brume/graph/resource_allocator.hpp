// ResourceAllocator: the backend side of frame-graph resources; the render layer implements it over the RHI.
#pragma once

#include <cstdint>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/graph/buffer_desc.hpp"
#include "brume/graph/texture_desc.hpp"

namespace brume::graph {

// Creates and destroys backend resources and names them by opaque ids, which passes get
// back through PassResources. The graph pools what it creates: a physical resource lives
// across frames and is destroyed only after it sat unused for FrameGraph::kPoolIdleFrames
// frames, or with the graph. Called only from the thread that calls compile()/reset().
class ResourceAllocator {
 public:
  virtual ~ResourceAllocator() = default;

  // An error (unsupported format, out of memory) fails compile() with kAllocationFailed.
  virtual Result<std::uint64_t> create_texture(const TextureDesc& desc, std::string_view debug_name) = 0;
  virtual Result<std::uint64_t> create_buffer(const BufferDesc& desc, std::string_view debug_name) = 0;
  virtual void destroy_texture(std::uint64_t id) = 0;
  virtual void destroy_buffer(std::uint64_t id) = 0;
};

}  // namespace brume::graph

// PassResources: how a pass's execute lambda turns the handles it declared into backend ids and descs.
#pragma once

#include <cstdint>
#include <string_view>

#include "brume/graph/buffer_desc.hpp"
#include "brume/graph/resource_handle.hpp"
#include "brume/graph/texture_desc.hpp"

namespace brume::graph {

namespace detail {
struct GraphState;
}

// Asking for a resource the pass did not declare in setup is a programming error (asserts):
// the graph ordered and aliased resources from the declarations alone.
class PassResources {
 public:
  [[nodiscard]] std::uint64_t texture(TextureHandle h) const;  // the allocator's or importer's id
  [[nodiscard]] std::uint64_t buffer(BufferHandle h) const;
  [[nodiscard]] const TextureDesc& desc(TextureHandle h) const;
  [[nodiscard]] const BufferDesc& desc(BufferHandle h) const;
  [[nodiscard]] std::string_view pass_name() const;

 private:
  friend class FrameGraph;
  PassResources(const detail::GraphState& state, std::uint32_t pass) : state_(&state), pass_(pass) {}
  [[nodiscard]] std::uint32_t declared_resource(std::uint32_t node, int kind) const;

  const detail::GraphState* state_;
  std::uint32_t pass_;
};

}  // namespace brume::graph

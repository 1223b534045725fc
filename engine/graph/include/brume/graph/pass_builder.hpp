// PassBuilder: what a pass's setup lambda uses to declare the resources it creates, imports, reads and writes.
#pragma once

#include <cstdint>
#include <string_view>

#include "brume/graph/buffer_desc.hpp"
#include "brume/graph/resource_handle.hpp"
#include "brume/graph/resource_usage.hpp"
#include "brume/graph/texture_desc.hpp"

namespace brume::graph {

namespace detail {
struct GraphState;
}

// Valid only inside the setup lambda it was passed to. Mistakes (unknown or stale handles,
// bad descs, bad names) do not assert: the first one is recorded, with the pass and the
// resource named, and compile() returns it. A create, import or write that fails returns an
// invalid handle; a read that fails returns the handle it was given.
class PassBuilder {
 public:
  // A transient resource: the graph gives it memory for the span of passes that use it,
  // possibly shared with other transients whose spans do not overlap. Version 0 has no
  // contents: some pass must write() it before anyone reads it.
  TextureHandle create_texture(std::string_view name, const TextureDesc& desc);
  BufferHandle create_buffer(std::string_view name, const BufferDesc& desc);

  // An external resource (swapchain image, a module's persistent volume): version 0 holds
  // its current contents. A pass that writes an imported resource is never culled.
  TextureHandle import_texture(std::string_view name, const TextureDesc& desc, std::uint64_t backend_id);
  BufferHandle import_buffer(std::string_view name, const BufferDesc& desc, std::uint64_t backend_id);

  // Declares that the pass reads this version, used as `usage` (reading usages only; one
  // resource read with several usages takes their union, in one call or several); returns the
  // same handle.
  TextureHandle read(TextureHandle h, TextureUsage usage);
  BufferHandle read(BufferHandle h, BufferUsage usage);

  // Declares that the pass writes the resource, used as `usage` (writing usages only); returns
  // the new version, which later passes read. A write does not consume the old contents: a
  // pass that blends into or loads a target also declares read() of the version it starts
  // from. The exception is storage_read|storage_write (a read-modify-write image or buffer),
  // which also reads the version it is given.
  [[nodiscard]] TextureHandle write(TextureHandle h, TextureUsage usage);
  [[nodiscard]] BufferHandle write(BufferHandle h, BufferUsage usage);

  // The pass does something outside the graph (readback, present, CPU-visible output): it is
  // never culled.
  void side_effect();

  // Orders this pass after another one by name (resolved at compile(), so the other pass may
  // be added later). It does not keep that pass alive; if it is culled the constraint lapses.
  void run_after(std::string_view pass_name);

 private:
  friend class FrameGraph;
  PassBuilder(detail::GraphState& state, std::uint32_t pass) : state_(&state), pass_(pass) {}

  detail::GraphState* state_;
  std::uint32_t pass_;
};

}  // namespace brume::graph

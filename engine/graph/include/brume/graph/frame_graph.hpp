// FrameGraph: declare a frame's passes and resources, compile (cull, order, lifetimes, aliasing), execute on jobs.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "brume/base/error.hpp"
#include "brume/graph/blackboard.hpp"
#include "brume/graph/buffer_desc.hpp"
#include "brume/graph/command_sink.hpp"
#include "brume/graph/detail/pass_callback.hpp"
#include "brume/graph/execute_desc.hpp"
#include "brume/graph/execute_context.hpp"
#include "brume/graph/frame_timings.hpp"
#include "brume/graph/gpu_timer.hpp"
#include "brume/graph/graph_error.hpp"
#include "brume/graph/graph_info.hpp"
#include "brume/graph/history_texture.hpp"
#include "brume/graph/pass_builder.hpp"
#include "brume/graph/pass_resources.hpp"
#include "brume/graph/resource_allocator.hpp"
#include "brume/graph/resource_handle.hpp"
#include "brume/graph/resource_usage.hpp"
#include "brume/graph/texture_desc.hpp"

namespace brume::graph {

namespace detail {
struct GraphState;
}  // namespace detail

// One frame at a time: reset(), declare passes, compile(), execute(). The graph object lives
// across frames; it keeps the transient pool, the history resources and recent timings.
class FrameGraph {
 public:
  static constexpr std::uint32_t kPoolIdleFrames = 3;  // a pooled resource unused this long is destroyed
  static constexpr std::uint32_t kTimingFrames = 8;    // frames of timings kept

  // The allocator must outlive the graph; the graph destroys everything it created.
  explicit FrameGraph(ResourceAllocator& allocator);
  ~FrameGraph();
  FrameGraph(const FrameGraph&) = delete;
  FrameGraph& operator=(const FrameGraph&) = delete;

  // Ends the current frame and starts the next one: passes, resources and the blackboard are
  // cleared, handles of the old frame become kUnknownHandle, history textures ping-pong,
  // pooled resources idle for kPoolIdleFrames are destroyed.
  void reset();

  // Adds a pass. `setup(PassBuilder&, Data&)` runs now, on this thread, and declares what
  // the pass uses, storing handles in Data; it may capture by reference. `execute(const
  // Data&, const PassResources&, ExecuteContext&)` runs later, inside execute(), and must
  // capture by value: it may run on any worker thread, in parallel with every pass it does
  // not depend on (through a resource or run_after), so it must not touch state that those
  // passes touch. Command submission happens in pass order on the thread that called
  // execute(), so a frame's output does not depend on the thread count.
  // Names are kebab-case with the module prefix ("airlight-resolve").
  template <class Data, class Setup, class Execute>
  const Data& add_pass(std::string_view name, Setup&& setup, Execute&& execute) {
    using Exec = std::decay_t<Execute>;
    static_assert(std::is_invocable_v<Setup&, PassBuilder&, Data&>,
                  "setup must be callable as setup(PassBuilder&, Data&)");
    static_assert(std::is_invocable_v<const Exec&, const Data&, const PassResources&, ExecuteContext&>,
                  "execute must be callable (const) as execute(const Data&, const PassResources&, ExecuteContext&)");
    auto callback = std::make_unique<detail::PassCallbackImpl<Data, Exec>>(std::forward<Execute>(execute));
    Data& data = callback->data;
    PassBuilder builder = begin_pass(name, std::move(callback));
    struct EndPass {  // also when setup throws, so the graph is not left "inside setup"
      FrameGraph* graph;
      ~EndPass() { graph->end_pass(); }
    } guard{this};
    setup(builder, data);
    return data;
  }

  // Imports outside any pass (e.g. the swapchain image before the passes that draw into it).
  TextureHandle import_texture(std::string_view name, const TextureDesc& desc, std::uint64_t backend_id);
  BufferHandle import_buffer(std::string_view name, const BufferDesc& desc, std::uint64_t backend_id);

  // Registers (first frame) or continues a history texture; call at most once a frame per
  // name (a second call with the same desc and usage returns the same handles; another is
  // kHistoryMismatch). Both textures are created with `usage`, which must cover every use
  // passes declare of either handle (else kHistoryUsage). A desc or usage change recreates
  // both textures. A history unregistered for kPoolIdleFrames frames is destroyed. A pass that
  // writes `current` is never culled.
  HistoryTexture history_texture(std::string_view name, const TextureDesc& desc, TextureUsage usage);

  [[nodiscard]] Blackboard& blackboard();
  [[nodiscard]] const Blackboard& blackboard() const;

  // Validates every declaration (the first mistake made in setup, unknown run_after names,
  // cycles), culls passes whose outputs nobody reads, orders passes, computes every
  // resource's first and last use and usage set, assigns aliased physical resources from the
  // pool and creates missing ones, and derives each pass's memory barriers (see PassBarriers:
  // a use after an incoherent storage write gets the barrier bits of that use; imported and
  // history resources are taken to start the frame with every earlier write visible, which
  // the `after` barriers make true for the next frame). May be called again in the same frame (before execute) and gives
  // the same result. On an error nothing is executable and the pool is unchanged.
  Status compile();

  // Runs the compiled frame's passes (compile() must have succeeded, once per frame).
  // An exception from an execute lambda is re-thrown here after every started pass ended.
  void execute(const ExecuteDesc& desc = {});

  // Graphviz of the compiled graph: passes as boxes (culled ones dashed and labelled, with
  // their barriers), resource versions as ellipses, edges for reads and writes labelled with
  // the usage. Needs a successful compile().
  [[nodiscard]] std::string to_dot() const;

  [[nodiscard]] std::uint64_t frame() const;
  [[nodiscard]] std::uint32_t pass_count() const;
  [[nodiscard]] PassInfo pass(std::uint32_t index) const;  // index in declaration order
  [[nodiscard]] std::span<const std::uint32_t> execution_order() const;  // pass indices, after compile()
  [[nodiscard]] std::uint32_t resource_count() const;
  [[nodiscard]] ResourceInfo resource(std::uint32_t index) const;  // index in declaration order
  [[nodiscard]] ResourceInfo resource(TextureHandle h) const;
  [[nodiscard]] ResourceInfo resource(BufferHandle h) const;
  [[nodiscard]] std::size_t pooled_resource_count() const;  // backend resources the pool holds

  // Timings of a recent frame (the last kTimingFrames executed), nullptr if not kept.
  [[nodiscard]] const FrameTimings* timings(std::uint64_t frame) const;

 private:
  PassBuilder begin_pass(std::string_view name, std::unique_ptr<detail::PassCallback> callback);
  void end_pass();

  std::unique_ptr<detail::GraphState> state_;
};

}  // namespace brume::graph

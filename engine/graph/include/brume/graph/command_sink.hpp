// CommandSink: where passes record (one command list each, any thread) and submit (in pass order, one thread).
#pragma once

#include <cstdint>
#include <string_view>
#include <typeinfo>

#include "brume/graph/resource_usage.hpp"

namespace brume::graph {

// The memory barriers the graph derived for one pass: `before` must precede the pass's first
// command, `after` follow its last (it makes incoherent writes visible by the frame's end).
struct PassBarriers {
  BarrierFlags before = BarrierFlags::none;
  BarrierFlags after = BarrierFlags::none;

  friend bool operator==(const PassBarriers&, const PassBarriers&) = default;
};

// A type-tagged pointer to the command list a sink made for one pass; ExecuteContext checks
// the type when a pass asks for its commands.
struct CommandListRef {
  void* list = nullptr;
  const std::type_info* type = nullptr;
};

// Implemented by the render layer, which records barriers.before when it opens a pass's list
// and barriers.after when it submits it (both calls get the same value). open() may be called from any worker thread, concurrently
// for independent passes; submit() is called on the thread that called FrameGraph::execute(),
// in pass order, each list after its pass recorded. That order is what makes output
// deterministic for every thread count.
class CommandSink {
 public:
  virtual ~CommandSink() = default;

  virtual CommandListRef open(std::uint32_t position, std::string_view pass_name, const PassBarriers& barriers) = 0;
  virtual void submit(std::uint32_t position, CommandListRef list, const PassBarriers& barriers) = 0;
};

}  // namespace brume::graph

// CommandSink: where passes record (one command list each, any thread) and submit (in pass order, one thread).
#pragma once

#include <cstdint>
#include <string_view>
#include <typeinfo>

namespace brume::graph {

// A type-tagged pointer to the command list a sink made for one pass; ExecuteContext checks
// the type when a pass asks for its commands.
struct CommandListRef {
  void* list = nullptr;
  const std::type_info* type = nullptr;
};

// Implemented by the render layer. open() may be called from any worker thread, concurrently
// for independent passes; submit() is called on the thread that called FrameGraph::execute(),
// in pass order, each list after its pass recorded. That order is what makes output
// deterministic for every thread count.
class CommandSink {
 public:
  virtual ~CommandSink() = default;

  virtual CommandListRef open(std::uint32_t position, std::string_view pass_name) = 0;
  virtual void submit(std::uint32_t position, CommandListRef list) = 0;
};

}  // namespace brume::graph

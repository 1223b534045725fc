// ExecuteContext: per-pass execution facts (frame, position) and the command list the pass records into.
#pragma once

#include <cstdint>
#include <typeinfo>

#include "brume/base/assert.hpp"
#include "brume/graph/command_sink.hpp"

namespace brume::graph {

class ExecuteContext {
 public:
  [[nodiscard]] std::uint64_t frame() const { return frame_; }
  // The pass's index in execution order; command submission follows it.
  [[nodiscard]] std::uint32_t position() const { return position_; }

  [[nodiscard]] bool has_commands() const { return list_.list != nullptr; }
  // The list the CommandSink opened for this pass; T must be the type the sink made.
  template <class T>
  [[nodiscard]] T& commands() const {
    BRUME_ASSERT(list_.list != nullptr, "ExecuteContext::commands(): execute() was given no CommandSink");
    BRUME_ASSERT(list_.type != nullptr && *list_.type == typeid(T),
                 "ExecuteContext::commands<T>(): T is not the sink's command list type");
    return *static_cast<T*>(list_.list);
  }

 private:
  friend class FrameGraph;
  ExecuteContext(std::uint64_t frame, std::uint32_t position, CommandListRef list)
      : frame_(frame), position_(position), list_(list) {}

  std::uint64_t frame_;
  std::uint32_t position_;
  CommandListRef list_;
};

}  // namespace brume::graph

// ExecuteDesc: what FrameGraph::execute() records and submits with (job system, command sink, GPU timer).
#pragma once

#include "brume/graph/command_sink.hpp"
#include "brume/graph/gpu_timer.hpp"

namespace brume::jobs {
class JobSystem;
}

namespace brume::graph {

struct ExecuteDesc {
  jobs::JobSystem* jobs = nullptr;  // nullptr: record every pass on the calling thread
  CommandSink* sink = nullptr;      // nullptr: passes get no command list (CPU-only passes)
  GpuTimer* gpu_timer = nullptr;    // nullptr: no GPU times
};

}  // namespace brume::graph

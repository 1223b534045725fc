// FrameGraph::execute(): record passes as jobs (parallel where independent), submit in pass order, keep timings.
#include <chrono>
#include <exception>
#include <vector>

#include "brume/graph/frame_graph.hpp"
#include "brume/jobs/job_system.hpp"
#include "graph_state.hpp"

namespace brume::graph {

using detail::GraphState;

void FrameGraph::execute(const ExecuteDesc& desc) {
  GraphState& s = *state_;
  BRUME_ASSERT(s.compiled, "FrameGraph::execute() without a successful compile()");
  BRUME_ASSERT(!s.executed, "FrameGraph::execute() twice in one frame");
  s.executed = true;

  const auto n = static_cast<std::uint32_t>(s.order.size());
  FrameTimings timings;
  timings.frame = s.frame;
  timings.passes.resize(n);
  std::vector<CommandListRef> lists(n);
  std::vector<std::exception_ptr> errors(n);

  auto record = [&](std::uint32_t pos) {
    const std::uint32_t p = s.order[pos];
    const detail::PassNode& pass = s.passes[p];
    const auto t0 = std::chrono::steady_clock::now();
    try {
      lists[pos] = desc.sink != nullptr ? desc.sink->open(pos, pass.name, pass.barriers) : CommandListRef{};
      ExecuteContext ctx(s.frame, pos, lists[pos]);
      const PassResources res(s, p);
      pass.callback->execute(res, ctx);
    } catch (...) {
      errors[pos] = std::current_exception();
    }
    const auto t1 = std::chrono::steady_clock::now();
    timings.passes[pos].cpu_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  };
  bool failed = false;
  auto submit = [&](std::uint32_t pos) {
    if (errors[pos]) failed = true;
    if (failed) return;  // nothing after a failed pass reaches the backend
    if (desc.gpu_timer != nullptr) desc.gpu_timer->begin_pass(s.frame, pos);
    if (desc.sink != nullptr) desc.sink->submit(pos, lists[pos], s.passes[s.order[pos]].barriers);
    if (desc.gpu_timer != nullptr) desc.gpu_timer->end_pass(s.frame, pos);
  };

  if (desc.jobs == nullptr || desc.jobs->thread_count() <= 1) {
    for (std::uint32_t pos = 0; pos < n; ++pos) {
      record(pos);
      submit(pos);
    }
  } else {
    std::vector<jobs::JobHandle> handles(n);
    std::vector<jobs::JobHandle> deps;
    for (std::uint32_t pos = 0; pos < n; ++pos) {
      deps.clear();
      for (std::uint32_t d = s.dep_begin[pos]; d < s.dep_begin[pos + 1]; ++d) deps.push_back(handles[s.deps[d]]);
      handles[pos] = desc.jobs->submit([&record, pos] { record(pos); }, deps);
    }
    // Submission in pass order while later passes may still be recording.
    for (std::uint32_t pos = 0; pos < n; ++pos) {
      desc.jobs->wait(handles[pos]);
      submit(pos);
    }
  }

  for (std::uint32_t pos = 0; pos < n; ++pos) timings.passes[pos].name = s.passes[s.order[pos]].name;
  s.timings.push_back(std::move(timings));
  while (s.timings.size() > kTimingFrames) s.timings.pop_front();
  if (desc.gpu_timer != nullptr) {
    std::vector<double> gpu;
    for (FrameTimings& t : s.timings) {
      if (t.gpu_complete) continue;
      gpu.assign(t.passes.size(), 0.0);
      if (!desc.gpu_timer->read_results(t.frame, gpu)) continue;
      for (std::size_t i = 0; i < t.passes.size(); ++i) t.passes[i].gpu_ms = gpu[i];
      t.gpu_complete = true;
    }
  }

  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace brume::graph

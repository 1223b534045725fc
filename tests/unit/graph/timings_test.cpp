// Per-pass timings: CPU time bounds the pass's own wall time from below; GPU times arrive from the timer later.
#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "graph_test_support.hpp"

using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;

namespace {

// Answers a frame's queries two frames after it was issued, with 1000*frame + position ms,
// and logs every call so the test can check where begin/end fall relative to submission.
class LaggingTimer final : public GpuTimer {
 public:
  void begin_pass(std::uint64_t frame, std::uint32_t position) override {
    log.push_back("begin " + std::to_string(frame) + ":" + std::to_string(position));
    issued[frame] = std::max(issued[frame], position + 1);
  }
  void end_pass(std::uint64_t frame, std::uint32_t position) override {
    log.push_back("end " + std::to_string(frame) + ":" + std::to_string(position));
  }
  bool read_results(std::uint64_t frame, std::span<double> gpu_ms) override {
    if (now < frame + 2) return false;
    for (std::size_t i = 0; i < gpu_ms.size(); ++i) gpu_ms[i] = 1000.0 * static_cast<double>(frame) + static_cast<double>(i);
    return true;
  }
  std::uint64_t now = 0;
  std::vector<std::string> log;
  std::map<std::uint64_t, std::uint32_t> issued;
};

class LogSink final : public CommandSink {
 public:
  explicit LogSink(std::vector<std::string>& log) : log_(log) {}
  CommandListRef open(std::uint32_t, std::string_view, const PassBarriers&) override {
    return CommandListRef{&dummy_, &typeid(int)};
  }
  void submit(std::uint32_t position, CommandListRef, const PassBarriers&) override { log_.push_back("submit " + std::to_string(position)); }

 private:
  std::vector<std::string>& log_;
  int dummy_ = 0;
};

}  // namespace

TEST_CASE("graph timings: a pass's CPU time is at least the time it spent", "[null]") {
  // The pass spins until the steady clock has advanced 2 ms, so its measured time, taken
  // around the call with the same clock, cannot be less. (A lower bound only: no upper bound
  // is asserted, as the machine may be busy.)
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  (void)g.add_pass<NoData>("test-slow", [](PassBuilder& b, NoData&) { b.side_effect(); },
                           [](const NoData&, const PassResources&, ExecuteContext&) {
                             const auto t0 = std::chrono::steady_clock::now();
                             while (std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(2)) {
                             }
                           });
  (void)g.add_pass<NoData>("test-fast", [](PassBuilder& b, NoData&) { b.side_effect(); },
                           [](const NoData&, const PassResources&, ExecuteContext&) {});
  REQUIRE(g.compile().ok());
  g.execute();
  const FrameTimings* t = g.timings(0);
  REQUIRE(t != nullptr);
  REQUIRE(t->passes.size() == 2);
  CHECK(t->passes[0].name == "test-slow");
  CHECK(t->passes[0].cpu_ms >= 2.0);
  CHECK(t->passes[1].cpu_ms >= 0.0);
  CHECK_FALSE(t->passes[0].gpu_ms.has_value());  // no timer given
}

TEST_CASE("graph timings: GPU times filled in when the timer reports them, frames later", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  LaggingTimer timer;
  std::vector<std::string> order;
  LogSink sink(order);
  for (std::uint64_t frame = 0; frame < 12; ++frame) {
    timer.now = frame;
    for (int p = 0; p < 3; ++p)
      (void)g.add_pass<NoData>("test-pass-" + std::to_string(p), [](PassBuilder& b, NoData&) { b.side_effect(); },
                               [](const NoData&, const PassResources&, ExecuteContext&) {});
    REQUIRE(g.compile().ok());
    g.execute(ExecuteDesc{nullptr, &sink, &timer});
    // Frame f's results are readable once now >= f + 2, i.e. right after frame f + 2 ran.
    for (std::uint64_t f = frame >= FrameGraph::kTimingFrames ? frame - FrameGraph::kTimingFrames + 1 : 0; f <= frame; ++f) {
      const FrameTimings* t = g.timings(f);
      REQUIRE(t != nullptr);
      INFO("frame " << frame << " looking at " << f);
      CHECK(t->gpu_complete == (f + 2 <= frame));
      for (std::size_t i = 0; i < t->passes.size(); ++i) {
        if (f + 2 <= frame) {
          CHECK(t->passes[i].gpu_ms == 1000.0 * static_cast<double>(f) + static_cast<double>(i));
        } else {
          CHECK_FALSE(t->passes[i].gpu_ms.has_value());
        }
      }
    }
    g.reset();
  }
  CHECK(g.timings(0) == nullptr);  // only kTimingFrames are kept
  // begin/end bracket each submission, in pass order.
  for (std::uint32_t p = 0; p < 3; ++p) {
    CHECK(timer.log[2 * p] == "begin 0:" + std::to_string(p));
    CHECK(timer.log[2 * p + 1] == "end 0:" + std::to_string(p));
  }
  CHECK(order.size() == 36);
  CHECK(timer.issued.size() == 12);
}

// Execution: submission follows pass order for every thread count; parallel recording respects every hazard.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "graph_test_support.hpp"

using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;
using brume::graph::test::TestRng;

namespace {

// One command list per pass (a list of strings); submit() appends the list to one trace.
class TraceSink final : public CommandSink {
 public:
  using List = std::vector<std::string>;
  CommandListRef open(std::uint32_t position, std::string_view, const PassBarriers&) override {
    std::lock_guard lock(mutex_);
    auto& slot = lists_[position];
    slot = std::make_unique<List>();
    return CommandListRef{slot.get(), &typeid(List)};
  }
  void submit(std::uint32_t position, CommandListRef list, const PassBarriers&) override {
    trace.push_back("submit " + std::to_string(position));
    for (const std::string& s : *static_cast<List*>(list.list)) trace.push_back(s);
  }
  std::vector<std::string> trace;

 private:
  std::mutex mutex_;
  std::map<std::uint32_t, std::unique_ptr<List>> lists_;
};

// Host memory behind backend ids: every texture is 16 doubles.
struct HostMemory {
  std::map<std::uint64_t, std::vector<double>> cells;
  std::vector<double>& at(std::uint64_t id) { return cells.at(id); }
};

struct Io {
  std::vector<TextureHandle> in;
  TextureHandle out;
};

constexpr std::size_t kCells = 16;

// A random DAG of `n` passes: pass p reads up to three earlier outputs and writes
// out = p + sum(in) into a transient (or, for some, into a fresh import it owns), cell by
// cell, spinning a little so that parallel passes overlap. `expected` gets the same
// recurrence evaluated directly by the test.
void build_compute_graph(FrameGraph& g, std::uint64_t seed, HostMemory& mem, std::vector<TextureHandle>& sinks,
                         std::map<std::uint64_t, double>& expected_of_import) {
  TestRng rng(seed);
  const std::uint32_t n = 40;
  std::vector<TextureHandle> outs;
  std::vector<double> value(n);  // the test's own evaluation of each pass's output
  for (std::uint32_t p = 0; p < n; ++p) {
    const bool to_import = rng.next(4) == 0;
    const std::uint64_t import_id = 1000 + p;
    std::vector<std::uint32_t> inputs;
    for (std::uint32_t k = p == 0 ? 0 : rng.next(4); k > 0; --k) inputs.push_back(rng.next(p));
    double v = p;
    for (std::uint32_t i : inputs) v += value[i];
    value[p] = v;
    if (to_import) {
      mem.cells[import_id].assign(kCells, -1.0);
      expected_of_import[import_id] = v;
    }
    const Io& io = g.add_pass<Io>(
        "test-pass-" + std::to_string(p),
        [&](PassBuilder& b, Io& d) {
          for (std::uint32_t i : inputs) d.in.push_back(b.read(outs[i], TextureUsage::sampled));
          const TextureHandle target = to_import ? b.import_texture("test-import-" + std::to_string(p), {}, import_id)
                                                 : b.create_texture("test-out-" + std::to_string(p), {});
          d.out = b.write(target, TextureUsage::color_target);
        },
        [&mem, p](const Io& d, const PassResources& r, ExecuteContext& ctx) {
          std::vector<double>& out = mem.at(r.texture(d.out));
          for (std::size_t c = 0; c < kCells; ++c) {
            double sum = p;
            for (TextureHandle h : d.in) sum += mem.at(r.texture(h))[c];
            volatile double spin = 0;  // widen the window in which a missing dependency would race
            for (int k = 0; k < 200; ++k) spin = spin + 1.0;
            out[c] = sum;
          }
          if (ctx.has_commands()) ctx.commands<TraceSink::List>().push_back("test-pass-" + std::to_string(p) + " = " + std::to_string(out[0]));
        });
    outs.push_back(io.out);
    if (to_import) sinks.push_back(io.out);
  }
}

// Allocator that backs every created texture with host cells.
class HostAllocator final : public ResourceAllocator {
 public:
  explicit HostAllocator(HostMemory& m) : mem_(m) {}
  brume::Result<std::uint64_t> create_texture(const TextureDesc&, TextureUsage, std::string_view) override {
    const std::uint64_t id = next_++;
    mem_.cells[id].assign(kCells, -1.0);
    return id;
  }
  brume::Result<std::uint64_t> create_buffer(const BufferDesc&, BufferUsage, std::string_view) override {
    return next_++;
  }
  void destroy_texture(std::uint64_t id) override { mem_.cells.erase(id); }
  void destroy_buffer(std::uint64_t) override {}

 private:
  HostMemory& mem_;
  std::uint64_t next_ = 1;
};

}  // namespace

TEST_CASE("graph execution: results and submission trace are identical for every thread count", "[null]") {
  // The values are sums of small integers, exact in doubles, so any missing dependency (a pass
  // reading an input before its producer, or an aliased texture reused too early) shows as a
  // wrong value. The trace (submission order + what each list recorded) must not depend on
  // the thread count.
  std::vector<std::string> reference_trace;
  for (std::uint32_t workers : {0u, 1u, 2u, 3u, 7u}) {
    brume::jobs::JobSystem jobs(brume::jobs::JobSystemDesc{workers, false});
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      HostMemory mem;
      HostAllocator alloc(mem);
      FrameGraph g(alloc);
      std::vector<TextureHandle> sinks;
      std::map<std::uint64_t, double> expected;
      build_compute_graph(g, seed, mem, sinks, expected);
      REQUIRE(g.compile().ok());
      TraceSink sink;
      g.execute(ExecuteDesc{&jobs, &sink, nullptr});
      INFO("workers " << workers << " seed " << seed);
      for (const auto& [id, v] : expected)
        for (double c : mem.at(id)) CHECK(c == v);
      // Submissions are numbered 0, 1, 2, ... in order.
      std::uint32_t next = 0;
      for (const std::string& line : sink.trace)
        if (line.rfind("submit ", 0) == 0) CHECK(line == "submit " + std::to_string(next++));
      CHECK(next == g.execution_order().size());
      if (seed == 1) {
        if (reference_trace.empty()) reference_trace = sink.trace;
        CHECK(sink.trace == reference_trace);
      }
    }
  }
  CHECK_FALSE(reference_trace.empty());
}

TEST_CASE("graph execution: run_after reorders, everything else keeps declaration order", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  std::vector<std::string> ran;
  auto log = [&ran](const NoData&, const PassResources& r, ExecuteContext&) { ran.emplace_back(r.pass_name()); };
  (void)g.add_pass<NoData>("test-readback", [](PassBuilder& b, NoData&) { b.side_effect(); b.run_after("test-present"); }, log);
  (void)g.add_pass<NoData>("test-other", [](PassBuilder& b, NoData&) { b.side_effect(); }, log);
  (void)g.add_pass<NoData>("test-present", [](PassBuilder& b, NoData&) { b.side_effect(); }, log);
  REQUIRE(g.compile().ok());
  g.execute();
  CHECK(ran == std::vector<std::string>{"test-other", "test-present", "test-readback"});
}

TEST_CASE("graph execution: an exception stops submission at the failing pass and is re-thrown", "[null]") {
  RecordingAllocator alloc;
  brume::jobs::JobSystem jobs(brume::jobs::JobSystemDesc{2, false});
  FrameGraph g(alloc);
  for (int p = 0; p < 6; ++p) {
    (void)g.add_pass<NoData>(
        "test-pass-" + std::to_string(p), [](PassBuilder& b, NoData&) { b.side_effect(); },
        [p](const NoData&, const PassResources&, ExecuteContext& ctx) {
          ctx.commands<TraceSink::List>().push_back("ran");
          if (p == 3) throw std::runtime_error("test-pass-3 failed");
        });
  }
  REQUIRE(g.compile().ok());
  TraceSink sink;
  CHECK_THROWS_WITH(g.execute(ExecuteDesc{&jobs, &sink, nullptr}), "test-pass-3 failed");
  CHECK(sink.trace == std::vector<std::string>{"submit 0", "ran", "submit 1", "ran", "submit 2", "ran"});
}

TEST_CASE("graph execution: independent passes record concurrently on the job system", "[null]") {
  // Two passes with no dependency each announce themselves and wait for the other. If the graph
  // serialised them (a spurious dependency), neither would ever see the other; the 10 s bound
  // only keeps a broken build from hanging, it is not a timing assertion.
  brume::jobs::JobSystem jobs(brume::jobs::JobSystemDesc{2, false});
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  std::atomic<int> arrived{0};
  std::atomic<int> saw_both{0};
  for (int p = 0; p < 2; ++p) {
    (void)g.add_pass<NoData>(
        "test-pass-" + std::to_string(p), [](PassBuilder& b, NoData&) { b.side_effect(); },
        [&arrived, &saw_both](const NoData&, const PassResources&, ExecuteContext&) {
          arrived.fetch_add(1);
          const auto t0 = std::chrono::steady_clock::now();
          while (arrived.load() < 2 && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10)) {
          }
          if (arrived.load() == 2) saw_both.fetch_add(1);
        });
  }
  REQUIRE(g.compile().ok());
  g.execute(ExecuteDesc{&jobs, nullptr, nullptr});
  CHECK(saw_both.load() == 2);
}

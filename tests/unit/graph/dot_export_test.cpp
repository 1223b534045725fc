// Graphviz export: one node per pass (culled ones dashed and labelled), one edge per declared read and write.
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "graph_test_support.hpp"

using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;

namespace {
struct Out {
  TextureHandle t;
};
std::string line_with(const std::string& dot, const std::string& what) {
  std::istringstream in(dot);
  for (std::string line; std::getline(in, line);)
    if (line.find(what) != std::string::npos) return line;
  return {};
}
}  // namespace

TEST_CASE("graph dot: passes, culled passes and every access appear", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  auto noop = [](const auto&, const PassResources&, ExecuteContext&) {};
  const TextureHandle back = g.import_texture("core-backbuffer", {}, 5);
  const Out& a = g.add_pass<Out>("fog-inject", [](PassBuilder& b, Out& d) { d.t = b.write(b.create_texture("fog-density", {}), TextureUsage::color_target); }, noop);
  (void)g.add_pass<Out>("fog-resolve", [&](PassBuilder& b, Out& d) { b.read(a.t, TextureUsage::sampled); d.t = b.write(back, TextureUsage::color_target); }, noop);
  (void)g.add_pass<Out>("fog-debug", [&](PassBuilder& b, Out& d) { b.read(a.t, TextureUsage::sampled); d.t = b.write(b.create_texture("fog-debug-view", {}), TextureUsage::color_target); }, noop);
  REQUIRE(g.compile().ok());
  const std::string dot = g.to_dot();
  CHECK(dot.rfind("digraph", 0) == 0);
  CHECK(dot.back() == '\n');
  const std::string debug = line_with(dot, "label=\"fog-debug\\n");
  CHECK(debug.find("(culled)") != std::string::npos);
  CHECK(debug.find("dashed") != std::string::npos);
  const std::string inject = line_with(dot, "label=\"fog-inject\\n");
  CHECK(inject.find("#0") != std::string::npos);
  CHECK(inject.find("culled") == std::string::npos);
  // Declared accesses: inject 1 write; resolve 1 read + 1 write; debug 1 read + 1 write.
  std::size_t edges = 0;
  for (std::size_t at = dot.find("->"); at != std::string::npos; at = dot.find("->", at + 2)) ++edges;
  CHECK(edges == 5);
  CHECK(line_with(dot, "fog-debug-view v1").find("unused") != std::string::npos);
  CHECK(line_with(dot, "core-backbuffer v1").find("lightblue") != std::string::npos);
}

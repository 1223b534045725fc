// Every frame-graph validation error is reached, and compile() returns its stable code naming pass and resource.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "graph_test_support.hpp"

using namespace brume;
using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;
using brume::graph::test::kNoop;
using brume::graph::test::One;

namespace {

// The code compile() returns and the message, for assertions on both.
Error compile_error(FrameGraph& g) {
  Status st = g.compile();
  REQUIRE_FALSE(st.ok());
  return st.error();
}

bool names(const Error& e, std::string_view what) { return e.message.find(what) != std::string::npos; }

}  // namespace

TEST_CASE("graph catalogue: every code has a distinct name and meaning", "[null]") {
  // Tests and tools key on the catalogue; a repeated value or name would make
  // two failures indistinguishable.
  std::set<int> values;
  std::set<std::string_view> seen;
#define BRUME_TEST_COLLECT(name, value, meaning) \
  values.insert(value);                          \
  seen.insert(graph_error_name(value));
  BRUME_GRAPH_ERRORS(BRUME_TEST_COLLECT)
#undef BRUME_TEST_COLLECT
  CHECK(values.size() == 17);
  CHECK(seen.size() == 17);
  CHECK(seen.count("unknown") == 0);
  CHECK(graph_error_name(code(GraphErrc::kCycle)) == "kCycle");
  CHECK(graph_error_name(12345) == "unknown");
}

TEST_CASE("graph validation: kInvalidName for pass and resource names", "[null]") {
  RecordingAllocator alloc;
  {
    FrameGraph g(alloc);
    (void)g.add_pass<NoData>("FogInject", [](PassBuilder& b, NoData&) { b.side_effect(); }, kNoop);
    const Error e = compile_error(g);
    CHECK(e.code == code(GraphErrc::kInvalidName));
    CHECK(names(e, "FogInject"));
  }
  {
    FrameGraph g(alloc);
    (void)g.add_pass<NoData>(
        "fog-inject", [](PassBuilder& b, NoData&) { (void)b.write(b.create_texture("density", {}), TextureUsage::color_target); }, kNoop);
    const Error e = compile_error(g);
    CHECK(e.code == code(GraphErrc::kInvalidName));
    CHECK(names(e, "fog-inject"));
    CHECK(names(e, "'density'"));
  }
}

TEST_CASE("graph validation: kDuplicatePassName", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  for (int i = 0; i < 2; ++i)
    (void)g.add_pass<NoData>("fog-inject", [](PassBuilder& b, NoData&) { b.side_effect(); }, kNoop);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kDuplicatePassName));
  CHECK(names(e, "fog-inject"));
}

TEST_CASE("graph validation: kInvalidDesc names the field and value", "[null]") {
  RecordingAllocator alloc;
  struct Case {
    TextureDesc desc;
    const char* field;
  };
  TextureDesc zero_width;
  zero_width.width = 0;
  TextureDesc too_many_mips;  // 16 texels: levels 16, 8, 4, 2, 1 = 5, so 6 is one too many
  too_many_mips.width = 16;
  too_many_mips.height = 16;
  too_many_mips.mip_levels = 6;
  TextureDesc depth_on_2d;
  depth_on_2d.depth = 4;
  TextureDesc layers_on_3d;
  layers_on_3d.dimension = TextureDimension::k3D;
  layers_on_3d.layers = 2;
  for (const Case& c : {Case{zero_width, "width = 0"}, Case{too_many_mips, "mip_levels = 6"},
                        Case{depth_on_2d, "depth = 4"}, Case{layers_on_3d, "layers = 2"}}) {
    FrameGraph g(alloc);
    (void)g.add_pass<NoData>(
        "fog-inject", [&](PassBuilder& b, NoData&) { (void)b.write(b.create_texture("fog-density", c.desc), TextureUsage::color_target); }, kNoop);
    const Error e = compile_error(g);
    CHECK(e.code == code(GraphErrc::kInvalidDesc));
    CHECK(names(e, c.field));
    CHECK(names(e, "fog-density"));
  }
  {
    // The 5-level chain of a 16x16 texture is the largest valid one: no error.
    FrameGraph g(alloc);
    TextureDesc full = too_many_mips;
    full.mip_levels = 5;
    (void)g.add_pass<NoData>(
        "fog-inject",
        [&](PassBuilder& b, NoData&) {
          (void)b.write(b.create_texture("fog-density", full), TextureUsage::color_target);
          b.side_effect();
        },
        kNoop);
    CHECK(g.compile().ok());
  }
  {
    FrameGraph g(alloc);
    BufferDesc empty;
    empty.size = 0;
    (void)g.add_pass<NoData>(
        "fog-inject", [&](PassBuilder& b, NoData&) { (void)b.write(b.create_buffer("fog-list", empty), BufferUsage::storage_write); }, kNoop);
    const Error e = compile_error(g);
    CHECK(e.code == code(GraphErrc::kInvalidDesc));
    CHECK(names(e, "size = 0"));
  }
  {
    FrameGraph g(alloc);
    (void)g.import_texture("core-backbuffer", {}, 0);
    const Error e = compile_error(g);
    CHECK(e.code == code(GraphErrc::kInvalidDesc));
    CHECK(names(e, "backend_id = 0"));
  }
}

TEST_CASE("graph validation: kUnknownHandle for an invalid handle and one from the previous frame", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  (void)g.add_pass<NoData>(
      "fog-inject", [](PassBuilder& b, NoData&) { b.read(TextureHandle{}, TextureUsage::sampled); b.side_effect(); }, kNoop);
  Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kUnknownHandle));
  CHECK(names(e, "fog-inject"));

  g.reset();
  const One& first = g.add_pass<One>(
      "fog-inject",
      [](PassBuilder& b, One& d) {
        d.t = b.write(b.create_texture("fog-density", {}), TextureUsage::color_target);
        b.side_effect();
      },
      kNoop);
  const TextureHandle old = first.t;
  REQUIRE(g.compile().ok());
  g.execute();
  g.reset();
  (void)g.add_pass<NoData>(
      "fog-resolve", [&](PassBuilder& b, NoData&) { b.read(old, TextureUsage::sampled); b.side_effect(); }, kNoop);
  e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kUnknownHandle));
  CHECK(names(e, "fog-resolve"));
  CHECK(names(e, "never made"));
}

TEST_CASE("graph validation: kReadBeforeWrite", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  (void)g.add_pass<NoData>(
      "fog-resolve",
      [](PassBuilder& b, NoData&) {
        b.read(b.create_texture("fog-density", {}), TextureUsage::sampled);
        b.side_effect();
      },
      kNoop);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kReadBeforeWrite));
  CHECK(names(e, "fog-resolve"));
  CHECK(names(e, "fog-density"));
}

TEST_CASE("graph validation: an imported resource is readable before any write", "[null]") {
  // Version 0 of an import is its external contents, so the read is legal: the contrast case
  // for kReadBeforeWrite.
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const TextureHandle shadow = g.import_texture("core-shadow-map", {}, 77);
  (void)g.add_pass<NoData>("fog-resolve", [&](PassBuilder& b, NoData&) { b.read(shadow, TextureUsage::sampled); b.side_effect(); }, kNoop);
  CHECK(g.compile().ok());
}

TEST_CASE("graph validation: kStaleVersion when reading a superseded version", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const One& a = g.add_pass<One>(
      "fog-inject", [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-density", {}), TextureUsage::color_target); }, kNoop);
  const TextureHandle v1 = a.t;
  const One& c = g.add_pass<One>("fog-blur", [&](PassBuilder& b, One& d) { d.t = b.write(v1, TextureUsage::color_target); }, kNoop);
  (void)c;
  (void)g.add_pass<NoData>("fog-resolve", [&](PassBuilder& b, NoData&) { b.read(v1, TextureUsage::sampled); b.side_effect(); }, kNoop);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kStaleVersion));
  CHECK(names(e, "fog-resolve"));
  CHECK(names(e, "fog-density"));
  CHECK(names(e, "fog-blur"));  // the pass that superseded it
}

TEST_CASE("graph validation: kDuplicateWriter for two writes of one version", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const TextureHandle density = g.import_texture("fog-density", {}, 5);
  (void)g.add_pass<NoData>("fog-inject", [&](PassBuilder& b, NoData&) { (void)b.write(density, TextureUsage::color_target); }, kNoop);
  (void)g.add_pass<NoData>("fog-inject-more", [&](PassBuilder& b, NoData&) { (void)b.write(density, TextureUsage::color_target); }, kNoop);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kDuplicateWriter));
  CHECK(names(e, "fog-inject-more"));
  CHECK(names(e, "'fog-inject'"));
  CHECK(names(e, "fog-density"));
}

TEST_CASE("graph validation: kUnknownPass for run_after of a missing pass", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  (void)g.add_pass<NoData>(
      "fog-resolve", [](PassBuilder& b, NoData&) { b.run_after("fog-nowhere"); b.side_effect(); }, kNoop);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kUnknownPass));
  CHECK(names(e, "fog-resolve"));
  CHECK(names(e, "fog-nowhere"));
}

TEST_CASE("graph validation: kCycle through run_after and a resource edge", "[null]") {
  // fog-resolve reads what fog-inject writes (inject before resolve), and fog-inject asks to
  // run after fog-resolve: no order satisfies both.
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const One& inject = g.add_pass<One>(
      "fog-inject",
      [](PassBuilder& b, One& d) {
        d.t = b.write(b.create_texture("fog-density", {}), TextureUsage::color_target);
        b.run_after("fog-resolve");
      },
      kNoop);
  (void)g.add_pass<NoData>("fog-resolve", [&](PassBuilder& b, NoData&) { b.read(inject.t, TextureUsage::sampled); b.side_effect(); }, kNoop);
  (void)g.add_pass<NoData>("fog-other", [](PassBuilder& b, NoData&) { b.side_effect(); }, kNoop);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kCycle));
  CHECK(names(e, "'fog-inject'"));
  CHECK(names(e, "'fog-resolve'"));
  CHECK_FALSE(names(e, "fog-other"));  // not on the cycle
}

TEST_CASE("graph validation: kAllocationFailed leaves nothing in use", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  (void)g.add_pass<NoData>(
      "fog-inject",
      [](PassBuilder& b, NoData&) {
        (void)b.write(b.create_texture("fog-density", {}), TextureUsage::color_target);
        b.side_effect();
      },
      kNoop);
  alloc.fail_next = true;
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kAllocationFailed));
  CHECK(names(e, "fog-density"));
  CHECK(g.execution_order().empty());
  // The allocator recovers: compiling again in the same frame succeeds and creates exactly one texture.
  alloc.fail_next = false;
  REQUIRE(g.compile().ok());
  CHECK(alloc.creations == 1);
}

TEST_CASE("graph validation: kHistoryMismatch for one history with two descs in a frame", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  TextureDesc a;
  a.width = 64;
  TextureDesc b = a;
  b.width = 32;
  (void)g.history_texture("taa-history", a, TextureUsage::sampled | TextureUsage::color_target);
  const HistoryTexture same = g.history_texture("taa-history", a, TextureUsage::sampled | TextureUsage::color_target);
  CHECK(same.current.valid());
  (void)g.history_texture("taa-history", b, TextureUsage::sampled | TextureUsage::color_target);
  const Error e = compile_error(g);
  CHECK(e.code == code(GraphErrc::kHistoryMismatch));
  CHECK(names(e, "taa-history"));
}

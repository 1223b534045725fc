// Pass usages: which read()/write() usages are legal (every subset, both formats), and that resources are created with exactly the union used.
#include <catch2/catch.hpp>

#include <string>

#include "graph_test_support.hpp"

using namespace brume;
using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;
using brume::graph::test::kNoop;
using brume::graph::test::One;
using brume::graph::test::OneBuffer;

namespace {

bool names(const Error& e, std::string_view what) { return e.message.find(what) != std::string::npos; }

// The rules, restated bit by bit from the API's documentation (not from the library's
// constants): a read may name sampled (bit 0), storage_read (1), color_target (3),
// depth_target (4), copy_src (5); a write storage_write (2), color_target, depth_target,
// copy_dst (6), and storage_read only together with storage_write. Depth formats cannot be
// storage images or colour targets; colour formats cannot be depth targets.
int expected_texture_code(std::uint32_t bits, bool write, bool depth_format) {
  if (bits == 0) return code(GraphErrc::kInvalidUsage);
  std::uint32_t allowed = write ? 0b1011100u : 0b0111011u;
  if (write && (bits & 0b100u) != 0) allowed |= 0b10u;
  if ((bits & ~allowed) != 0) return code(GraphErrc::kUsageDirection);
  const std::uint32_t format_bad = depth_format ? 0b01110u : 0b10000u;
  if ((bits & format_bad) != 0) return code(GraphErrc::kUsageFormat);
  return 0;
}

int expected_buffer_code(std::uint32_t bits, bool write) {
  if (bits == 0) return code(GraphErrc::kInvalidUsage);
  // reads: uniform (0), storage_read (1), vertex (3), index (4), copy_src (5); writes: storage_write (2), copy_dst (6).
  std::uint32_t allowed = write ? 0b1000100u : 0b0111011u;
  if (write && (bits & 0b100u) != 0) allowed |= 0b10u;
  return (bits & ~allowed) != 0 ? code(GraphErrc::kUsageDirection) : 0;
}

// A frame where pass "fog-probe" reads or writes one texture (written first by "fog-seed" when read).
int texture_probe(std::uint32_t bits, bool write, TextureFormat format) {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  TextureDesc desc;
  desc.format = format;
  const TextureUsage seed_usage = is_depth_format(format) ? TextureUsage::depth_target : TextureUsage::color_target;
  const One& seed = g.add_pass<One>(
      "fog-seed", [&](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-density", desc), seed_usage); },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-probe",
      [&](PassBuilder& b, NoData&) {
        const auto u = static_cast<TextureUsage>(bits);
        if (write) {
          (void)b.write(seed.t, u);
        } else {
          b.read(seed.t, u);
        }
        b.side_effect();
      },
      kNoop);
  const Status st = g.compile();
  return st.ok() ? 0 : st.error().code;
}

int buffer_probe(std::uint32_t bits, bool write) {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const OneBuffer& seed = g.add_pass<OneBuffer>(
      "fog-seed",
      [&](PassBuilder& b, OneBuffer& d) { d.b = b.write(b.create_buffer("fog-list", {}), BufferUsage::storage_write); },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-probe",
      [&](PassBuilder& b, NoData&) {
        const auto u = static_cast<BufferUsage>(bits);
        if (write) {
          (void)b.write(seed.b, u);
        } else {
          b.read(seed.b, u);
        }
        b.side_effect();
      },
      kNoop);
  const Status st = g.compile();
  return st.ok() ? 0 : st.error().code;
}

}  // namespace

TEST_CASE("graph usage: every texture usage set, read and written, on colour and depth formats", "[null]") {
  // All 128 subsets of the seven bits (and one unknown bit) in both directions on one colour
  // and one depth format: the code compile() returns is the documented rule's.
  for (const TextureFormat format : {TextureFormat::kRGBA16F, TextureFormat::kDepth32F}) {
    for (std::uint32_t bits = 0; bits < 128; ++bits) {
      for (const bool write : {false, true}) {
        INFO("format " << static_cast<int>(format) << " bits " << bits << " write " << write);
        CHECK(texture_probe(bits, write, format) == expected_texture_code(bits, write, is_depth_format(format)));
      }
    }
    CHECK(texture_probe(1u << 7, false, format) == code(GraphErrc::kInvalidUsage));
    CHECK(texture_probe(1u << 7 | 1u, true, format) == code(GraphErrc::kInvalidUsage));
  }
}

TEST_CASE("graph usage: every buffer usage set, read and written", "[null]") {
  for (std::uint32_t bits = 0; bits < 128; ++bits) {
    for (const bool write : {false, true}) {
      INFO("bits " << bits << " write " << write);
      CHECK(buffer_probe(bits, write) == expected_buffer_code(bits, write));
    }
  }
  CHECK(buffer_probe(1u << 9, false) == code(GraphErrc::kInvalidUsage));
}

TEST_CASE("graph usage: errors name the pass, the resource and the usage", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const One& seed = g.add_pass<One>(
      "fog-seed",
      [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-density", {}), TextureUsage::storage_write); },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-probe",
      [&](PassBuilder& b, NoData&) {
        b.read(seed.t, TextureUsage::sampled | TextureUsage::storage_write);
        b.side_effect();
      },
      kNoop);
  const Status st = g.compile();
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == code(GraphErrc::kUsageDirection));
  CHECK(names(st.error(), "fog-probe"));
  CHECK(names(st.error(), "fog-density"));
  CHECK(names(st.error(), "storage_write"));
}

TEST_CASE("graph usage: a transient is created with exactly the union of its executed passes' usages", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  TextureDesc volume;
  volume.dimension = TextureDimension::k3D;
  volume.width = volume.height = volume.depth = 8;
  volume.format = TextureFormat::kRGBA16F;
  const One& inject = g.add_pass<One>(
      "fog-inject",
      [&](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-density", volume), TextureUsage::storage_write); },
      kNoop);
  // Two usages in one pass, one per call: they add up.
  (void)g.add_pass<NoData>(
      "fog-scatter",
      [&](PassBuilder& b, NoData&) {
        b.read(inject.t, TextureUsage::sampled);
        b.read(inject.t, TextureUsage::storage_read);
        b.side_effect();
      },
      kNoop);
  // A culled reader: its copy_src does not count.
  (void)g.add_pass<One>(
      "fog-debug",
      [&](PassBuilder& b, One& d) {
        b.read(inject.t, TextureUsage::copy_src);
        d.t = b.write(b.create_texture("fog-debug-view", {}), TextureUsage::copy_dst);
      },
      kNoop);
  BufferHandle list;
  (void)g.add_pass<NoData>(
      "fog-cull",
      [&](PassBuilder& b, NoData&) {
        list = b.write(b.create_buffer("fog-list", {}), BufferUsage::storage_write);
      },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-draw",
      [&](PassBuilder& b, NoData&) {
        b.read(list, BufferUsage::vertex | BufferUsage::uniform);
        b.side_effect();
      },
      kNoop);
  REQUIRE(g.compile().ok());
  CHECK(g.pass(2).culled);
  const ResourceInfo density = g.resource(inject.t);
  CHECK(density.texture_usage == (TextureUsage::storage_write | TextureUsage::sampled | TextureUsage::storage_read));
  CHECK(density.buffer_usage == BufferUsage::none);
  const auto& made = alloc.created.at(density.backend_id);
  CHECK(made.texture_usage == density.texture_usage);
  CHECK(made.texture == volume);
  const ResourceInfo l = g.resource(list);
  CHECK(alloc.created.at(l.backend_id).buffer_usage ==
        (BufferUsage::storage_write | BufferUsage::vertex | BufferUsage::uniform));
  CHECK(alloc.creations == 2);  // the culled pass's fog-debug-view is never created
}

TEST_CASE("graph usage: storage_read|storage_write reads the version it writes over", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const One& inject = g.add_pass<One>(
      "fog-inject",
      [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-density", {}), TextureUsage::storage_write); },
      kNoop);
  const One& blur = g.add_pass<One>(
      "fog-blur",
      [&](PassBuilder& b, One& d) { d.t = b.write(inject.t, TextureUsage::storage_read | TextureUsage::storage_write); },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-resolve",
      [&](PassBuilder& b, NoData&) {
        b.read(blur.t, TextureUsage::sampled);
        b.side_effect();
      },
      kNoop);
  REQUIRE(g.compile().ok());
  // fog-inject lives only because fog-blur reads its version: a plain write would cull it.
  CHECK_FALSE(g.pass(0).culled);
  CHECK(g.pass(0).position < g.pass(1).position);

  // On a fresh transient there is nothing to read.
  g.reset();
  (void)g.add_pass<NoData>(
      "fog-blur",
      [&](PassBuilder& b, NoData&) {
        (void)b.write(b.create_texture("fog-density", {}), TextureUsage::storage_read | TextureUsage::storage_write);
        b.side_effect();
      },
      kNoop);
  const Status st = g.compile();
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == code(GraphErrc::kReadBeforeWrite));
}

TEST_CASE("graph usage: only transients with equal usage sets alias; the pool reuses by usage too", "[null]") {
  // a and b have one desc and disjoint lifetimes; they share a texture iff their usage sets match.
  for (const bool same : {true, false}) {
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    const TextureUsage second = same ? TextureUsage::color_target : TextureUsage::storage_write;
    const One& a = g.add_pass<One>(
        "fog-a", [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-a-out", {}), TextureUsage::color_target); },
        kNoop);
    const One& ra = g.add_pass<One>(
        "fog-read-a",
        [&](PassBuilder& b, One& d) {
          b.read(a.t, TextureUsage::sampled);
          d.t = b.write(b.create_texture("fog-b-out", {}), second);
        },
        kNoop);
    const One& c = g.add_pass<One>(
        "fog-c",
        [&](PassBuilder& b, One& d) {
          b.read(ra.t, TextureUsage::sampled);
          d.t = b.write(b.create_texture("fog-c-out", {}), second);
        },
        kNoop);
    (void)g.add_pass<NoData>(
        "fog-end",
        [&](PassBuilder& b, NoData&) {
          b.read(c.t, TextureUsage::sampled);
          b.side_effect();
        },
        kNoop);
    REQUIRE(g.compile().ok());
    // fog-a-out lives over [0,1], fog-c-out over [2,3]: disjoint.
    const bool shared = g.resource(a.t).backend_id == g.resource(c.t).backend_id;
    INFO("same usage " << same);
    CHECK(shared == same);
    g.execute();
    // Next frame fog-a-out is used as a storage image too: no pooled texture has that set.
    g.reset();
    const std::size_t before = alloc.creations;
    const One& a2 = g.add_pass<One>(
        "fog-a",
        [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-a-out", {}), TextureUsage::storage_write); },
        kNoop);
    (void)g.add_pass<NoData>(
        "fog-end",
        [&](PassBuilder& b, NoData&) {
          b.read(a2.t, TextureUsage::sampled);
          b.side_effect();
        },
        kNoop);
    REQUIRE(g.compile().ok());
    const auto& made = alloc.created.at(g.resource(a2.t).backend_id);
    CHECK(made.texture_usage == (TextureUsage::storage_write | TextureUsage::sampled));
    CHECK(alloc.creations == before + (same ? 1u : 0u));  // !same: frame 1's fog-b/c set matches
  }
}

TEST_CASE("graph usage: history textures are created with their registered usage and hold passes to it", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  constexpr TextureUsage kUsage = TextureUsage::sampled | TextureUsage::storage_write;
  const HistoryTexture h = g.history_texture("fog-history", {}, kUsage);
  for (const auto& [id, made] : alloc.created) CHECK(made.texture_usage == kUsage);
  CHECK(alloc.creations == 2);
  (void)g.add_pass<NoData>(
      "fog-accumulate",
      [&](PassBuilder& b, NoData&) { (void)b.write(h.current, TextureUsage::color_target); }, kNoop);
  Status st = g.compile();
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == code(GraphErrc::kHistoryUsage));
  CHECK(names(st.error(), "fog-history"));
  CHECK(names(st.error(), "color_target"));

  // Another usage next frame makes both textures anew, without contents.
  g.reset();
  const HistoryTexture h2 = g.history_texture("fog-history", {}, kUsage | TextureUsage::color_target);
  CHECK_FALSE(h2.previous_valid);
  CHECK(alloc.live() == 2);
  CHECK(alloc.creations == 4);
  g.reset();
  (void)g.history_texture("fog-history", {}, TextureUsage::none);
  st = g.compile();
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == code(GraphErrc::kInvalidUsage));
}

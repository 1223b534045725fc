// Derived memory barriers: the table of store → use cases, chains, culling, aliasing, frame edges, and a brute-force replay of GL's rule.
//
// The rule checked is GL 4.5's for incoherent stores (section 7.13.2, glMemoryBarrier): a shader
// store through an image or a storage buffer is seen by a later access only after a barrier
// whose bits include that access's kind; one barrier covers every earlier store of every
// resource; targets, copies and samples are ordered by GL itself.
#include <catch2/catch.hpp>

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "graph_test_support.hpp"

using namespace brume;
using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;
using brume::graph::test::kNoop;
using brume::graph::test::One;
using brume::graph::test::OneBuffer;
using brume::graph::test::TestRng;

namespace {

// "fog-first" writes a texture with `first`, "fog-second" then uses it as `second` (reading,
// or writing when `second_writes`) and is kept alive; returns fog-second's barriers. A write
// does not consume what it overwrites, so for write-after-write the texture is an import:
// writing it keeps fog-first alive, where a transient's first writer would be culled.
PassBarriers texture_pair(TextureUsage first, TextureUsage second, bool second_writes) {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const TextureHandle volume = g.import_texture("fog-volume", {}, 99);
  const One& a = g.add_pass<One>(
      "fog-first",
      [&](PassBuilder& b, One& d) {
        d.t = b.write(second_writes ? volume : b.create_texture("fog-density", {}), first);
      },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-second",
      [&](PassBuilder& b, NoData&) {
        if (second_writes) {
          (void)b.write(a.t, second);
        } else {
          b.read(a.t, second);
        }
        b.side_effect();
      },
      kNoop);
  REQUIRE(g.compile().ok());
  CHECK(g.pass(0).barriers.before == BarrierFlags::none);  // nothing came before the first pass
  return g.pass(1).barriers;
}

PassBarriers buffer_pair(BufferUsage first, BufferUsage second) {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const OneBuffer& a = g.add_pass<OneBuffer>(
      "fog-first", [&](PassBuilder& b, OneBuffer& d) { d.b = b.write(b.create_buffer("fog-list", {}), first); }, kNoop);
  (void)g.add_pass<NoData>(
      "fog-second",
      [&](PassBuilder& b, NoData&) {
        b.read(a.b, second);
        b.side_effect();
      },
      kNoop);
  REQUIRE(g.compile().ok());
  return g.pass(1).barriers;
}

}  // namespace

TEST_CASE("graph barriers: a texture store, then each kind of use", "[null]") {
  using U = TextureUsage;
  CHECK(texture_pair(U::storage_write, U::sampled, false).before == BarrierFlags::texture_fetch);
  CHECK(texture_pair(U::storage_write, U::storage_read, false).before == BarrierFlags::image);
  CHECK(texture_pair(U::storage_write, U::copy_src, false).before == BarrierFlags::transfer);
  CHECK(texture_pair(U::storage_write, U::color_target, false).before == BarrierFlags::framebuffer);
  // Store after store: the second store must not be reordered with the first.
  CHECK(texture_pair(U::storage_write, U::storage_write, true).before == BarrierFlags::image);
  CHECK(texture_pair(U::storage_write, U::storage_read | U::storage_write, true).before == BarrierFlags::image);
  CHECK(texture_pair(U::storage_write, U::color_target, true).before == BarrierFlags::framebuffer);
  CHECK(texture_pair(U::storage_write, U::copy_dst, true).before == BarrierFlags::transfer);
  // Two uses at once need both bits.
  CHECK(texture_pair(U::storage_write, U::sampled | U::storage_read, false).before ==
        (BarrierFlags::texture_fetch | BarrierFlags::image));
}

TEST_CASE("graph barriers: coherent writes (targets, copies) need none", "[null]") {
  using U = TextureUsage;
  for (const TextureUsage first : {U::color_target, U::copy_dst}) {
    for (const TextureUsage second : {U::sampled, U::storage_read, U::copy_src, U::color_target}) {
      const PassBarriers b = texture_pair(first, second, false);
      INFO(to_string(first) << " then " << to_string(second));
      CHECK(b.before == BarrierFlags::none);
      CHECK(b.after == BarrierFlags::none);
    }
    CHECK(texture_pair(first, U::storage_write, true).before == BarrierFlags::none);
  }
}

TEST_CASE("graph barriers: a buffer store, then each kind of use", "[null]") {
  using U = BufferUsage;
  CHECK(buffer_pair(U::storage_write, U::uniform).before == BarrierFlags::uniform);
  CHECK(buffer_pair(U::storage_write, U::storage_read).before == BarrierFlags::storage_buffer);
  CHECK(buffer_pair(U::storage_write, U::vertex).before == BarrierFlags::vertex_index);
  CHECK(buffer_pair(U::storage_write, U::index).before == BarrierFlags::vertex_index);
  CHECK(buffer_pair(U::storage_write, U::copy_src).before == BarrierFlags::transfer);
  CHECK(buffer_pair(U::copy_dst, U::uniform).before == BarrierFlags::none);
  CHECK(buffer_pair(U::copy_dst, U::vertex).before == BarrierFlags::none);
}

TEST_CASE("graph barriers: a chain of three compute passes and a resolve", "[null]") {
  // inject stores a; march loads a and stores b; filter samples b and stores c; resolve samples c.
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const TextureHandle out = g.import_texture("core-backbuffer", {}, 77);
  const One& inject = g.add_pass<One>(
      "fog-inject",
      [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-a", {}), TextureUsage::storage_write); }, kNoop);
  const One& march = g.add_pass<One>(
      "fog-march",
      [&](PassBuilder& b, One& d) {
        b.read(inject.t, TextureUsage::storage_read);
        d.t = b.write(b.create_texture("fog-b", {}), TextureUsage::storage_write);
      },
      kNoop);
  const One& filter = g.add_pass<One>(
      "fog-filter",
      [&](PassBuilder& b, One& d) {
        b.read(march.t, TextureUsage::sampled);
        d.t = b.write(b.create_texture("fog-c", {}), TextureUsage::storage_write);
      },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-resolve",
      [&](PassBuilder& b, NoData&) {
        b.read(filter.t, TextureUsage::sampled);
        (void)b.write(out, TextureUsage::color_target);
      },
      kNoop);
  REQUIRE(g.compile().ok());
  CHECK(g.pass(0).barriers.before == BarrierFlags::none);
  CHECK(g.pass(1).barriers.before == BarrierFlags::image);          // loads fog-a
  CHECK(g.pass(2).barriers.before == BarrierFlags::texture_fetch);  // samples fog-b
  CHECK(g.pass(3).barriers.before == BarrierFlags::texture_fetch);  // samples fog-c
  for (std::uint32_t p = 0; p < 3; ++p) CHECK(g.pass(p).barriers.after == BarrierFlags::none);
  // fog-b and fog-c are used as {storage_write, sampled}: the texture_fetch barriers above came
  // after their last stores, image did not (for fog-c); the pool may hand them to next frame's
  // image stores, so the frame ends with an image barrier. fog-a ({storage_write,
  // storage_read}) was made visible to image access by fog-march's barrier.
  CHECK(g.pass(3).barriers.after == BarrierFlags::image);
  CHECK(g.to_dot().find("barrier before: texture_fetch") != std::string::npos);
  CHECK(g.to_dot().find("barrier after: image") != std::string::npos);
}

TEST_CASE("graph barriers: one barrier serves every later reader of a store", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const One& inject = g.add_pass<One>(
      "fog-inject",
      [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-a", {}), TextureUsage::storage_write); }, kNoop);
  for (const char* name : {"fog-view-1", "fog-view-2", "fog-view-3"}) {
    (void)g.add_pass<NoData>(
        name,
        [&](PassBuilder& b, NoData&) {
          b.read(inject.t, TextureUsage::sampled);
          b.side_effect();
        },
        kNoop);
  }
  REQUIRE(g.compile().ok());
  CHECK(g.pass(1).barriers.before == BarrierFlags::texture_fetch);
  CHECK(g.pass(2).barriers.before == BarrierFlags::none);
  CHECK(g.pass(3).barriers.before == BarrierFlags::none);
}

TEST_CASE("graph barriers: a culled writer adds no barrier", "[null]") {
  // fog-seed fills v1 as a target, fog-view samples v1; fog-scratch stores v2, which only
  // fog-probe reads. Without fog-probe, fog-scratch is culled and nothing needs a barrier.
  for (const bool probe : {false, true}) {
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    const One& seed = g.add_pass<One>(
        "fog-seed",
        [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-a", {}), TextureUsage::color_target); }, kNoop);
    (void)g.add_pass<NoData>(
        "fog-view",
        [&](PassBuilder& b, NoData&) {
          b.read(seed.t, TextureUsage::sampled);
          b.side_effect();
        },
        kNoop);
    const One& scratch = g.add_pass<One>(
        "fog-scratch", [&](PassBuilder& b, One& d) { d.t = b.write(seed.t, TextureUsage::storage_write); }, kNoop);
    if (probe) {
      (void)g.add_pass<NoData>(
          "fog-probe",
          [&](PassBuilder& b, NoData&) {
            b.read(scratch.t, TextureUsage::sampled);
            b.side_effect();
          },
          kNoop);
    }
    REQUIRE(g.compile().ok());
    INFO("probe " << probe);
    CHECK(g.pass(2).culled == !probe);
    BarrierFlags any = BarrierFlags::none;
    for (std::uint32_t p = 0; p < g.pass_count(); ++p) any |= g.pass(p).barriers.before | g.pass(p).barriers.after;
    if (probe) {
      CHECK(g.pass(3).barriers.before == BarrierFlags::texture_fetch);
    } else {
      CHECK(any == BarrierFlags::none);
    }
  }
}

TEST_CASE("graph barriers: a store into aliased memory orders the next transient's store", "[null]") {
  // fog-a and fog-b share one texture (same desc and usage, disjoint lifetimes): fog-b's first
  // store lands on memory fog-a's store used, so it needs an image barrier though no pass
  // reads fog-a after it.
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  constexpr TextureUsage kRead = TextureUsage::sampled;
  const One& a = g.add_pass<One>(
      "fog-a-make", [](PassBuilder& b, One& d) { d.t = b.write(b.create_texture("fog-a", {}), TextureUsage::storage_write); },
      kNoop);
  const One& use_a = g.add_pass<One>(
      "fog-a-use",
      [&](PassBuilder& b, One& d) {
        b.read(a.t, kRead);
        d.t = b.write(b.create_texture("fog-keep", {}), TextureUsage::color_target);
      },
      kNoop);
  const One& bb = g.add_pass<One>(
      "fog-b-make",
      [&](PassBuilder& b, One& d) {
        b.read(use_a.t, kRead);
        d.t = b.write(b.create_texture("fog-b", {}), TextureUsage::storage_write);
      },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-b-use",
      [&](PassBuilder& b, NoData&) {
        b.read(bb.t, kRead);
        b.side_effect();
      },
      kNoop);
  REQUIRE(g.compile().ok());
  REQUIRE(g.resource(a.t).backend_id == g.resource(bb.t).backend_id);
  CHECK(g.pass(1).barriers.before == BarrierFlags::texture_fetch);
  CHECK(g.pass(2).barriers.before == BarrierFlags::image);
  CHECK(g.pass(3).barriers.before == BarrierFlags::texture_fetch);
}

TEST_CASE("graph barriers: imports start the frame clean and end it clean", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const TextureHandle volume = g.import_texture("fog-volume", {}, 41);
  const BufferHandle counts = g.import_buffer("fog-counts", {}, 42);
  // Sampling an import first thing: last frame's stores are taken as visible.
  const auto& first = g.add_pass<NoData>(
      "fog-sample",
      [&](PassBuilder& b, NoData&) {
        b.read(volume, TextureUsage::sampled);
        b.read(counts, BufferUsage::uniform);
        b.side_effect();
      },
      kNoop);
  (void)first;
  TextureHandle v2;
  (void)g.add_pass<NoData>(
      "fog-store",
      [&](PassBuilder& b, NoData&) {
        v2 = b.write(volume, TextureUsage::storage_write);
        (void)b.write(counts, BufferUsage::storage_write);
      },
      kNoop);
  (void)g.add_pass<NoData>(
      "fog-after",
      [&](PassBuilder& b, NoData&) {
        b.read(v2, TextureUsage::sampled);
        b.side_effect();
      },
      kNoop);
  REQUIRE(g.compile().ok());
  CHECK(g.pass(0).barriers.before == BarrierFlags::none);
  CHECK(g.pass(1).barriers.before == BarrierFlags::none);  // store after sample: GL orders it
  CHECK(g.pass(2).barriers.before == BarrierFlags::texture_fetch);
  // Next frame may use the import in any way: every bit not yet issued since the stores.
  const BarrierFlags all_but_fetch = BarrierFlags::image | BarrierFlags::framebuffer | BarrierFlags::transfer |
                                     BarrierFlags::storage_buffer | BarrierFlags::uniform | BarrierFlags::vertex_index;
  CHECK(g.pass(2).barriers.after == all_but_fetch);
  CHECK(g.pass(0).barriers.after == BarrierFlags::none);
  CHECK(g.pass(1).barriers.after == BarrierFlags::none);
}

TEST_CASE("graph barriers: a stored history texture ends the frame visible to its registered uses", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const HistoryTexture h = g.history_texture("fog-history", {}, TextureUsage::storage_write | TextureUsage::sampled);
  (void)g.add_pass<NoData>(
      "fog-accumulate", [&](PassBuilder& b, NoData&) { (void)b.write(h.current, TextureUsage::storage_write); }, kNoop);
  REQUIRE(g.compile().ok());
  CHECK(g.pass(0).barriers.before == BarrierFlags::none);
  CHECK(g.pass(0).barriers.after == (BarrierFlags::image | BarrierFlags::texture_fetch));
}

namespace {

// GL's rule replayed independently of the graph: per backend resource the access kinds that
// would not see its last store; a barrier clears its bits everywhere; a store makes every kind
// unsynced again. Keyed by (is_texture, backend id).
class StoreReplay {
 public:
  void barrier(BarrierFlags f) {
    for (auto& [key, unsynced] : unsynced_) unsynced &= ~static_cast<std::uint32_t>(f);
  }
  [[nodiscard]] std::uint32_t hidden(bool texture, std::uint64_t id, BarrierFlags access) const {
    auto it = unsynced_.find({texture, id});
    return it == unsynced_.end() ? 0u : it->second & static_cast<std::uint32_t>(access);
  }
  void store(bool texture, std::uint64_t id) { unsynced_[{texture, id}] = static_cast<std::uint32_t>(kAllBarrierFlags); }
  [[nodiscard]] bool clean() const {
    for (const auto& [key, unsynced] : unsynced_)
      if (unsynced != 0) return false;
    return true;
  }

 private:
  std::map<std::pair<bool, std::uint64_t>, std::uint32_t> unsynced_;
};

struct Use {
  bool texture = true;
  std::uint32_t resource = 0;  // index into the frame's resources, by creation
  std::uint32_t usage = 0;
  bool write = false;
};

}  // namespace

TEST_CASE("graph barriers: random compute graphs replayed against GL's rule need every bit they get, and get every bit they need", "[null]") {
  // Random graphs of transient and imported textures and buffers with random usages. The
  // replay walks the executed passes in order with the derived barriers and checks (a) no
  // access meets a store it cannot see, (b) every bit of each `before` barrier is needed by
  // some access of its pass, (c) after the last pass's `after` barrier, nothing is unsynced.
  constexpr std::array<TextureUsage, 4> kTexRead = {TextureUsage::sampled, TextureUsage::storage_read,
                                                    TextureUsage::copy_src, TextureUsage::sampled | TextureUsage::storage_read};
  constexpr std::array<TextureUsage, 4> kTexWrite = {TextureUsage::storage_write, TextureUsage::color_target,
                                                     TextureUsage::copy_dst,
                                                     TextureUsage::storage_read | TextureUsage::storage_write};
  constexpr std::array<BufferUsage, 4> kBufRead = {BufferUsage::uniform, BufferUsage::storage_read, BufferUsage::vertex,
                                                   BufferUsage::index};
  constexpr std::array<BufferUsage, 2> kBufWrite = {BufferUsage::storage_write, BufferUsage::copy_dst};
  std::size_t barriers_seen = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    TestRng rng(seed);
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    std::vector<TextureHandle> tex;
    std::vector<BufferHandle> buf;
    std::vector<std::vector<Use>> uses;  // per pass, in declaration order
    std::map<std::uint32_t, std::uint32_t> tex_resource, buf_resource;  // handle slot -> resource index
    std::uint32_t resources = 0;
    for (std::uint32_t i = 0; i < 2; ++i) {
      tex.push_back(g.import_texture("fog-import-" + std::to_string(i), {}, 1000 + i));
      tex_resource[i] = resources++;
    }
    buf.push_back(g.import_buffer("fog-import-buf", {}, 2000));
    buf_resource[0] = resources++;
    const std::uint32_t passes = 6 + rng.next(20);
    for (std::uint32_t p = 0; p < passes; ++p) {
      uses.emplace_back();
      (void)g.add_pass<NoData>(
          "fog-pass-" + std::to_string(p),
          [&](PassBuilder& b, NoData&) {
            std::set<std::uint32_t> touched;  // one access per resource per pass
            for (std::uint32_t k = rng.next(3); k > 0; --k) {
              const std::uint32_t i = rng.next(static_cast<std::uint32_t>(tex.size()));
              if (!touched.insert(tex_resource[i]).second) continue;
              if (rng.next(2) == 0) {
                const TextureUsage u = kTexRead[rng.next(4)];
                b.read(tex[i], u);
                uses.back().push_back({true, tex_resource[i], static_cast<std::uint32_t>(u), false});
              } else {
                const TextureUsage u = kTexWrite[rng.next(4)];
                tex[i] = b.write(tex[i], u);
                uses.back().push_back({true, tex_resource[i], static_cast<std::uint32_t>(u), true});
              }
            }
            if (rng.next(2) == 0) {
              const TextureUsage u = kTexWrite[rng.next(3)];  // no read-modify-write of a fresh texture
              const auto slot = static_cast<std::uint32_t>(tex.size());
              tex.push_back(b.write(b.create_texture("fog-t-" + std::to_string(slot), {}), u));
              tex_resource[slot] = resources++;
              uses.back().push_back({true, tex_resource[slot], static_cast<std::uint32_t>(u), true});
            }
            const std::uint32_t i = rng.next(static_cast<std::uint32_t>(buf.size()));
            if (rng.next(2) == 0) {
              const BufferUsage u = kBufRead[rng.next(4)];
              b.read(buf[i], u);
              uses.back().push_back({false, buf_resource[i], static_cast<std::uint32_t>(u), false});
            } else if (rng.next(2) == 0) {
              const BufferUsage u = kBufWrite[rng.next(2)];
              buf[i] = b.write(buf[i], u);
              uses.back().push_back({false, buf_resource[i], static_cast<std::uint32_t>(u), true});
            } else {
              const BufferUsage u = kBufWrite[rng.next(2)];
              const auto slot = static_cast<std::uint32_t>(buf.size());
              buf.push_back(b.write(b.create_buffer("fog-b-" + std::to_string(slot), {}), u));
              buf_resource[slot] = resources++;
              uses.back().push_back({false, buf_resource[slot], static_cast<std::uint32_t>(u), true});
            }
            if (rng.next(3) == 0) b.side_effect();
          },
          kNoop);
    }
    REQUIRE(g.compile().ok());
    INFO("seed " << seed);
    StoreReplay replay;
    const auto order = g.execution_order();
    REQUIRE(!order.empty());
    for (std::size_t pos = 0; pos < order.size(); ++pos) {
      const std::uint32_t p = order[pos];
      const PassBarriers pb = g.pass(p).barriers;
      // (b) minimality: every bit is hidden from some access of this pass before the barrier.
      std::uint32_t needed = 0;
      for (const Use& u : uses[p]) {
        const std::uint64_t id = g.resource(u.resource).backend_id;
        const BarrierFlags kind = u.texture ? barrier_flags_for(static_cast<TextureUsage>(u.usage))
                                            : barrier_flags_for(static_cast<BufferUsage>(u.usage));
        needed |= replay.hidden(u.texture, id, kind);
      }
      CHECK(static_cast<std::uint32_t>(pb.before) == needed);
      replay.barrier(pb.before);
      barriers_seen += pb.before != BarrierFlags::none ? 1 : 0;
      // (a) every access sees every store before it.
      for (const Use& u : uses[p]) {
        const std::uint64_t id = g.resource(u.resource).backend_id;
        const BarrierFlags kind = u.texture ? barrier_flags_for(static_cast<TextureUsage>(u.usage))
                                            : barrier_flags_for(static_cast<BufferUsage>(u.usage));
        CHECK(replay.hidden(u.texture, id, kind) == 0);
      }
      for (const Use& u : uses[p]) {
        const bool stores = u.write && (u.usage & static_cast<std::uint32_t>(TextureUsage::storage_write)) != 0;
        if (stores) replay.store(u.texture, g.resource(u.resource).backend_id);
      }
      if (pos + 1 < order.size()) CHECK(pb.after == BarrierFlags::none);
      replay.barrier(pb.after);
    }
    // (c) The frame ends with nothing a next frame's use of the same kinds could miss. The
    // replay marks every kind unsynced; transients are limited to their usage set, so clear
    // those bits the graph may leave out before checking.
    for (std::uint32_t r = 0; r < g.resource_count(); ++r) {
      const ResourceInfo info = g.resource(r);
      if (!info.used || info.origin != ResourceOrigin::kTransient) continue;
      const bool texture = info.kind == ResourceKind::kTexture;
      const BarrierFlags possible = texture ? barrier_flags_for(info.texture_usage) : barrier_flags_for(info.buffer_usage);
      if (replay.hidden(texture, info.backend_id, possible) != 0) FAIL_CHECK("resource " << info.name << " ends unsynced");
    }
    // Imports: every access kind of their resource kind.
    for (std::uint32_t r = 0; r < g.resource_count(); ++r) {
      const ResourceInfo info = g.resource(r);
      if (!info.used || info.origin == ResourceOrigin::kTransient) continue;
      const bool texture = info.kind == ResourceKind::kTexture;
      const BarrierFlags possible =
          texture ? barrier_flags_for(kAllTextureUsages) : barrier_flags_for(kAllBufferUsages);
      CHECK(replay.hidden(texture, info.backend_id, possible) == 0);
    }
  }
  CHECK(barriers_seen > 200);  // the property was exercised
}

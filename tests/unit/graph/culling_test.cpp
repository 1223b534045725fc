// Pass culling: exactly the passes from which a side effect is reachable run; checked by hand and by brute force.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "graph_test_support.hpp"

using namespace brume::graph;
using brume::graph::test::NoData;
using brume::graph::test::RecordingAllocator;
using brume::graph::test::TestRng;

namespace {
struct Out {
  TextureHandle t;
};
}  // namespace

TEST_CASE("graph culling: unread outputs are culled transitively, side effects and imports keep passes", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  std::vector<std::string> ran;
  auto log = [&ran](const auto&, const PassResources& r, ExecuteContext&) { ran.emplace_back(r.pass_name()); };
  const TextureHandle backbuffer = g.import_texture("core-backbuffer", {}, 99);
  const Out& a = g.add_pass<Out>(
      "test-a", [](PassBuilder& b, Out& d) { d.t = b.write(b.create_texture("test-a-out", {}), TextureUsage::color_target); }, log);
  const Out& bb = g.add_pass<Out>(
      "test-b", [&](PassBuilder& b, Out& d) { b.read(a.t, TextureUsage::sampled); d.t = b.write(b.create_texture("test-b-out", {}), TextureUsage::color_target); }, log);
  (void)g.add_pass<Out>("test-c", [&](PassBuilder& b, Out& d) { b.read(bb.t, TextureUsage::sampled); d.t = b.write(backbuffer, TextureUsage::color_target); }, log);
  const Out& dd = g.add_pass<Out>(
      "test-d", [](PassBuilder& b, Out& d) { d.t = b.write(b.create_texture("test-d-out", {}), TextureUsage::color_target); }, log);
  (void)g.add_pass<Out>(
      "test-e", [&](PassBuilder& b, Out& d) { b.read(dd.t, TextureUsage::sampled); d.t = b.write(b.create_texture("test-e-out", {}), TextureUsage::color_target); }, log);
  (void)g.add_pass<NoData>(
      "test-f",
      [&](PassBuilder& b, NoData&) {
        b.read(a.t, TextureUsage::sampled);
        b.side_effect();
      },
      log);
  (void)g.add_pass<NoData>("test-g", [&](PassBuilder& b, NoData&) { b.read(a.t, TextureUsage::sampled); }, log);  // no output at all
  REQUIRE(g.compile().ok());
  g.execute();
  // test-c writes an import and test-f has a side effect; a feeds both, b feeds c. d and e
  // only feed each other, g has nothing to feed.
  CHECK(ran == std::vector<std::string>{"test-a", "test-b", "test-c", "test-f"});
  CHECK(g.pass(3).culled);
  CHECK(g.pass(4).culled);
  CHECK(g.pass(6).culled);
  CHECK(g.pass(2).side_effect);  // implied by writing the import
  CHECK_FALSE(g.resource(dd.t).used);  // only culled passes touched it: no memory
  CHECK(g.resource(dd.t).backend_id == 0);
}

TEST_CASE("graph culling: matches reverse reachability from side effects on random graphs", "[null]") {
  // Brute-force oracle: a pass must run iff some side-effect pass is reachable from it along
  // "my output version is read by" edges. The test builds that relation itself from what it
  // declared and compares the executed set for 200 random graphs.
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    TestRng rng(seed);
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    const std::uint32_t n = 5 + rng.next(25);
    struct Version {
      TextureHandle h;
      std::uint32_t producer;
    };
    std::vector<Version> latest;                    // the readable version of each resource
    std::vector<std::vector<std::uint32_t>> feeds(n);  // feeds[p]: passes reading p's outputs
    std::vector<bool> effect(n, false);
    std::vector<std::uint32_t> ran;
    for (std::uint32_t p = 0; p < n; ++p) {
      effect[p] = rng.next(6) == 0;
      const std::string name = "test-pass-" + std::to_string(p);
      (void)g.add_pass<NoData>(
          name,
          [&](PassBuilder& b, NoData&) {
            const std::uint32_t reads = latest.empty() ? 0 : rng.next(3);
            for (std::uint32_t k = 0; k < reads; ++k) {
              const Version& v = latest[rng.next(static_cast<std::uint32_t>(latest.size()))];
              b.read(v.h, TextureUsage::sampled);
              feeds[v.producer].push_back(p);
            }
            const std::uint32_t writes = rng.next(3);
            for (std::uint32_t k = 0; k < writes; ++k) {
              const TextureHandle t = b.write(b.create_texture(name + "-out-" + std::to_string(k), {}), TextureUsage::color_target);
              latest.push_back(Version{t, p});
            }
            if (effect[p]) b.side_effect();
          },
          [&ran, p](const NoData&, const PassResources&, ExecuteContext&) { ran.push_back(p); });
    }
    REQUIRE(g.compile().ok());
    g.execute();
    std::vector<bool> alive = effect;
    for (std::uint32_t p = n; p-- > 0;)  // readers come later, so one backward sweep closes the relation
      for (std::uint32_t q : feeds[p]) alive[p] = alive[p] || alive[q];
    std::vector<std::uint32_t> expected;
    for (std::uint32_t p = 0; p < n; ++p)
      if (alive[p]) expected.push_back(p);
    INFO("seed " << seed);
    CHECK(ran == expected);
  }
}

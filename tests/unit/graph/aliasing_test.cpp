// Transient aliasing and pooling: shared backend resources never have overlapping lifetimes; reuse across frames.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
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

TextureDesc desc_of(std::uint32_t k) {
  TextureDesc d;
  d.width = 64u << (k % 2);
  d.height = 32;
  d.format = k < 2 ? TextureFormat::kRGBA16F : TextureFormat::kR32F;
  return d;
}

// What the passes observed while executing: for each virtual resource (by name) the backend id
// it was given and the execution positions of the passes that used it.
struct Observed {
  std::uint64_t id = 0;
  std::uint32_t first = ~0u;
  std::uint32_t last = 0;
  bool is_texture = true;
  TextureDesc texture;
  BufferDesc buffer;
};

struct Declared {
  std::vector<TextureHandle> textures;
  std::vector<std::string> texture_names;
  std::vector<BufferHandle> buffers;
  std::vector<std::string> buffer_names;
};

// A random graph of `n` passes over textures (descs from a set of `descs`) and buffers.
// Every pass records, in execute, which backend ids it got for every resource it declared.
void build_random(FrameGraph& g, TestRng& rng, std::uint32_t n, std::uint32_t descs, std::map<std::string, Observed>& seen) {
  struct LatestT {
    TextureHandle h;
    std::string name;
  };
  struct LatestB {
    BufferHandle h;
    std::string name;
  };
  std::vector<LatestT> tex;
  std::vector<LatestB> buf;
  for (std::uint32_t p = 0; p < n; ++p) {
    const std::string pass = "test-pass-" + std::to_string(p);
    const Declared& d = g.add_pass<Declared>(
        pass,
        [&](PassBuilder& b, Declared& out) {
          for (std::uint32_t k = tex.empty() ? 0 : rng.next(3); k > 0; --k) {
            const std::size_t i = rng.next(static_cast<std::uint32_t>(tex.size()));
            out.textures.push_back(b.read(tex[i].h));
            out.texture_names.push_back(tex[i].name);
            if (rng.next(3) == 0) {  // read-modify-write: the next version replaces the readable one
              tex[i].h = b.write(tex[i].h);
              out.textures.push_back(tex[i].h);
              out.texture_names.push_back(tex[i].name);
            }
          }
          for (std::uint32_t k = rng.next(3); k > 0; --k) {
            const std::string name = pass + "-tex-" + std::to_string(k);
            const TextureHandle t = b.write(b.create_texture(name, desc_of(rng.next(descs))));
            tex.push_back(LatestT{t, name});
            out.textures.push_back(t);
            out.texture_names.push_back(name);
          }
          if (!buf.empty() && rng.next(2) == 0) {
            const std::size_t i = rng.next(static_cast<std::uint32_t>(buf.size()));
            out.buffers.push_back(b.read(buf[i].h));
            out.buffer_names.push_back(buf[i].name);
          }
          if (rng.next(3) == 0) {
            const std::string name = pass + "-buf";
            BufferDesc bd;
            bd.size = 256u * (1 + rng.next(4));
            const BufferHandle h = b.write(b.create_buffer(name, bd));
            buf.push_back(LatestB{h, name});
            out.buffers.push_back(h);
            out.buffer_names.push_back(name);
          }
          if (rng.next(4) == 0) b.side_effect();
        },
        [&seen](const Declared& data, const PassResources& r, ExecuteContext& ctx) {
          for (std::size_t i = 0; i < data.textures.size(); ++i) {
            Observed& o = seen[data.texture_names[i]];
            o.id = r.texture(data.textures[i]);
            o.texture = r.desc(data.textures[i]);
            o.first = std::min(o.first, ctx.position());
            o.last = std::max(o.last, ctx.position());
          }
          for (std::size_t i = 0; i < data.buffers.size(); ++i) {
            Observed& o = seen[data.buffer_names[i]];
            o.id = r.buffer(data.buffers[i]);
            o.is_texture = false;
            o.buffer = r.desc(data.buffers[i]);
            o.first = std::min(o.first, ctx.position());
            o.last = std::max(o.last, ctx.position());
          }
        });
    (void)d;
  }
}

}  // namespace

TEST_CASE("graph aliasing: a chain of same-desc textures needs exactly two physical textures", "[null]") {
  // t0 lives over passes [0,1], t1 over [1,2], t2 over [2,3], ...: at most two are live at
  // once, and an interval graph needs exactly as many colours as its largest clique.
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  TextureHandle prev = g.add_pass<Out>("test-0", [](PassBuilder& b, Out& d) { d.t = b.write(b.create_texture("test-t-0", {})); },
                                       [](const Out&, const PassResources&, ExecuteContext&) {}).t;
  std::vector<TextureHandle> all{prev};
  for (int i = 1; i < 8; ++i) {
    prev = g.add_pass<Out>(
                "test-" + std::to_string(i),
                [&](PassBuilder& b, Out& d) {
                  b.read(prev);
                  d.t = b.write(b.create_texture("test-t-" + std::to_string(i), {}));
                  if (i == 7) b.side_effect();
                },
                [](const Out&, const PassResources&, ExecuteContext&) {})
               .t;
    all.push_back(prev);
  }
  REQUIRE(g.compile().ok());
  CHECK(alloc.creations == 2);
  for (std::size_t i = 0; i + 1 < all.size(); ++i) CHECK(g.resource(all[i]).backend_id != g.resource(all[i + 1]).backend_id);
  for (std::size_t i = 0; i + 2 < all.size(); ++i) CHECK(g.resource(all[i]).backend_id == g.resource(all[i + 2]).backend_id);
}

TEST_CASE("graph aliasing: no two resources sharing a backend id overlap in time (brute force, random graphs)", "[null]") {
  // For every pair of virtual resources that the executing passes saw under one backend id,
  // the intervals of execution positions where passes used them must be disjoint, and the
  // backend resource must fit both (same texture desc; buffer at least as large). The
  // intervals come from what passes observed while running, not from the graph's own tables.
  std::size_t shared_pairs = 0;
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    TestRng rng(seed);
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    std::map<std::string, Observed> seen;
    build_random(g, rng, 10 + rng.next(30), 4, seen);
    REQUIRE(g.compile().ok());
    g.execute();
    std::vector<const Observed*> list;
    for (const auto& [name, o] : seen) list.push_back(&o);
    INFO("seed " << seed);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Observed& a = *list[i];
      const RecordingAllocator::Created& made = alloc.created.at(a.id);
      REQUIRE(made.alive);
      if (a.is_texture) {
        CHECK(made.texture == a.texture);
      } else {
        CHECK(made.buffer.size >= a.buffer.size);
        CHECK(made.buffer.usage == a.buffer.usage);
      }
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        const Observed& b = *list[j];
        if (a.id != b.id || a.is_texture != b.is_texture) continue;
        ++shared_pairs;
        const bool disjoint = a.last < b.first || b.last < a.first;
        CHECK(disjoint);
      }
    }
  }
  // The property must have been exercised, not vacuously true.
  CHECK(shared_pairs > 500);
}

TEST_CASE("graph aliasing: one desc uses as many textures as the most simultaneously live ones", "[null]") {
  // Greedy assignment in order of first use is optimal for interval graphs, so the number of
  // distinct backend textures equals the maximum number of virtual textures live at one
  // position, counted here from the observed intervals.
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    TestRng rng(seed);
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    std::map<std::string, Observed> seen;
    build_random(g, rng, 10 + rng.next(30), 1, seen);  // a single texture desc
    REQUIRE(g.compile().ok());
    g.execute();
    std::map<std::uint64_t, int> ids;
    std::uint32_t positions = 0;
    for (const auto& [name, o] : seen) {
      if (!o.is_texture) continue;
      ids[o.id] = 1;
      positions = std::max(positions, o.last + 1);
    }
    std::size_t max_live = 0;
    for (std::uint32_t p = 0; p < positions; ++p) {
      std::size_t live = 0;
      for (const auto& [name, o] : seen) live += o.is_texture && o.first <= p && p <= o.last ? 1 : 0;
      max_live = std::max(max_live, live);
    }
    INFO("seed " << seed);
    CHECK(ids.size() == max_live);
  }
}

TEST_CASE("graph pool: a repeated frame creates nothing; idle resources are destroyed; the graph frees all", "[null]") {
  RecordingAllocator alloc;
  {
    FrameGraph g(alloc);
    std::size_t first_frame = 0;
    for (int frame = 0; frame < 4; ++frame) {
      g.reset();
      TestRng rng(42);  // the same graph every frame
      std::map<std::string, Observed> seen;
      build_random(g, rng, 30, 4, seen);
      REQUIRE(g.compile().ok());
      std::vector<std::uint64_t> ids;
      for (std::uint32_t r = 0; r < g.resource_count(); ++r) ids.push_back(g.resource(r).backend_id);
      REQUIRE(g.compile().ok());  // compiling twice acquires nothing more and assigns the same ids
      for (std::uint32_t r = 0; r < g.resource_count(); ++r) CHECK(g.resource(r).backend_id == ids[r]);
      g.execute();
      if (frame == 0) first_frame = alloc.creations;
      CHECK(alloc.creations == first_frame);
    }
    CHECK(first_frame > 0);
    CHECK(g.pooled_resource_count() == first_frame);
    // Frames with no passes: after kPoolIdleFrames idle frames everything pooled is destroyed.
    for (std::uint32_t frame = 0; frame < FrameGraph::kPoolIdleFrames; ++frame) {
      g.reset();
      REQUIRE(g.compile().ok());
      g.execute();
      CHECK(alloc.live() == first_frame);
    }
    g.reset();
    CHECK(alloc.live() == 0);
    // Fill the pool again, then let the destructor free it.
    TestRng rng(42);
    std::map<std::string, Observed> seen;
    build_random(g, rng, 30, 4, seen);
    REQUIRE(g.compile().ok());
    CHECK(alloc.live() > 0);
  }
  CHECK(alloc.live() == 0);
  CHECK(alloc.bad_destroys == 0);
}

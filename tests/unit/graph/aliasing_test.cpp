// Transient aliasing and pooling: shared backend resources never have overlapping lifetimes; reuse across frames.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <set>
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
// it was given, the execution positions of the passes that used it and the union of the
// usages those passes declared.
struct Observed {
  std::uint64_t id = 0;
  std::uint32_t first = ~0u;
  std::uint32_t last = 0;
  bool is_texture = true;
  TextureDesc texture;
  BufferDesc buffer;
  std::uint32_t usage = 0;
};

struct Declared {
  std::vector<TextureHandle> textures;
  std::vector<std::string> texture_names;
  std::vector<TextureUsage> texture_usages;
  std::vector<BufferHandle> buffers;
  std::vector<std::string> buffer_names;
  std::vector<BufferUsage> buffer_usages;
};

template <class T, std::size_t N>
T pick(TestRng& rng, const std::array<T, N>& from) {
  return from[rng.next(static_cast<std::uint32_t>(N))];
}

constexpr std::array<TextureUsage, 3> kTextureReads = {TextureUsage::sampled, TextureUsage::storage_read,
                                                       TextureUsage::copy_src};
constexpr std::array<TextureUsage, 3> kTextureCreates = {TextureUsage::color_target, TextureUsage::storage_write,
                                                         TextureUsage::copy_dst};
constexpr std::array<TextureUsage, 3> kTextureRewrites = {
    TextureUsage::color_target, TextureUsage::storage_write, TextureUsage::storage_read | TextureUsage::storage_write};
constexpr std::array<BufferUsage, 3> kBufferReads = {BufferUsage::uniform, BufferUsage::storage_read,
                                                     BufferUsage::vertex};
constexpr std::array<BufferUsage, 2> kBufferWrites = {BufferUsage::storage_write, BufferUsage::copy_dst};

// A random graph of `n` passes over textures (descs from a set of `descs`) and buffers, with
// usages drawn from small sets (`usages` = false: sampled reads and color-target writes only).
// Every pass records, in execute, which backend ids it got for every resource it declared.
void build_random(FrameGraph& g, TestRng& rng, std::uint32_t n, std::uint32_t descs, std::map<std::string, Observed>& seen,
                  bool usages = true) {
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
  const auto tex_usage = [&](const auto& from, TextureUsage fixed) { return usages ? pick(rng, from) : fixed; };
  for (std::uint32_t p = 0; p < n; ++p) {
    const std::string pass = "test-pass-" + std::to_string(p);
    const Declared& d = g.add_pass<Declared>(
        pass,
        [&](PassBuilder& b, Declared& out) {
          auto add_texture = [&](TextureHandle h, const std::string& name, TextureUsage u) {
            out.textures.push_back(h);
            out.texture_names.push_back(name);
            out.texture_usages.push_back(u);
          };
          for (std::uint32_t k = tex.empty() ? 0 : rng.next(3); k > 0; --k) {
            const std::size_t i = rng.next(static_cast<std::uint32_t>(tex.size()));
            const TextureUsage u = tex_usage(kTextureReads, TextureUsage::sampled);
            add_texture(b.read(tex[i].h, u), tex[i].name, u);
            if (rng.next(3) == 0) {  // read-modify-write: the next version replaces the readable one
              const TextureUsage w = tex_usage(kTextureRewrites, TextureUsage::color_target);
              tex[i].h = b.write(tex[i].h, w);
              add_texture(tex[i].h, tex[i].name, w);
            }
          }
          for (std::uint32_t k = rng.next(3); k > 0; --k) {
            const std::string name = pass + "-tex-" + std::to_string(k);
            const TextureUsage w = tex_usage(kTextureCreates, TextureUsage::color_target);
            const TextureHandle t = b.write(b.create_texture(name, desc_of(rng.next(descs))), w);
            tex.push_back(LatestT{t, name});
            add_texture(t, name, w);
          }
          if (!buf.empty() && rng.next(2) == 0) {
            const std::size_t i = rng.next(static_cast<std::uint32_t>(buf.size()));
            const BufferUsage u = usages ? pick(rng, kBufferReads) : BufferUsage::storage_read;
            out.buffers.push_back(b.read(buf[i].h, u));
            out.buffer_names.push_back(buf[i].name);
            out.buffer_usages.push_back(u);
          }
          if (rng.next(3) == 0) {
            const std::string name = pass + "-buf";
            BufferDesc bd;
            bd.size = 256u * (1 + rng.next(4));
            const BufferUsage w = usages ? pick(rng, kBufferWrites) : BufferUsage::storage_write;
            const BufferHandle h = b.write(b.create_buffer(name, bd), w);
            buf.push_back(LatestB{h, name});
            out.buffers.push_back(h);
            out.buffer_names.push_back(name);
            out.buffer_usages.push_back(w);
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
            o.usage |= static_cast<std::uint32_t>(data.texture_usages[i]);
          }
          for (std::size_t i = 0; i < data.buffers.size(); ++i) {
            Observed& o = seen[data.buffer_names[i]];
            o.id = r.buffer(data.buffers[i]);
            o.is_texture = false;
            o.buffer = r.desc(data.buffers[i]);
            o.first = std::min(o.first, ctx.position());
            o.last = std::max(o.last, ctx.position());
            o.usage |= static_cast<std::uint32_t>(data.buffer_usages[i]);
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
  TextureHandle prev =
      g.add_pass<Out>(
           "test-0", [](PassBuilder& b, Out& d) { d.t = b.write(b.create_texture("test-t-0", {}), TextureUsage::color_target); },
           [](const Out&, const PassResources&, ExecuteContext&) {})
          .t;
  std::vector<TextureHandle> all{prev};
  for (int i = 1; i < 8; ++i) {
    prev = g.add_pass<Out>(
                "test-" + std::to_string(i),
                [&](PassBuilder& b, Out& d) {
                  b.read(prev, TextureUsage::sampled);
                  d.t = b.write(b.create_texture("test-t-" + std::to_string(i), {}), TextureUsage::color_target);
                },
                [](const Out&, const PassResources&, ExecuteContext&) {})
               .t;
    all.push_back(prev);
  }
  // The last texture is sampled too, so all eight have one usage set and may share.
  (void)g.add_pass<NoData>(
      "test-end",
      [&](PassBuilder& b, NoData&) {
        b.read(prev, TextureUsage::sampled);
        b.side_effect();
      },
      [](const NoData&, const PassResources&, ExecuteContext&) {});
  REQUIRE(g.compile().ok());
  CHECK(alloc.creations == 2);
  for (std::size_t i = 0; i + 1 < all.size(); ++i) CHECK(g.resource(all[i]).backend_id != g.resource(all[i + 1]).backend_id);
  for (std::size_t i = 0; i + 2 < all.size(); ++i) CHECK(g.resource(all[i]).backend_id == g.resource(all[i + 2]).backend_id);
}

TEST_CASE("graph aliasing: no two resources sharing a backend id overlap in time (brute force, random graphs)", "[null]") {
  // For every pair of virtual resources that the executing passes saw under one backend id,
  // the intervals of execution positions where passes used them must be disjoint, and the
  // backend resource must fit both (same texture desc; buffer at least as large) and have been
  // created with exactly the union of the usages the executed passes declared. Intervals and
  // usages come from what passes observed while running, not from the graph's own tables.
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
        CHECK(static_cast<std::uint32_t>(made.texture_usage) == a.usage);
      } else {
        CHECK(made.buffer.size >= a.buffer.size);
        CHECK(static_cast<std::uint32_t>(made.buffer_usage) == a.usage);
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

TEST_CASE("graph aliasing: one desc and usage set uses as many textures as the most simultaneously live ones", "[null]") {
  // Greedy assignment in order of first use is optimal for interval graphs, so the number of
  // distinct backend textures equals the maximum number of virtual textures live at one
  // position, counted here from the observed intervals. With random usages the same holds for
  // each usage set on its own (only equal sets share).
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    TestRng rng(seed);
    RecordingAllocator alloc;
    FrameGraph g(alloc);
    std::map<std::string, Observed> seen;
    build_random(g, rng, 10 + rng.next(30), 1, seen, seed % 2 == 0);  // a single texture desc
    REQUIRE(g.compile().ok());
    g.execute();
    std::map<std::uint32_t, std::set<std::uint64_t>> ids;  // by usage set
    std::uint32_t positions = 0;
    for (const auto& [name, o] : seen) {
      if (!o.is_texture) continue;
      ids[o.usage].insert(o.id);
      positions = std::max(positions, o.last + 1);
    }
    INFO("seed " << seed);
    for (const auto& [usage, distinct] : ids) {
      std::size_t max_live = 0;
      for (std::uint32_t p = 0; p < positions; ++p) {
        std::size_t live = 0;
        for (const auto& [name, o] : seen) live += o.is_texture && o.usage == usage && o.first <= p && p <= o.last ? 1 : 0;
        max_live = std::max(max_live, live);
      }
      INFO("usage " << to_string(static_cast<TextureUsage>(usage)));
      CHECK(distinct.size() == max_live);
    }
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

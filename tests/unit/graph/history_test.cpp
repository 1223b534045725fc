// History textures: ping-pong of two backend textures across frames; `previous` holds exactly last frame's output.
#include <catch2/catch.hpp>

#include <map>
#include <vector>

#include "graph_test_support.hpp"

using namespace brume::graph;
using brume::graph::test::RecordingAllocator;

namespace {

constexpr TextureUsage kTaaUsage = TextureUsage::sampled | TextureUsage::color_target;

struct Taa {
  TextureHandle previous;
  TextureHandle current;
  bool valid = false;
};

// Each frame: a resolve pass writes the frame number into `current` (host cells keyed by
// backend id) and reads what `previous` holds. Returns the value read (-1 when invalid).
struct TaaFrame {
  std::uint64_t current_id = 0;
  double read = -1.0;
  bool valid = false;
};

TaaFrame run_taa_frame(FrameGraph& g, std::map<std::uint64_t, double>& cells, const TextureDesc& desc) {
  TaaFrame out;
  const HistoryTexture h = g.history_texture("taa-history", desc, kTaaUsage);
  const Taa& d = g.add_pass<Taa>(
      "taa-resolve",
      [&](PassBuilder& b, Taa& t) {
        t.valid = h.previous_valid;
        if (h.previous_valid) t.previous = b.read(h.previous, TextureUsage::sampled);
        t.current = b.write(h.current, TextureUsage::color_target);
      },
      [&cells, &out](const Taa& t, const PassResources& r, ExecuteContext& ctx) {
        if (t.valid) out.read = cells[r.texture(t.previous)];
        out.current_id = r.texture(t.current);
        cells[out.current_id] = static_cast<double>(ctx.frame());
      });
  (void)d;
  REQUIRE(g.compile().ok());
  out.valid = h.previous_valid;
  g.execute();
  g.reset();
  return out;
}

}  // namespace

TEST_CASE("graph history: previous holds last frame's output and the two textures alternate", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  std::map<std::uint64_t, double> cells;
  TextureDesc desc;
  desc.width = 32;
  desc.height = 32;
  desc.format = TextureFormat::kRGBA16F;
  std::vector<TaaFrame> frames;
  for (int f = 0; f < 6; ++f) frames.push_back(run_taa_frame(g, cells, desc));
  CHECK_FALSE(frames[0].valid);  // nothing was written before the first frame
  for (std::size_t f = 1; f < frames.size(); ++f) {
    INFO("frame " << f);
    CHECK(frames[f].valid);
    CHECK(frames[f].read == static_cast<double>(f - 1));  // exactly one frame old
    CHECK(frames[f].current_id != frames[f - 1].current_id);  // ping-pong, not in place
    if (f >= 2) CHECK(frames[f].current_id == frames[f - 2].current_id);  // only two textures
  }
  CHECK(alloc.creations == 2);
}

TEST_CASE("graph history: a resize, a skipped frame or a culled writer invalidates previous", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  std::map<std::uint64_t, double> cells;
  TextureDesc small;
  small.width = 16;
  TextureDesc big;
  big.width = 32;
  (void)run_taa_frame(g, cells, small);
  CHECK(run_taa_frame(g, cells, small).valid);
  const std::size_t before = alloc.creations;
  const TaaFrame resized = run_taa_frame(g, cells, big);
  CHECK_FALSE(resized.valid);
  CHECK(alloc.creations == before + 2);
  CHECK(alloc.live() == 2);  // the small pair was destroyed
  CHECK(run_taa_frame(g, cells, big).valid);

  // A frame without the history: its contents would be two frames old.
  REQUIRE(g.compile().ok());
  g.execute();
  g.reset();
  CHECK_FALSE(run_taa_frame(g, cells, big).valid);

  // Registered but nobody writes `current`: next frame's previous is garbage.
  (void)g.history_texture("taa-history", big, kTaaUsage);
  REQUIRE(g.compile().ok());
  g.execute();
  g.reset();
  CHECK_FALSE(run_taa_frame(g, cells, big).valid);
}

TEST_CASE("graph history: reading current before writing it is kReadBeforeWrite; unused history is freed", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  const HistoryTexture h = g.history_texture("taa-history", {}, kTaaUsage);
  (void)g.add_pass<Taa>(
      "taa-resolve", [&](PassBuilder& b, Taa& t) { t.current = b.read(h.current, TextureUsage::sampled); b.side_effect(); },
      [](const Taa&, const PassResources&, ExecuteContext&) {});
  const brume::Status st = g.compile();
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().code == code(GraphErrc::kReadBeforeWrite));
  g.reset();
  CHECK(alloc.live() == 2);
  for (std::uint32_t f = 0; f < FrameGraph::kPoolIdleFrames; ++f) g.reset();
  CHECK(alloc.live() == 0);
  CHECK(alloc.bad_destroys == 0);
}

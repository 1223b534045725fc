// Blackboard: typed entries keyed by type and name; a missing or duplicate entry is an error with a stable code.
#include <catch2/catch.hpp>

#include "graph_test_support.hpp"

using namespace brume::graph;
using brume::graph::test::RecordingAllocator;

namespace {
struct SceneDepth {
  static constexpr std::string_view kBlackboardName = "scene-depth";
  TextureHandle depth;
};
struct ShadowMap {
  static constexpr std::string_view kBlackboardName = "shadow-map";
  TextureHandle map;
  float bias = 0.0f;
};
struct FakeDepth {  // another type claiming scene-depth's name
  static constexpr std::string_view kBlackboardName = "scene-depth";
  int x = 0;
};
}  // namespace

TEST_CASE("graph blackboard: typed get returns what was added, per type", "[null]") {
  Blackboard bb;
  REQUIRE(bb.add(SceneDepth{TextureHandle{3, 1, 7}}).ok());
  REQUIRE(bb.add(ShadowMap{TextureHandle{9, 0, 7}, 0.25f}).ok());
  const brume::Result<SceneDepth> depth = bb.get<SceneDepth>();
  REQUIRE(depth.ok());
  CHECK(depth->depth == TextureHandle{3, 1, 7});
  const brume::Result<ShadowMap> shadow = bb.get<ShadowMap>();
  REQUIRE(shadow.ok());
  CHECK(shadow->map == TextureHandle{9, 0, 7});
  CHECK(shadow->bias == 0.25f);
  REQUIRE(bb.replace(SceneDepth{TextureHandle{4, 2, 7}}).ok());
  CHECK(bb.find<SceneDepth>()->depth == TextureHandle{4, 2, 7});
  CHECK(bb.size() == 2);
}

TEST_CASE("graph blackboard: a missing entry is kBlackboardMissing naming it", "[null]") {
  Blackboard bb;
  CHECK(bb.find<ShadowMap>() == nullptr);
  CHECK_FALSE(bb.contains<ShadowMap>());
  const brume::Result<ShadowMap> r = bb.get<ShadowMap>();
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().code == code(GraphErrc::kBlackboardMissing));
  CHECK(r.error().message.find("shadow-map") != std::string::npos);
  const brume::Status rep = bb.replace(ShadowMap{});
  REQUIRE_FALSE(rep.ok());
  CHECK(rep.error().code == code(GraphErrc::kBlackboardMissing));
}

TEST_CASE("graph blackboard: adding a type twice, or a second type with the same name, is kBlackboardDuplicate", "[null]") {
  Blackboard bb;
  REQUIRE(bb.add(SceneDepth{}).ok());
  const brume::Status again = bb.add(SceneDepth{});
  REQUIRE_FALSE(again.ok());
  CHECK(again.error().code == code(GraphErrc::kBlackboardDuplicate));
  const brume::Status clash = bb.add(FakeDepth{});
  REQUIRE_FALSE(clash.ok());
  CHECK(clash.error().code == code(GraphErrc::kBlackboardDuplicate));
  CHECK(clash.error().message.find("two different types") != std::string::npos);
  CHECK(bb.size() == 1);  // neither failed add left anything behind
}

TEST_CASE("graph blackboard: the graph's blackboard is emptied by reset()", "[null]") {
  RecordingAllocator alloc;
  FrameGraph g(alloc);
  REQUIRE(g.blackboard().add(SceneDepth{}).ok());
  g.reset();
  CHECK(g.blackboard().size() == 0);
  CHECK(g.blackboard().get<SceneDepth>().error().code == code(GraphErrc::kBlackboardMissing));
}

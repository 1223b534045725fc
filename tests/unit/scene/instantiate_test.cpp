// instantiate(): one entity per node carrying exactly the node's components, parents linked,
// and an invalid scene leaves the registry empty (all or nothing).
#include <catch2/catch.hpp>

#include "brume/scene/camera_path_system.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/instantiate.hpp"
#include "brume/scene/mesh_renderer.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/scene_summary.hpp"

#include <nlohmann/json.hpp>

using namespace brume;
using namespace brume::scene;

TEST_CASE("instantiate creates the pavilion's entities and components", "[null][scene]") {
  const SceneData s = build_pavilion(1);
  ecs::Registry reg;
  const auto r = instantiate(s, reg);
  REQUIRE(r.ok());
  REQUIRE(r->nodes.size() == s.nodes.size());
  CHECK(r->media.size() == s.media.size());
  // The summary's entity count is what instantiate() made.
  CHECK(nlohmann::json::parse(scene_summary_json(s))["entities"] == r->nodes.size() + r->media.size());
  int meshes = 0, points = 0, cameras = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const ecs::Entity e = r->nodes[i];
    const Node& n = s.nodes[i];
    CHECK(reg.get<Transform>(e).translation_m == n.local.translation_m);
    const SceneNode& sn = reg.get<SceneNode>(e);
    CHECK(sn.source_node == static_cast<std::int32_t>(i));
    if (n.parent == kNone) CHECK_FALSE(sn.parent.valid());
    else CHECK(sn.parent == r->nodes[static_cast<std::size_t>(n.parent)]);
    CHECK(reg.has<MeshRenderer>(e) == (n.mesh != kNone));
    if (n.mesh != kNone) CHECK(reg.get<MeshRenderer>(e).mesh == static_cast<std::uint32_t>(n.mesh));
    meshes += reg.has<MeshRenderer>(e) ? 1 : 0;
    points += reg.has<PointLight>(e) ? 1 : 0;
    cameras += reg.has<Camera>(e) ? 1 : 0;
  }
  CHECK(points == 4);
  CHECK(cameras == 1);
  CHECK(meshes > 20);
  CHECK(reg.get<ParticipatingMedium>(r->media[0]).extinction_per_m == s.media[0].extinction_per_m);
}

TEST_CASE("an invalid scene creates no entity", "[null][scene]") {
  SceneData s = build_pavilion(1);
  s.media[0].g = 1.0f;
  ecs::Registry reg;
  const auto r = instantiate(s, reg);
  REQUIRE_FALSE(r.ok());
  CHECK(reg.create().index == 0);  // the first entity ever made: nothing was created before
}

TEST_CASE("drive_camera moves the camera entity along the path", "[null][scene]") {
  const SceneData s = build_pavilion(1);
  ecs::Registry reg;
  const auto r = instantiate(s, reg);
  REQUIRE(r.ok());
  ecs::Entity cam;
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].camera != kNone) cam = r->nodes[i];
  REQUIRE(cam.valid());
  CameraPathSampler sampler(pavilion_camera_path());
  CameraPathPlayer player(sampler, 1.0 / 60.0, false);
  for (int i = 0; i < 120; ++i) drive_camera(player, reg, cam);
  // After 2 s of walking in, the entity is where the path says it is at t = 2 s.
  CHECK(reg.get<Transform>(cam).translation_m == glm::vec3(sampler.sample(2.0).position_m));
}

TEST_CASE("instantiate puts each cloud's density grid on the cloud's entity, as the scene holds it", "[null][scene]") {
  const SceneData s = build_cloudscape(1);
  REQUIRE_FALSE(s.cloud_volumes.empty());
  ecs::Registry reg;
  const auto r = instantiate(s, reg);
  REQUIRE(r.ok());
  std::size_t clouds = 0;
  for (const ecs::Entity e : r->media) {
    if (!reg.has<CloudVolume>(e)) continue;
    ++clouds;
    const CloudVolume& c = reg.get<CloudVolume>(e);
    REQUIRE(reg.has<DensityGrid>(e));
    const DensityGrid& g = reg.get<DensityGrid>(e);
    const DensityGrid& src = s.grids[static_cast<std::size_t>(c.density_grid)];
    CHECK(g.values == src.values);
    CHECK(g.size[0] == src.size[0]);
  }
  CHECK(clouds == s.cloud_volumes.size());
}

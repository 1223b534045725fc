// extract_frame: the camera's matrices, lights and media copied out; bad components rejected at the boundary.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <numbers>

#include "brume/render/extract.hpp"
#include "brume/render/world_transform.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/instantiate.hpp"
#include "brume/scene/light_shadow.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/sky.hpp"
#include "brume/scene/spot_light.hpp"
#include "brume/scene/transform.hpp"

using namespace brume;

namespace {

struct World {
  ecs::Registry r;
  ecs::Entity camera, light;
  World() {
    camera = r.create();
    r.emplace<scene::Transform>(camera, scene::Transform{{0, 1, 5}, glm::quat(1, 0, 0, 0), glm::vec3(1)});
    r.emplace<scene::Camera>(camera);
    light = r.create();
    r.emplace<scene::Transform>(light, scene::Transform{{2, 3, -4}, glm::quat(1, 0, 0, 0), glm::vec3(1)});
    r.emplace<scene::PointLight>(light, scene::PointLight{glm::vec3(1, 2, 3), 0.0f, {}});
    REQUIRE(render::update_world_transforms(r).ok());
  }
};

}  // namespace

TEST_CASE("extract_frame projects a point straight ahead of the camera to the centre of the screen", "[null]") {
  World w;
  render::FrameView v;
  REQUIRE(render::extract_frame(w.r, {w.camera, 320, 180, 7, 1.5}, v).ok());
  CHECK(v.frame == 7);
  CHECK(v.camera.position_m == glm::vec3(0, 1, 5));
  // The camera looks down -Z (glTF): (0, 1, 0) is 5 m straight ahead.
  const glm::vec4 clip = v.camera.view_proj * glm::vec4(0, 1, 0, 1);
  CHECK(clip.x / clip.w == Approx(0.0f).margin(1e-6));
  CHECK(clip.y / clip.w == Approx(0.0f).margin(1e-6));
  CHECK(clip.z / clip.w > -1.0f);
  CHECK(clip.z / clip.w < 1.0f);
  // inv_view_proj undoes view_proj.
  const glm::vec4 back = v.camera.inv_view_proj * clip;
  CHECK(back.z / back.w == Approx(0.0f).margin(1e-4));
  REQUIRE(v.point_lights.size() == 1);
  CHECK(v.point_lights.position_m[0] == glm::vec3(2, 3, -4));
  CHECK(v.point_lights.intensity_w_per_sr[0] == glm::vec3(1, 2, 3));
  CHECK_FALSE(v.medium.present);
}

TEST_CASE("extract_frame rejects a NaN light intensity naming entity and component, and leaves the view empty", "[null]") {
  World w;
  w.r.get<scene::PointLight>(w.light).intensity_w_per_sr.y = std::numeric_limits<float>::quiet_NaN();
  render::FrameView v;
  auto s = render::extract_frame(w.r, {w.camera, 320, 180, 0, 0.0}, v);
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("PointLight") && Catch::Contains(std::to_string(w.light.index)));
  CHECK(v.point_lights.size() == 0);
}

TEST_CASE("extract_frame rejects g = 1 and a negative extinction in the medium", "[null]") {
  World w;
  const ecs::Entity fog = w.r.create();
  w.r.emplace<scene::ParticipatingMedium>(fog);
  render::FrameView v;
  w.r.get<scene::ParticipatingMedium>(fog).g = 1.0f;
  auto s = render::extract_frame(w.r, {w.camera, 64, 64, 0, 0.0}, v);
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("ParticipatingMedium") && Catch::Contains("g"));
  w.r.get<scene::ParticipatingMedium>(fog).g = 0.5f;
  w.r.get<scene::ParticipatingMedium>(fog).extinction_per_m = glm::vec3(0.1f, -0.1f, 0.1f);
  CHECK_FALSE(render::extract_frame(w.r, {w.camera, 64, 64, 0, 0.0}, v).ok());
  w.r.get<scene::ParticipatingMedium>(fog).extinction_per_m = glm::vec3(0.1f);
  REQUIRE(render::extract_frame(w.r, {w.camera, 64, 64, 0, 0.0}, v).ok());
  CHECK(v.medium.present);
}

TEST_CASE("extract_frame needs a camera with a world transform and a non-empty viewport", "[null]") {
  World w;
  render::FrameView v;
  CHECK_FALSE(render::extract_frame(w.r, {w.light, 64, 64, 0, 0.0}, v).ok());   // no Camera component
  CHECK_FALSE(render::extract_frame(w.r, {w.camera, 0, 64, 0, 0.0}, v).ok());  // empty viewport
}

namespace {

// A light entity at `pos` rotated by `rot` (a node's -Z is where spot and directional lights shine).
template <class Light>
ecs::Entity add_light(ecs::Registry& r, const Light& l, glm::vec3 pos, glm::quat rot, glm::vec3 scale = glm::vec3(1)) {
  const ecs::Entity e = r.create();
  r.emplace<scene::Transform>(e, scene::Transform{pos, rot, scale});
  r.emplace<Light>(e, l);
  return e;
}

}  // namespace

TEST_CASE("extract_frame copies spot, directional and point lights with world directions, cosines, ranges and shadows", "[null]") {
  World w;
  constexpr float kPi = std::numbers::pi_v<float>;
  // Rotations about +X by -90 degrees take local -Z to world -Y (straight down); a parent that
  // turns by +90 about +Y takes -Z to -X, and the child's own -90 about +X still points down.
  const glm::quat down = glm::angleAxis(-0.5f * kPi, glm::vec3(1, 0, 0));
  const ecs::Entity spot = add_light(w.r, scene::SpotLight{glm::vec3(4, 5, 6), 7.0f, 0.2f, 0.6f, {true, 512}},
                                     {1, 8, 2}, down, glm::vec3(3.0f, 0.5f, 2.0f));
  const ecs::Entity sun =
      add_light(w.r, scene::DirectionalLight{glm::vec3(900, 800, 700), 0.00465f, {true, 2048}}, {0, 0, 0},
                glm::angleAxis(0.5f * kPi, glm::vec3(0, 1, 0)));
  w.r.get<scene::PointLight>(w.light).range_m = 2.5f;
  w.r.get<scene::PointLight>(w.light).shadow = {true, 64};
  const ecs::Entity sky = w.r.create();
  w.r.emplace<scene::Sky>(sky, scene::Sky{{0.1f, 0.2f, 0.3f}, {0.4f, 0.5f, 0.6f}});
  REQUIRE(render::update_world_transforms(w.r).ok());
  render::FrameView v;
  REQUIRE(render::extract_frame(w.r, {w.camera, 64, 64, 0, 0.0}, v).ok());

  REQUIRE(v.point_lights.size() == 1);
  CHECK(v.point_lights.range_m[0] == 2.5f);
  CHECK(v.point_lights.shadow[0].enabled);
  CHECK(v.point_lights.shadow[0].resolution == 64);

  REQUIRE(v.spot_lights.size() == 1);
  CHECK(v.spot_lights.position_m[0] == glm::vec3(1, 8, 2));
  // Non-uniform scale stretches the axis but the direction stays unit length and straight down.
  CHECK(glm::length(v.spot_lights.direction[0]) == Approx(1.0f).epsilon(1e-6));
  CHECK(v.spot_lights.direction[0].y == Approx(-1.0f).epsilon(1e-6));
  CHECK(v.spot_lights.direction[0].x == Approx(0.0f).margin(1e-6));
  CHECK(v.spot_lights.direction[0].z == Approx(0.0f).margin(1e-6));
  CHECK(v.spot_lights.intensity_w_per_sr[0] == glm::vec3(4, 5, 6));
  CHECK(v.spot_lights.range_m[0] == 7.0f);
  CHECK(v.spot_lights.cos_inner[0] == Approx(std::cos(0.2f)));
  CHECK(v.spot_lights.cos_outer[0] == Approx(std::cos(0.6f)));
  CHECK(v.spot_lights.cos_inner[0] > v.spot_lights.cos_outer[0]);
  CHECK(v.spot_lights.shadow[0].enabled);
  CHECK(v.spot_lights.shadow[0].resolution == 512);

  REQUIRE(v.directional_lights.size() == 1);
  // +90 degrees about +Y takes -Z to -X.
  CHECK(v.directional_lights.direction[0].x == Approx(-1.0f).epsilon(1e-6));
  CHECK(v.directional_lights.direction[0].y == Approx(0.0f).margin(1e-6));
  CHECK(v.directional_lights.direction[0].z == Approx(0.0f).margin(1e-6));
  CHECK(v.directional_lights.irradiance_w_per_m2[0] == glm::vec3(900, 800, 700));
  CHECK(v.directional_lights.angular_radius_rad[0] == 0.00465f);
  CHECK(v.directional_lights.shadow[0].resolution == 2048);

  REQUIRE(v.sky.present);
  CHECK(v.sky.zenith_radiance_w_per_m2_sr == glm::vec3(0.1f, 0.2f, 0.3f));
  CHECK(v.sky.horizon_radiance_w_per_m2_sr == glm::vec3(0.4f, 0.5f, 0.6f));

  // A parented spot: the parent's turn and the child's own rotation compose.
  const ecs::Entity parent = w.r.create();
  w.r.emplace<scene::Transform>(parent, scene::Transform{{0, 0, 0}, glm::angleAxis(0.5f * kPi, glm::vec3(0, 1, 0)), glm::vec3(1)});
  w.r.emplace<scene::SceneNode>(spot, scene::SceneNode{parent, -1, "spot"});
  w.r.get<scene::Transform>(spot).rotation = glm::quat(1, 0, 0, 0);
  REQUIRE(render::update_world_transforms(w.r).ok());
  REQUIRE(render::extract_frame(w.r, {w.camera, 64, 64, 0, 0.0}, v).ok());
  CHECK(v.spot_lights.direction[0].x == Approx(-1.0f).epsilon(1e-6));
  (void)sun;

  // clear() empties every column and the sky.
  v.clear();
  CHECK(v.point_lights.size() == 0);
  CHECK(v.spot_lights.size() == 0);
  CHECK(v.spot_lights.cos_outer.empty());
  CHECK(v.directional_lights.size() == 0);
  CHECK_FALSE(v.sky.present);
}

TEST_CASE("extract_frame rejects bad spot, directional and sky values naming entity, component and field", "[null]") {
  const auto rejected = [](auto mutate, const char* component, const char* field) {
    World w;
    const ecs::Entity spot = add_light(w.r, scene::SpotLight{glm::vec3(1), 0.0f, 0.2f, 0.6f, {}}, {0, 3, 0}, glm::quat(1, 0, 0, 0));
    const ecs::Entity sun = add_light(w.r, scene::DirectionalLight{glm::vec3(1), 0.0f, {}}, {0, 3, 0}, glm::quat(1, 0, 0, 0));
    const ecs::Entity sky = w.r.create();
    w.r.emplace<scene::Sky>(sky);
    const ecs::Entity bad = mutate(w, spot, sun, sky);
    REQUIRE(render::update_world_transforms(w.r).ok());
    render::FrameView v;
    const Status s = render::extract_frame(w.r, {w.camera, 64, 64, 0, 0.0}, v);
    INFO(component << "." << field);
    REQUIRE_FALSE(s.ok());
    CHECK_THAT(s.error().message, Catch::Contains(component) && Catch::Contains(field) &&
                                      Catch::Contains("entity " + std::to_string(bad.index)));
    CHECK(v.spot_lights.size() == 0);  // nothing half-written
    CHECK(v.directional_lights.size() == 0);
    CHECK_FALSE(v.sky.present);
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  rejected([&](World& w, ecs::Entity spot, ecs::Entity, ecs::Entity) {
    w.r.get<scene::SpotLight>(spot).intensity_w_per_sr.z = nan;
    return spot;
  }, "SpotLight", "intensity_w_per_sr");
  rejected([&](World& w, ecs::Entity spot, ecs::Entity, ecs::Entity) {
    w.r.get<scene::SpotLight>(spot).inner_cone_rad = 0.6f;  // inner = outer: the cone has no ramp
    return spot;
  }, "SpotLight", "inner_cone_rad");
  rejected([&](World& w, ecs::Entity spot, ecs::Entity, ecs::Entity) {
    w.r.get<scene::SpotLight>(spot).outer_cone_rad = 1.6f;  // beyond pi/2
    return spot;
  }, "SpotLight", "outer_cone_rad");
  rejected([&](World& w, ecs::Entity spot, ecs::Entity, ecs::Entity) {
    w.r.get<scene::SpotLight>(spot).shadow.resolution = 1000;  // not a power of two
    return spot;
  }, "SpotLight", "shadow.resolution");
  rejected([&](World& w, ecs::Entity spot, ecs::Entity, ecs::Entity) {
    w.r.get<scene::Transform>(spot).scale = glm::vec3(1, 1, 0);  // no -Z axis left to shine along
    return spot;
  }, "SpotLight", "-Z axis");
  rejected([&](World& w, ecs::Entity, ecs::Entity sun, ecs::Entity) {
    w.r.get<scene::DirectionalLight>(sun).irradiance_w_per_m2.x = -1.0f;
    return sun;
  }, "DirectionalLight", "irradiance_w_per_m2");
  rejected([&](World& w, ecs::Entity, ecs::Entity sun, ecs::Entity) {
    w.r.get<scene::DirectionalLight>(sun).angular_radius_rad = nan;
    return sun;
  }, "DirectionalLight", "angular_radius_rad");
  rejected([&](World& w, ecs::Entity, ecs::Entity sun, ecs::Entity) {
    w.r.get<scene::DirectionalLight>(sun).shadow.resolution = 8192;  // above 4096
    return sun;
  }, "DirectionalLight", "shadow.resolution");
  rejected([&](World& w, ecs::Entity, ecs::Entity, ecs::Entity sky) {
    w.r.get<scene::Sky>(sky).zenith_radiance_w_per_m2_sr.y = std::numeric_limits<float>::infinity();
    return sky;
  }, "Sky", "zenith_radiance_w_per_m2_sr");
  rejected([&](World& w, ecs::Entity, ecs::Entity, ecs::Entity) {
    w.r.get<scene::PointLight>(w.light).shadow.resolution = 32;  // below 64
    return w.light;
  }, "PointLight", "shadow.resolution");
}

TEST_CASE("LightShadow: every power of two in [64, 4096] is valid, its neighbours are not", "[null]") {
  for (std::uint32_t r = 1; r <= 16384; r *= 2) {
    INFO("resolution " << r);
    CHECK(scene::validate(scene::LightShadow{true, r}, "PointLight").ok() == (r >= 64 && r <= 4096));
    CHECK_FALSE(scene::validate(scene::LightShadow{false, r + 3}, "PointLight").ok());
  }
  CHECK_FALSE(scene::validate(scene::LightShadow{true, 0}, "SpotLight").ok());
}

// extract_frame: the camera's matrices, lights and media copied out; bad components rejected at the boundary.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "brume/render/extract.hpp"
#include "brume/render/world_transform.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/point_light.hpp"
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

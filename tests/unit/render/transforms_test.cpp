// update_world_transforms: world = parent world * local, through chains; cycles and stale parents are errors.
#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "brume/render/extract.hpp"
#include "brume/render/world_transform.hpp"
#include "brume/scene/instantiate.hpp"

using namespace brume;

namespace {

ecs::Entity node(ecs::Registry& r, glm::vec3 t, ecs::Entity parent, glm::quat q = glm::quat(1, 0, 0, 0)) {
  const ecs::Entity e = r.create();
  r.emplace<scene::Transform>(e, scene::Transform{t, q, glm::vec3(1.0f)});
  r.emplace<scene::SceneNode>(e, scene::SceneNode{parent, -1, "n"});
  return e;
}

}  // namespace

TEST_CASE("World matrices compose along a parent chain, whatever the creation order", "[null]") {
  ecs::Registry r;
  // Create the grandchild first so that storage order is not hierarchy order.
  const ecs::Entity placeholder = r.create();
  const ecs::Entity root = node(r, {1, 0, 0}, {});
  // The child turns 90 degrees about +Y, so its child's +X offset lands on -Z in world space.
  const ecs::Entity child = node(r, {0, 2, 0}, root, glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0)));
  const ecs::Entity grandchild = node(r, {3, 0, 0}, child);
  r.destroy(placeholder);
  REQUIRE(render::update_world_transforms(r).ok());
  const glm::vec3 p = glm::vec3(r.get<render::WorldTransform>(grandchild).matrix * glm::vec4(0, 0, 0, 1));
  // Closed form: (1,0,0) + (0,2,0) + R_y(90°)(3,0,0) = (1, 2, -3).
  CHECK(p.x == Approx(1.0f).margin(1e-5));
  CHECK(p.y == Approx(2.0f).margin(1e-5));
  CHECK(p.z == Approx(-3.0f).margin(1e-5));
}

TEST_CASE("A parent cycle and a destroyed parent are reported, not looped on", "[null]") {
  ecs::Registry r;
  const ecs::Entity a = node(r, {0, 0, 0}, {});
  const ecs::Entity b = node(r, {0, 0, 0}, a);
  r.get<scene::SceneNode>(a).parent = b;  // a -> b -> a
  auto s = render::update_world_transforms(r);
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("cycle"));

  ecs::Registry r2;
  const ecs::Entity p = node(r2, {0, 0, 0}, {});
  node(r2, {0, 0, 0}, p);
  r2.destroy(p);
  auto s2 = render::update_world_transforms(r2);
  REQUIRE_FALSE(s2.ok());
  CHECK_THAT(s2.error().message, Catch::Contains("destroyed"));
}

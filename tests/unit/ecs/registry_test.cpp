// Tests of Registry: stale handles, component lifetimes, awkward component types, hooks, misuse aborts.
#include <catch2/catch.hpp>

#include <array>
#include <memory>
#include <string>

#include <fmt/format.h>
#include <vector>

#include "brume/test/abort_check.hpp"
#include "brume/ecs/registry.hpp"

using brume::ecs::Entity;
using brume::ecs::Registry;

namespace {
struct Health {
  int hp = 0;
};
struct Name {
  std::string value;
};
// Not default-constructible, not copyable, const member (so not move-assignable either).
struct Pinned {
  explicit Pinned(int v) : value(std::make_unique<int>(v)), id(v) {}
  Pinned(Pinned&&) = default;
  Pinned& operator=(Pinned&&) = delete;
  std::unique_ptr<int> value;
  const int id;
};
struct Large {
  std::array<double, 1024> data;  // 8 KiB
};
}  // namespace

TEST_CASE("a destroyed entity's handle is stale and never aliases the slot's next occupant", "[null]") {
  Registry r;
  const Entity a = r.create();
  r.emplace<Health>(a, 10);
  REQUIRE(r.valid(a));
  REQUIRE(r.destroy(a));
  REQUIRE_FALSE(r.valid(a));
  const Entity b = r.create();  // reuses a's index with a new generation
  REQUIRE(b.index == a.index);
  REQUIRE(b.generation != a.generation);
  r.emplace<Health>(b, 20);
  // Every access through the stale handle fails cleanly instead of reaching b's component.
  REQUIRE_FALSE(r.valid(a));
  REQUIRE_FALSE(r.has<Health>(a));
  REQUIRE(r.try_get<Health>(a) == nullptr);
  REQUIRE_FALSE(r.remove<Health>(a));
  REQUIRE_FALSE(r.destroy(a));
  REQUIRE(r.get<Health>(b).hp == 20);
  REQUIRE_FALSE(r.valid(Entity{}));  // the default handle names nothing
  REQUIRE(r.alive() == 1);
}

TEST_CASE("components are independent per entity and removal keeps the others intact", "[null]") {
  // Invariant: after any sequence of removals, every remaining entity still reads its own value.
  Registry r;
  std::vector<Entity> es;
  for (int i = 0; i < 100; ++i) {
    es.push_back(r.create());
    r.emplace<Health>(es.back(), i);
    r.emplace<Name>(es.back(), fmt::format("e{}", i));
  }
  for (int i = 0; i < 100; i += 3) REQUIRE(r.remove<Health>(es[i]));
  for (int i = 0; i < 100; ++i) {
    REQUIRE(r.has<Health>(es[i]) == (i % 3 != 0));
    if (i % 3 != 0) REQUIRE(r.get<Health>(es[i]).hp == i);
    REQUIRE(r.get<Name>(es[i]).value == fmt::format("e{}", i));
  }
  REQUIRE_FALSE(r.remove<Health>(es[0]));  // already removed
  const Registry& cr = r;
  REQUIRE(cr.get<Name>(es[5]).value == "e5");
  REQUIRE(cr.try_get<Health>(es[3]) == nullptr);
}

TEST_CASE("non-default-constructible, move-only and large components work", "[null]") {
  Registry r;
  std::vector<Entity> es;
  for (int i = 0; i < 50; ++i) {
    es.push_back(r.create());
    r.emplace<Pinned>(es.back(), i);
    auto& big = r.emplace<Large>(es.back());
    big.data.fill(double(i));
  }
  // Removing from the middle moves the last element into the hole: values must follow entities.
  for (int i = 0; i < 50; i += 2) {
    REQUIRE(r.remove<Pinned>(es[i]));
    REQUIRE(r.remove<Large>(es[i]));
  }
  for (int i = 1; i < 50; i += 2) {
    REQUIRE(*r.get<Pinned>(es[i]).value == i);
    REQUIRE(r.get<Pinned>(es[i]).id == i);
    REQUIRE(r.get<Large>(es[i]).data[1023] == double(i));
  }
}

TEST_CASE("construct and destroy hooks pair up for remove, destroy and registry teardown", "[null]") {
  // Models a module acquiring a GPU resource per component: the live count must return to zero.
  int live = 0, constructed = 0;
  std::vector<Entity> destroyed_for;
  {
    Registry r;
    r.on_construct<Health>([&](Registry& reg, Entity e) {
      ++live;
      ++constructed;
      REQUIRE(reg.has<Health>(e));  // runs after construction
    });
    r.on_destroy<Health>([&](Registry& reg, Entity e) {
      --live;
      destroyed_for.push_back(e);
      REQUIRE(reg.get<Health>(e).hp >= 0);  // runs before removal: the value is still readable
    });
    const Entity a = r.create(), b = r.create(), c = r.create();
    r.emplace<Health>(a, 1);
    r.emplace<Health>(b, 2);
    r.emplace<Health>(c, 3);
    REQUIRE(live == 3);
    r.remove<Health>(a);
    REQUIRE(live == 2);
    r.destroy(b);
    REQUIRE(live == 1);
    REQUIRE(destroyed_for == std::vector<Entity>{a, b});
  }
  REQUIRE(constructed == 3);
  REQUIRE(live == 0);  // ~Registry ran c's destroy hook
}

TEST_CASE("misuse of the registry aborts with a message naming the mistake", "[null]") {
  CHECK(brume::test::aborts_with(
      [] {
        Registry r;
        const Entity e = r.create();
        r.destroy(e);
        (void)r.get<Health>(e);
      },
      "stale entity or missing component"));
  CHECK(brume::test::aborts_with(
      [] {
        Registry r;
        const Entity e = r.create();
        r.destroy(e);
        r.emplace<Health>(e, 1);
      },
      "emplace on a stale or invalid entity"));
  CHECK(brume::test::aborts_with(
      [] {
        Registry r;
        const Entity e = r.create();
        r.emplace<Health>(e, 1);
        r.emplace<Health>(e, 2);
      },
      "already has this component"));
  CHECK(brume::test::aborts_with(
      [] {
        Registry r;
        r.on_destroy<Health>([](Registry& reg, Entity e) { reg.remove<Health>(e); });
        const Entity e = r.create();
        r.emplace<Health>(e, 1);
        r.remove<Health>(e);
      },
      "destroy hook removed the component"));
}

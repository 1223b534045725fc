// Tests of View: exactly the matching entities, const access, and the defined rules for mutation during each().
#include <catch2/catch.hpp>

#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <type_traits>
#include <vector>

#include "brume/test/abort_check.hpp"
#include "brume/ecs/registry.hpp"

using brume::ecs::Entity;
using brume::ecs::Registry;

namespace {
struct A {
  int v = 0;
};
struct B {
  int v = 0;
};
struct C {
  int v = 0;
};

std::set<std::uint64_t> visited_ab(Registry& r) {
  std::set<std::uint64_t> out;
  r.view<A, B>().each([&](Entity e, A&, B&) { REQUIRE(out.insert(e.bits()).second); });
  return out;
}
}  // namespace

TEST_CASE("a view visits exactly the entities that have all its components", "[null]") {
  // Reference model: a plain map from entity to which components it has, mutated in lockstep
  // with the registry by a seeded random sequence; the view must agree with a brute-force scan.
  Registry r;
  std::mt19937 rng(1234);
  std::map<std::uint64_t, std::pair<bool, bool>> model;
  std::vector<Entity> es;
  for (int step = 0; step < 4000; ++step) {
    const int op = int(rng() % 6);
    if (op == 0 || es.empty()) {
      es.push_back(r.create());
      model[es.back().bits()] = {false, false};
      continue;
    }
    const std::size_t k = rng() % es.size();
    const Entity e = es[k];
    auto& m = model[e.bits()];
    switch (op) {
      case 1: if (!m.first) { r.emplace<A>(e, int(k)); m.first = true; } break;
      case 2: if (!m.second) { r.emplace<B>(e, int(k)); m.second = true; } break;
      case 3: r.remove<A>(e); m.first = false; break;
      case 4: r.remove<B>(e); m.second = false; break;
      case 5:
        r.destroy(e);
        model.erase(e.bits());
        es.erase(es.begin() + static_cast<std::ptrdiff_t>(k));
        break;
    }
  }
  std::set<std::uint64_t> expected;
  for (auto& [bits, m] : model)
    if (m.first && m.second) expected.insert(bits);
  REQUIRE(visited_ab(r) == expected);
  REQUIRE(r.view<A, B>().count() == expected.size());
  // Same set whichever storage leads (B's count differs from A's, so the lead changes).
  std::set<std::uint64_t> via_ba;
  r.view<B, A>().each([&](Entity e, B&, A&) { via_ba.insert(e.bits()); });
  REQUIRE(via_ba == expected);
}

TEST_CASE("each hands out references to the stored components; const views give const ones", "[null]") {
  Registry r;
  for (int i = 0; i < 10; ++i) {
    const Entity e = r.create();
    r.emplace<A>(e, i);
    r.emplace<B>(e, 0);
  }
  r.view<const A, B>().each([](const A& a, B& b) { b.v = a.v * 2; });
  const Registry& cr = r;
  int sum = 0;
  cr.view<A, B>().each([&](Entity, const A& a, const B& b) {
    REQUIRE(b.v == 2 * a.v);
    sum += b.v;
  });
  REQUIRE(sum == 2 * 45);  // 2 × (0 + ... + 9)
  // A const view's callback receives const references (checked at compile time).
  cr.view<A>().each([](auto& a) { static_assert(std::is_const_v<std::remove_reference_t<decltype(a)>>); });
  // A type never emplaced gives an empty const view rather than creating storage.
  int n = 0;
  cr.view<A, C>().each([&](const A&, const C&) { ++n; });
  REQUIRE(n == 0);
}

TEST_CASE("removing the visited entity's components or destroying it during each is defined", "[null]") {
  // Rule: the callback may remove any component of the entity it is visiting, or destroy it;
  // every other matching entity is still visited exactly once.
  for (int mode = 0; mode < 3; ++mode) {
    Registry r;
    std::vector<Entity> es;
    for (int i = 0; i < 200; ++i) {
      es.push_back(r.create());
      r.emplace<A>(es.back(), i);
      r.emplace<B>(es.back(), i);
    }
    std::multiset<int> seen;
    r.view<A, B>().each([&](Entity e, A& a, B&) {
      seen.insert(a.v);
      if (a.v % 2 == 0) {
        if (mode == 0) r.remove<A>(e);  // the lead storage
        if (mode == 1) r.remove<B>(e);  // the looked-up storage
        if (mode == 2) r.destroy(e);
      }
    });
    REQUIRE(seen.size() == 200);
    for (int i = 0; i < 200; ++i) REQUIRE(seen.count(i) == 1);
    std::set<int> left;
    r.view<A, B>().each([&](A& a, B&) { left.insert(a.v); });
    REQUIRE(left.size() == 100);
    for (int v : left) REQUIRE(v % 2 == 1);
  }
}

TEST_CASE("removing a looked-up component of a not-yet-visited entity skips it", "[null]") {
  // B is not the lead (A has fewer entities), so its order does not drive the walk: removing B
  // from entities ahead means the view sees they no longer match.
  Registry r;
  std::vector<Entity> es;
  for (int i = 0; i < 100; ++i) {
    es.push_back(r.create());
    r.emplace<A>(es.back(), i);
    r.emplace<B>(es.back(), i);
  }
  for (int i = 0; i < 50; ++i) r.emplace<B>(r.create(), -1);  // make B the larger storage
  int visits = 0;
  r.view<A, B>().each([&](Entity, A&, B&) {
    ++visits;
    for (Entity other : es) r.remove<B>(other);  // strips B from every entity, visited or not
  });
  REQUIRE(visits == 1);
}

TEST_CASE("adding components of other types and creating entities during each is defined", "[null]") {
  Registry r;
  for (int i = 0; i < 100; ++i) {
    const Entity e = r.create();
    r.emplace<A>(e, i);
    r.emplace<B>(e, i);
  }
  int visits = 0;
  r.view<A, B>().each([&](Entity e, A& a, B&) {
    ++visits;
    r.emplace<C>(e, a.v);
    r.emplace<C>(r.create(), -1);  // a new entity without A/B: not part of this walk
  });
  REQUIRE(visits == 100);
  int matched = 0;
  r.view<A, C>().each([&](A& a, C& c) {
    REQUIRE(a.v == c.v);
    ++matched;
  });
  REQUIRE(matched == 100);
}

TEST_CASE("forbidden mutations during each abort with a message", "[null]") {
  auto setup = [](Registry& r, std::vector<Entity>& es) {
    for (int i = 0; i < 10; ++i) {
      es.push_back(r.create());
      r.emplace<A>(es.back(), i);
      r.emplace<B>(es.back(), i);
    }
  };
  // Emplacing a type the view iterates could reallocate the arrays under the walk.
  CHECK(brume::test::aborts_with(
      [&] {
        Registry r;
        std::vector<Entity> es;
        setup(r, es);
        r.view<A, B>().each([&](Entity, A&, B&) { r.emplace<A>(r.create(), 0); });
      },
      "emplace of a component type that a view or group is iterating"));
  // Removing the lead component of an entity not yet visited would reorder unvisited positions.
  CHECK(brume::test::aborts_with(
      [&] {
        Registry r;
        std::vector<Entity> es;
        setup(r, es);
        r.view<A, B>().each([&](Entity e, A&, B&) {
          for (Entity other : es)
            if (!(other == e) && r.has<A>(other)) r.remove<A>(other);
        });
      },
      "not-yet-visited entity"));
  // A read-only view is guarded too: the callback can reach the registry another way.
  CHECK(brume::test::aborts_with(
      [&] {
        Registry r;
        std::vector<Entity> es;
        setup(r, es);
        const Registry& cr = r;
        cr.view<A>().each([&](const A&) { r.emplace<A>(r.create(), 0); });
      },
      "emplace of a component type that a view or group is iterating"));
}

TEST_CASE("views agree with a brute-force model over long random histories (stress)", "[null][slow]") {
  // As the first test, but 20 seeds × 20000 operations, checking after every 1000 operations,
  // including removals of the visited entity from inside each().
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    Registry r;
    std::mt19937 rng(seed);
    std::map<std::uint64_t, std::pair<bool, bool>> model;
    std::vector<Entity> es;
    for (int step = 1; step <= 20000; ++step) {
      const int op = int(rng() % 7);
      if (op == 0 || es.empty()) {
        es.push_back(r.create());
        model[es.back().bits()] = {false, false};
      } else {
        const std::size_t k = rng() % es.size();
        const Entity e = es[k];
        auto& m = model[e.bits()];
        if (op == 1 && !m.first) { r.emplace<A>(e, 0); m.first = true; }
        if (op == 2 && !m.second) { r.emplace<B>(e, 0); m.second = true; }
        if (op == 3) { r.remove<A>(e); m.first = false; }
        if (op == 4) { r.remove<B>(e); m.second = false; }
        if (op == 5) {
          r.destroy(e);
          model.erase(e.bits());
          es.erase(es.begin() + static_cast<std::ptrdiff_t>(k));
        }
        if (op == 6) {  // strip B from every third visited entity, inside the walk
          int n = 0;
          r.view<A, B>().each([&](Entity v, A&, B&) {
            if (n++ % 3 == 0) {
              r.remove<B>(v);
              model[v.bits()].second = false;
            }
          });
        }
      }
      if (step % 1000 == 0) {
        std::set<std::uint64_t> expected;
        for (auto& [bits, m] : model)
          if (m.first && m.second) expected.insert(bits);
        REQUIRE(visited_ab(r) == expected);
      }
    }
  }
}

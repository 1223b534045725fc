// Tests of owning groups: the packed-front invariant under random mutation, iteration, ownership rules.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>
#include <vector>

#include "brume/test/abort_check.hpp"
#include "brume/ecs/registry.hpp"

using brume::ecs::Entity;
using brume::ecs::Registry;

namespace {
struct P {
  int v = 0;
};
struct Q {
  int v = 0;
};
struct R {
  int v = 0;
};

// The invariant of an owning group, checked directly on the storages.
void check_group_invariant(Registry& r) {
  auto& sp = r.storage<P>();
  auto& sq = r.storage<Q>();
  const std::uint32_t n = r.group<P, Q>().size();
  for (std::uint32_t i = 0; i < n; ++i) {
    REQUIRE(sp.entities()[i] == sq.entities()[i]);  // same order in both
    REQUIRE(sp.at(i).v == sq.at(i).v);              // values travel with their entity
  }
  for (std::uint32_t i = n; i < sp.size(); ++i) REQUIRE_FALSE(sq.contains(sp.entities()[i]));
  for (std::uint32_t i = n; i < sq.size(); ++i) REQUIRE_FALSE(sp.contains(sq.entities()[i]));
}
}  // namespace

TEST_CASE("an owning group keeps exactly the entities with all its types packed in step", "[null]") {
  Registry r;
  // Half the entities exist before the group is made, half after: both paths must hold it.
  std::mt19937 rng(99);
  std::vector<Entity> es;
  std::map<std::uint64_t, std::pair<bool, bool>> model;
  auto mutate = [&](int steps) {
    for (int s = 0; s < steps; ++s) {
      const int op = int(rng() % 6);
      if (op == 0 || es.empty()) {
        es.push_back(r.create());
        model[es.back().bits()] = {false, false};
        continue;
      }
      const std::size_t k = rng() % es.size();
      const Entity e = es[k];
      auto& m = model[e.bits()];
      const int tag = int(e.index);  // P and Q of one entity carry the same value
      switch (op) {
        case 1: if (!m.first) { r.emplace<P>(e, tag); m.first = true; } break;
        case 2: if (!m.second) { r.emplace<Q>(e, tag); m.second = true; } break;
        case 3: r.remove<P>(e); m.first = false; break;
        case 4: r.remove<Q>(e); m.second = false; break;
        case 5:
          r.destroy(e);
          model.erase(e.bits());
          es.erase(es.begin() + static_cast<std::ptrdiff_t>(k));
          break;
      }
    }
  };
  mutate(1500);
  auto g = r.group<P, Q>();
  check_group_invariant(r);
  mutate(3000);
  check_group_invariant(r);
  std::set<std::uint64_t> expected, got;
  for (auto& [bits, m] : model)
    if (m.first && m.second) expected.insert(bits);
  g.each([&](Entity e, P& p, Q& q) {
    REQUIRE(p.v == q.v);
    got.insert(e.bits());
  });
  REQUIRE(got == expected);
  REQUIRE(g.size() == expected.size());
}

TEST_CASE("removing the visited member during group iteration is defined", "[null]") {
  Registry r;
  auto g = r.group<P, Q>();
  for (int i = 0; i < 100; ++i) {
    const Entity e = r.create();
    r.emplace<P>(e, i);
    r.emplace<Q>(e, i);
  }
  std::multiset<int> seen;
  g.each([&](Entity e, P& p, Q&) {
    seen.insert(p.v);
    if (p.v % 3 == 0) r.remove<Q>(e);
  });
  REQUIRE(seen.size() == 100);
  for (int i = 0; i < 100; ++i) REQUIRE(seen.count(i) == 1);
  REQUIRE(g.size() == 66);  // 34 multiples of 3 in [0, 100) left the group
  check_group_invariant(r);
}

TEST_CASE("a type owned by one group cannot be owned by another", "[null]") {
  CHECK(brume::test::aborts_with(
      [] {
        Registry r;
        (void)r.group<P, Q>();
        (void)r.group<P, R>();
      },
      "already owned by a group of other types"));
  CHECK(brume::test::aborts_with(
      [] {
        Registry r;
        (void)r.group<P, Q>();
        (void)r.group<R, Q>();
      },
      "already owned by another group"));
}

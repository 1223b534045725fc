// Clear-air propagation: a cloud lights itself across clear air only where it faces itself.
// Two slabs facing each other across a gap get an extra source on their inner faces; one slab
// alone (convex: the light it scatters out never comes back) gets none. Thread-count independence, the
// bake's iterations and bad settings by name.
#include <catch2/catch.hpp>

#include <cstdio>

#include "brume/clouds/cloud_clear_air.hpp"
#include "brume/jobs/job_system.hpp"

using namespace brume::clouds;

namespace {

// Slabs across x, 2 voxels thick in y, with a gap of 4 clear voxels between y = 2..5 when two.
CloudMedium slabs(bool two) {
  CloudMedium m;
  m.size = {10, 10, 10};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), 0.0f);
  for (std::uint32_t z = 0; z < 10; ++z)
    for (std::uint32_t x = 0; x < 10; ++x)
      for (std::uint32_t y = 0; y < 10; ++y)
        if ((y >= 6 && y < 8) || (two && y < 2)) m.extinction[m.index(x, y, z)] = 3.0f;
  m.albedo = 0.99;
  m.g = 0.85;
  return m;
}

CloudLighting sunlight() {
  CloudLighting l;
  l.sun_irradiance = 1.0;  // straight down onto the upper slab
  return l;
}

double total(const std::vector<float>& v) {
  double s = 0.0;
  for (const float x : v) s += x;
  return s;
}

}  // namespace

TEST_CASE("Clouds clear air: slabs facing each other light each other, one slab alone does not", "[null]") {
  const CloudLighting l = sunlight();
  const CloudMedium two = slabs(true), one = slabs(false);
  auto bake_two = bake_cloud(two, l, CloudBakeSettings{});
  auto bake_one = bake_cloud(one, l, CloudBakeSettings{});
  REQUIRE(bake_two.ok());
  REQUIRE(bake_one.ok());
  auto extra_two = clear_air_source(two, l, *bake_two, 2);
  auto extra_one = clear_air_source(one, l, *bake_one, 2);
  REQUIRE(extra_two.ok());
  REQUIRE(extra_one.ok());
  // The lower slab (y < 2) sees only the clear-air light: the sun's beam is spent in the upper one.
  double lower = 0.0;
  for (std::uint32_t z = 0; z < 10; ++z)
    for (std::uint32_t y = 0; y < 2; ++y)
      for (std::uint32_t x = 0; x < 10; ++x) lower += extra_two->q0[two.index(x, y, z)];
  const double t2 = total(extra_two->q0), t1 = total(extra_one->q0);
  std::printf("clear air: extra Q0 two slabs %.4e (lower slab %.4e), one slab %.4e; border voxels %zu, %zu\n", t2, lower, t1,
              extra_two->border_voxels, extra_one->border_voxels);
  // Border rows: the gap's two faces (y = 2, 5) and the row above the upper slab (y = 8); the
  // lower slab's bottom is the box's face.
  CHECK(extra_two->border_voxels == 300);
  CHECK(extra_one->border_voxels == 200);
  CHECK(lower > 0.0);
  // No bin straddles a cube face's centre line, so no ray of a flat slab's border cube turns back
  // into it: exactly nothing.
  CHECK(t1 == 0.0);
  for (std::size_t i = 0; i < two.voxel_count(); ++i)
    if (two.extinction[i] == 0.0f) CHECK(extra_two->q0[i] == 0.0f);
}

TEST_CASE("Clouds clear air: the bake's iterations are bit-identical for 0, 1 and 3 workers and raise I0", "[null]") {
  const CloudLighting l = sunlight();
  const CloudMedium m = slabs(true);
  CloudBakeSettings s;
  s.clear_air_iterations = 1;
  std::vector<float> first;
  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto b = bake_cloud(m, l, s, workers ? &js : nullptr);
    REQUIRE(b.ok());
    if (first.empty()) first = b->i0;
    CHECK(b->i0 == first);
  }
  auto plain = bake_cloud(m, l, CloudBakeSettings{});
  REQUIRE(plain.ok());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) CHECK(first[i] >= plain->i0[i]);
  CHECK(total(first) > total(plain->i0));
}

TEST_CASE("Clouds clear air: bad settings are refused by name", "[null]") {
  const CloudMedium m = slabs(false);
  const CloudLighting l = sunlight();
  CloudBakeSettings s;
  s.clear_air_iterations = 3;
  CHECK_THAT(bake_cloud(m, l, s).error().message, Catch::Contains("clear_air_iterations"));
  s = {};
  s.clear_air_cube_subcells = 0;
  CHECK_THAT(bake_cloud(m, l, s).error().message, Catch::Contains("clear_air_cube_subcells"));
  auto b = bake_cloud(m, l, CloudBakeSettings{});
  REQUIRE(b.ok());
  CHECK_THAT(clear_air_source(m, l, *b, 17).error().message, Catch::Contains("cube_subcells"));
  CloudMedium other = m;
  other.size = {10, 10, 9};
  other.extinction.resize(other.voxel_count());
  CHECK_THAT(clear_air_source(other, l, *b, 2).error().message, Catch::Contains("voxels"));
}

// Marching tetrahedra and the slime: a sampled sphere comes out closed, outward-facing and of
// the right volume; the slime is deterministic, closed every frame, and changes topology.
#include <catch2/catch.hpp>
#include "brume/test/mesh_volume.hpp"
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <numbers>
#include <numeric>
#include <set>

#include "brume/scene/marching_tetrahedra.hpp"
#include "brume/scene/slime.hpp"

using namespace brume::scene;

using brume::test::signed_volume;

namespace {

// Closed and consistently oriented: every directed edge appears once and its reverse once.
bool watertight(const Primitive& p) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = p.indices[t + static_cast<std::size_t>(k)], b = p.indices[t + static_cast<std::size_t>((k + 1) % 3)];
      if (++directed[{a, b}] > 1) return false;
    }
  }
  for (const auto& [e, n] : directed)
    if (directed.find({e.second, e.first}) == directed.end()) return false;
  return true;
}

// Connected components of the triangle graph (union-find over shared vertices).
std::size_t components(const Primitive& p) {
  std::vector<std::uint32_t> parent(p.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t t = 0; t < p.indices.size(); t += 3) {
    parent[find(p.indices[t])] = find(p.indices[t + 1]);
    parent[find(p.indices[t + 1])] = find(p.indices[t + 2]);
  }
  std::set<std::uint32_t> roots;
  for (std::uint32_t i : p.indices) roots.insert(find(i));
  return roots.size();
}

}  // namespace

TEST_CASE("a sampled sphere polygonises closed, outward and to the right volume", "[null][scene]") {
  const float r = 0.5f;
  IsoGrid g;
  g.origin_m = glm::vec3(-0.8f);
  g.spacing_m = 0.05f;
  g.points[0] = g.points[1] = g.points[2] = 33;
  const Primitive p = polygonise(g, [&](glm::vec3 x) { return r * r / std::max(glm::dot(x, x), 1e-6f); }, 1.0f);
  REQUIRE(p.triangle_count() > 1000);
  CHECK(watertight(p));
  CHECK(components(p) == 1);
  // Vertices interpolate f = r^2/d^2 linearly along edges of length <= sqrt(3) h: the root moves
  // by about f''/(8 f') (sqrt(3) h)^2 = (3/2r)(3h^2)/8 ~ 0.006 m; 0.008 m bounds it.
  for (std::size_t i = 0; i < p.positions.size(); ++i) {
    CHECK(std::abs(glm::length(p.positions[i]) - r) < 0.008f);
    CHECK(glm::dot(p.normals[i], glm::normalize(p.positions[i])) > 0.99f);  // radial: gradient of a radial field
  }
  // Volume: the polytope's error is of order (surface area) x (vertex error) = 4 pi r^2 x 0.006
  // = 0.019 m^3 at worst; it sits far closer because errors of both signs cancel.
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(signed_volume(p) == Approx(exact).margin(4.0 * std::numbers::pi * r * r * 0.006));
  CHECK(signed_volume(p) > 0.0);
}

TEST_CASE("slime is deterministic, closed each frame, and changes topology", "[null][scene]") {
  const SlimeField a(3), b(3);
  CHECK(polygonise_slime(a, 0.5, 40).positions == polygonise_slime(b, 0.5, 40).positions);
  std::set<std::size_t> counts;
  for (int frame = 0; frame < 120; frame += 4) {
    const Primitive p = polygonise_slime(a, frame / 30.0, 40);
    REQUIRE(p.triangle_count() > 0);
    CHECK(watertight(p));
    CHECK(signed_volume(p) > 0.0);
    counts.insert(components(p));
  }
  // Balls meet and part within four seconds: the number of separate blobs is not constant.
  CHECK(counts.size() >= 2);
}

TEST_CASE("slime scene validates", "[null][scene]") {
  const SceneData s = build_slime(1);
  const auto v = validate(s);
  INFO((v.ok() ? std::string() : v.error().message));
  CHECK(v.ok());
  CHECK(s.lpv_volumes.size() == 1);
  CHECK(s.materials[1].translucent.has_value());
  CHECK(non_c1_keyframes(slime_camera_path()).empty());
}

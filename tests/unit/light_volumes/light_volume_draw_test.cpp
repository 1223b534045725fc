// The GPU draw's layout against the CPU mesh: the vertex-id triangles at step 1 are
// build_light_volume_mesh's, coarser steps stay closed; the spot cone along a ray against sampled
// points; the eye's inside test against the mesh's winding number.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "brume/light_volumes/light_volume_draw.hpp"
#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/math/rng.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
using namespace brume::light_volumes::test;

namespace {

struct Setup {
  glm::mat4 vp;
  bool ortho;
  glm::dvec3 light;
};

Setup spot() {
  const glm::vec3 pos(0.3f, 2.0f, -0.5f), dir(0.1f, -1.0f, 0.2f);
  return {spot_view_proj(pos, dir, 0.6f, 0.05f, 12.0f), false, glm::dvec3(pos)};
}
Setup ortho() {
  const glm::vec3 centre(0.0f, 10.0f, 0.0f), travel(0.2f, -1.0f, 0.1f);
  return {ortho_view_proj(centre, travel, 5.0f, 0.0f, 20.0f), true, glm::dvec3(centre)};
}

// Random depths with a block of occluders, so the surface is not flat.
ShadowFace random_face(const Setup& s, std::uint32_t r, brume::math::Rng& rng) {
  std::vector<float> depth(std::size_t{r} * r, 1.0f);
  for (std::uint32_t j = 0; j < r; ++j)
    for (std::uint32_t i = 0; i < r; ++i)
      if (rng.uniform(0.0, 1.0) < 0.4) depth[j * r + i] = static_cast<float>(rng.uniform(0.3, 0.999));
  auto f = make_shadow_face(s.vp, r, depth, s.ortho, s.light, "draw test");
  REQUIRE(f.ok());
  return *f;
}

// The world point of a draw corner, in double (the shader's arithmetic in float).
glm::dvec3 corner_world(const ShadowFace& f, const LightVolumeCorner& c, int step) {
  const auto r = static_cast<int>(f.resolution);
  if (c.kind == CornerKind::apex) {
    const glm::dvec4 a = f.inv_view_proj * glm::dvec4(0.0, 0.0, 1.0, 0.0);
    return glm::dvec3(a) / a.w;
  }
  const int x = node_texel(c.i, r, step), y = node_texel(c.j, r, step);
  const double d = c.kind == CornerKind::surface ? f.depth[static_cast<std::size_t>(y * r + x)] : 0.0;
  return texel_world(f, x, y, d);
}

std::vector<std::array<glm::dvec3, 3>> draw_triangles(const ShadowFace& f, int step, bool flip) {
  const int nodes = grid_nodes(static_cast<int>(f.resolution), step);
  const int count = light_volume_vertex_count(nodes, f.orthographic);
  REQUIRE(count % 3 == 0);
  std::vector<std::array<glm::dvec3, 3>> tris;
  for (int v = 0; v < count; v += 3) {
    std::array<glm::dvec3, 3> t;
    for (int k = 0; k < 3; ++k) t[static_cast<std::size_t>(k)] = corner_world(f, light_volume_corner(v + k, nodes, f.orthographic, flip), step);
    tris.push_back(t);
  }
  return tris;
}

}  // namespace

TEST_CASE("At one vertex per texel the draw's triangles are build_light_volume_mesh's, in order", "[null]") {
  brume::math::Rng rng(11);
  for (const Setup& s : {spot(), ortho()}) {
    for (std::uint32_t r : {2u, 5u, 16u}) {
      const ShadowFace f = random_face(s, r, rng);
      const LightVolumeMesh m = build_light_volume_mesh(f);
      const bool flip = m.triangles.front()[1] != 1;  // the CPU mesh's own orientation decision
      const auto tris = draw_triangles(f, 1, flip);
      INFO("ortho " << s.ortho << ", r " << r);
      REQUIRE(tris.size() == m.triangles.size());
      for (std::size_t t = 0; t < tris.size(); ++t)
        for (std::size_t k = 0; k < 3; ++k) REQUIRE(glm::length(tris[t][k] - m.vertices[m.triangles[t][k]]) < 1e-12);
    }
  }
}

TEST_CASE("Coarser mesh steps stay closed and outward: every edge once each way, positive volume", "[null]") {
  brume::math::Rng rng(12);
  for (const Setup& s : {spot(), ortho()}) {
    for (const auto& [r, step] : {std::pair{9u, 2}, std::pair{10u, 4}, std::pair{16u, 16}, std::pair{7u, 3}}) {
      const ShadowFace f = random_face(s, r, rng);
      const LightVolumeMesh m = build_light_volume_mesh(f);
      const bool flip = m.triangles.front()[1] != 1;
      const auto tris = draw_triangles(f, step, flip);
      // Directed edges keyed by their end points' coordinates (corners are computed once per node).
      std::map<std::array<double, 6>, int> edges;
      double six_v = 0.0;
      for (const auto& t : tris) {
        six_v += glm::dot(t[0], glm::cross(t[1], t[2]));
        for (std::size_t k = 0; k < 3; ++k) {
          const glm::dvec3 a = t[k], b = t[(k + 1) % 3];
          ++edges[{a.x, a.y, a.z, b.x, b.y, b.z}];
        }
      }
      INFO("ortho " << s.ortho << ", r " << r << ", step " << step);
      // The near cap's two triangles meet the side quads' subdivided near edges at T-junctions on
      // a straight line (so in the CPU mesh too): those edges are left to the volume check.
      auto on_near = [&](double x, double y, double z) { return std::abs(face_coordinates(f, {x, y, z}).z) < 1e-9; };
      for (const auto& [e, n] : edges) {
        REQUIRE(n == 1);
        if (s.ortho && on_near(e[0], e[1], e[2]) && on_near(e[3], e[4], e[5])) continue;
        REQUIRE(edges.count({e[3], e[4], e[5], e[0], e[1], e[2]}) == 1);
      }
      CHECK(six_v > 0.0);
    }
  }
}

TEST_CASE("spot_cone_interval is the ray's stretch inside the cone's forward nappe", "[null]") {
  brume::math::Rng rng(13);
  const glm::dvec3 apex(0.5, 4.0, -1.0);
  int hits = 0, misses = 0;
  for (double cos_outer : {0.0, 0.3, 0.7071, 0.95}) {
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
    for (int n = 0; n < 400; ++n) {
      const glm::dvec3 eye = apex + glm::dvec3(rng.uniform(-6.0, 6.0), rng.uniform(-8.0, 3.0), rng.uniform(-6.0, 6.0));
      const glm::dvec3 dir = glm::normalize(glm::dvec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
      double c0 = 0.0, c1 = 0.0;
      const bool hit = spot_cone_interval(eye, dir, apex, axis, cos_outer, c0, c1);
      (hit ? hits : misses)++;
      // Sample the ray to 40 m; points more than 1e-6 m of angle-distance from the surface decide.
      for (int k = 0; k <= 4000; ++k) {
        const double x = 0.01 * k;
        const glm::dvec3 p = eye + x * dir - apex;
        const double lp = glm::length(p);
        const double margin = glm::dot(p, axis) - cos_outer * lp;
        if (std::abs(margin) < 1e-6 * (1.0 + lp)) continue;
        const bool in = margin > 0.0;
        if (in != (hit && x >= c0 && x <= c1)) {
          INFO("cos " << cos_outer << ", ray " << n << ", x " << x << ", c0 " << c0 << ", c1 " << c1);
          FAIL("a sampled point disagrees with the interval");
        }
      }
    }
  }
  CHECK(hits > 100);
  CHECK(misses > 100);
  SECTION("degenerate rays: along the axis, from the apex, tangent to the surface") {
    const glm::dvec3 axis(0.0, -1.0, 0.0);
    double c0 = 0.0, c1 = 0.0;
    REQUIRE(spot_cone_interval(apex - axis, axis, apex, axis, 0.5, c0, c1));  // behind the apex, along the axis
    CHECK(c0 == Approx(1.0).margin(1e-12));
    CHECK(std::isinf(c1));
    REQUIRE(spot_cone_interval(apex, axis, apex, axis, 0.5, c0, c1));  // from the apex
    CHECK(c0 == 0.0);
    CHECK(std::isinf(c1));
    // A ray from the apex along the surface itself (a generator): on the boundary all the way.
    const double s = std::sqrt(1.0 - 0.25);
    const glm::dvec3 gen(s, -0.5, 0.0);
    CHECK_NOTHROW(spot_cone_interval(apex + glm::dvec3(0.0, 0.0, 1.0), gen, apex, axis, 0.5, c0, c1));
    // Straight away from the cone, above the apex: misses.
    CHECK_FALSE(spot_cone_interval(apex + glm::dvec3(0.0, 1.0, 0.0), -axis, apex, axis, 0.5, c0, c1));
  }
}

TEST_CASE("The eye's inside test over the mesh surface agrees with the mesh's winding number", "[null]") {
  brume::math::Rng rng(14);
  for (const Setup& s : {spot(), ortho()}) {
    for (int step : {1, 3}) {
      const std::uint32_t r = 16;
      const ShadowFace f = random_face(s, r, rng);
      const LightVolumeMesh m = build_light_volume_mesh(f);
      (void)m;
      LightVolumeDrawBlock blk;
      blk.grid = glm::ivec4(static_cast<int>(r), step, grid_nodes(static_cast<int>(r), step), s.ortho ? 1 : 0);
      // The mesh at this step, as the GPU draws it, for the winding number.
      LightVolumeMesh drawn;
      for (const auto& t : draw_triangles(f, step, m.triangles.front()[1] != 1)) {
        const auto base = static_cast<std::uint32_t>(drawn.vertices.size());
        drawn.vertices.insert(drawn.vertices.end(), t.begin(), t.end());
        drawn.triangles.push_back({base, base + 1, base + 2});
      }
      auto fetch = [&](int x, int y) { return f.depth[static_cast<std::size_t>(y) * r + static_cast<std::size_t>(x)]; };
      int inside = 0, checked = 0;
      for (int n = 0; n < 600; ++n) {
        const glm::dvec3 p = s.light + glm::dvec3(rng.uniform(-3.0, 3.0), rng.uniform(-10.0, 1.0), rng.uniform(-3.0, 3.0));
        const double w = winding_number(drawn, p);
        if (std::abs(w - 0.5) < 0.45) continue;  // on or next to the surface
        const glm::dvec4 c = face_coordinates(f, p);
        blk.eye_face = glm::vec4(static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z),
                                 s.ortho || c.w > 0.0 ? 1.0f : 0.0f);
        const bool in = eye_inside_face(blk, fetch);
        // Points within float rounding of the interpolated surface are left out.
        if (in != (w > 0.5)) {
          const double margin = std::abs(c.z - 0.5);
          INFO("point " << p.x << " " << p.y << " " << p.z << ", winding " << w << ", window " << c.x << " " << c.y << " " << c.z << " margin " << margin);
          FAIL_CHECK("inside test disagrees with the winding number");
        }
        ++checked;
        inside += in ? 1 : 0;
      }
      INFO("ortho " << s.ortho << ", step " << step);
      CHECK(checked > 300);
      CHECK(inside > 20);
      CHECK(checked - inside > 20);
    }
  }
}

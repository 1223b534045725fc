// Shadow-map matrices (shadow_fit.hpp): spot cones inside their map, cube faces tiling the sphere, cascades covering the view and snapped to texels.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "brume/render/shadow_fit.hpp"
#include "brume/render/shadow_maps.hpp"
#include "shadow_sampling.hpp"

using namespace brume;
using namespace brume::render;

namespace {

constexpr float kPi = 3.14159265358979f;

glm::vec3 ndc_of(const glm::mat4& m, glm::vec3 p, float* w = nullptr) {
  const glm::vec4 c = m * glm::vec4(p, 1.0f);
  if (w != nullptr) *w = c.w;
  return glm::vec3(c) / c.w;
}

// A unit vector at angle `theta` from `axis`, turned by `phi` around it.
glm::vec3 cone_direction(glm::vec3 axis, float theta, float phi) {
  const glm::vec3 a = glm::normalize(axis);
  const glm::vec3 t = glm::normalize(glm::cross(a, std::abs(a.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
  const glm::vec3 b = glm::cross(a, t);
  return std::cos(theta) * a + std::sin(theta) * (std::cos(phi) * t + std::sin(phi) * b);
}

// Quasi-uniform directions on the sphere (Fibonacci lattice).
std::vector<glm::vec3> sphere_directions(int n) {
  std::vector<glm::vec3> out;
  const float golden = kPi * (3.0f - std::sqrt(5.0f));
  for (int i = 0; i < n; ++i) {
    const float z = 1.0f - 2.0f * (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
    const float r = std::sqrt(1.0f - z * z), phi = golden * static_cast<float>(i);
    out.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  return out;
}

CameraView make_camera(glm::vec3 eye, glm::vec3 target, float near_m = 0.1f, float far_m = 120.0f) {
  CameraView c;
  c.view = glm::lookAt(eye, target, glm::vec3(0, 1, 0));
  c.vertical_fov_rad = 1.0f;
  c.width = 320;
  c.height = 180;
  c.near_m = near_m;
  c.far_m = far_m;
  c.proj = glm::perspective(c.vertical_fov_rad, 320.0f / 180.0f, near_m, far_m);
  c.view_proj = c.proj * c.view;
  c.inv_view_proj = glm::inverse(c.view_proj);
  c.position_m = eye;
  return c;
}

WorldBounds box(glm::vec3 lo, glm::vec3 hi) {
  WorldBounds b;
  b.add(lo);
  b.add(hi);
  return b;
}

}  // namespace

TEST_CASE("every point of a spot light's cone from near to range lands inside its map, PCF footprint included",
          "[null][shadow][fit]") {
  // Half-angles from 1 degree to the widest a single map takes (cos = kSpotCubeCosOuter, 60
  // degrees); axes along each world axis (the up-vector switch) and skewed ones; points on the
  // rim (the worst case) and inside, at distances from near to far.
  const std::uint32_t res = 256;
  const float margin = 1.0f - static_cast<float>(BRUME_SHADOW_PCF_RADIUS + 1) * 2.0f / static_cast<float>(res);
  const glm::vec3 pos(1.0f, 4.0f, -2.0f);
  const float near = 0.05f, far = 25.0f;
  float worst_xy = 0.0f;
  for (const float outer_deg : {1.0f, 10.0f, 30.0f, 45.0f, 59.0f, 60.0f}) {
    const float outer = outer_deg * kPi / 180.0f;
    for (const glm::vec3 axis : {glm::vec3(0, -1, 0), glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, -1),
                                 glm::vec3(0.3f, -0.9f, 0.2f), glm::vec3(-0.7f, 0.1f, 0.7f)}) {
      const PerspectiveShadow s = spot_shadow(pos, axis, std::cos(outer), near, far, res);
      REQUIRE(s.faces == 1);
      for (const float frac : {0.0f, 0.5f, 1.0f})
        for (int k = 0; k < 16; ++k)
          for (const float d : {near * 1.001f, 0.5f, 3.0f, far * 0.999f}) {
            // Distance d along the ray (a sphere cap: the cone "up to range").
            const glm::vec3 p = pos + d * cone_direction(axis, frac * outer, 2.0f * kPi * static_cast<float>(k) / 16.0f);
            float w = 0.0f;
            const glm::vec3 n = ndc_of(s.view_proj[0], p, &w);
            if (glm::dot(p - pos, glm::normalize(axis)) < near) continue;  // in front of the near plane: clipped by design
            CAPTURE(outer_deg, axis.x, axis.y, axis.z, frac, k, d);
            CHECK(w > 0.0f);
            CHECK(std::abs(n.x) <= margin);
            CHECK(std::abs(n.y) <= margin);
            CHECK(n.z >= -1.0f);
            CHECK(n.z <= 1.0f);
            worst_xy = std::max({worst_xy, std::abs(n.x), std::abs(n.y)});
          }
    }
  }
  INFO("largest |ndc xy| of a cone point: " << worst_xy << " (limit " << margin << ")");
  CHECK(worst_xy > 0.9f * margin);  // the fit is tight: the rim reaches the border region
}

TEST_CASE("the six cube faces cover every direction exactly once, and shadow_cube_face names that face",
          "[null][shadow][fit]") {
  const glm::vec3 pos(-3.0f, 2.0f, 5.0f);
  const PerspectiveShadow s = cube_shadow(pos, 0.05f, 40.0f, 512);
  REQUIRE(s.faces == 6);
  std::vector<glm::vec3> dirs = sphere_directions(20000);
  for (const glm::vec3 a : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}) {
    dirs.push_back(a);
    dirs.push_back(-a);
  }
  int strict = 0;
  for (const glm::vec3& d : dirs) {
    const glm::vec3 p = pos + 7.0f * d;
    int inside = 0, inside_loose = 0;
    for (int f = 0; f < 6; ++f) {
      float w = 0.0f;
      const glm::vec3 n = ndc_of(s.view_proj[static_cast<std::size_t>(f)], p, &w);
      if (w > 0.0f && std::abs(n.x) <= 1.0f && std::abs(n.y) <= 1.0f) ++inside;
      if (w > 0.0f && std::abs(n.x) <= 1.0f + 1e-5f && std::abs(n.y) <= 1.0f + 1e-5f) ++inside_loose;
    }
    const glm::vec3 a = glm::abs(d);
    const float top = std::max({a.x, a.y, a.z});
    const float second = a.x + a.y + a.z - top - std::min({a.x, a.y, a.z});
    const int face = shadow_cube_face(d);
    float w = 0.0f;
    const glm::vec3 n = ndc_of(s.view_proj[static_cast<std::size_t>(face)], p, &w);
    CAPTURE(d.x, d.y, d.z, face);
    CHECK(w > 0.0f);
    CHECK(std::abs(n.x) <= 1.0f + 1e-5f);  // the chosen face holds the direction
    CHECK(std::abs(n.y) <= 1.0f + 1e-5f);
    CHECK(inside_loose >= 1);
    if (top - second > 1e-3f) {  // away from the face boundaries (a null set), exactly one face
      CHECK(inside == 1);
      ++strict;
    }
  }
  CHECK(strict > 19000);
}

TEST_CASE("practical splits: uniform at lambda 0, logarithmic at lambda 1, from near to far, increasing",
          "[null][shadow][fit]") {
  const float n = 0.1f, f = 100.0f;
  for (std::uint32_t count : {2u, 3u, 4u})
    for (std::uint32_t i = 0; i <= count; ++i) {
      const double t = static_cast<double>(i) / count;
      CHECK(practical_split(n, f, i, count, 0.0f) == Approx(n + (f - n) * t).epsilon(1e-6));
      CHECK(practical_split(n, f, i, count, 1.0f) == Approx(n * std::pow(f / n, t)).epsilon(1e-5));
      if (i > 0) CHECK(practical_split(n, f, i, count, 0.75f) > practical_split(n, f, i - 1, count, 0.75f));
    }
  CHECK(practical_split(n, f, 0, 4, kCascadeLambda) == Approx(n));
  CHECK(practical_split(n, f, 4, 4, kCascadeLambda) == Approx(f));
}

TEST_CASE("cascades cover their view-frustum slices and every caster of the scene, in order from near to far",
          "[null][shadow][fit]") {
  // Cameras looking along, across and down onto a 60 m scene; lights from overhead (the up-vector
  // switch), low and slanted.
  const WorldBounds scene = box({-30.0f, -1.0f, -30.0f}, {30.0f, 12.0f, 30.0f});
  const std::uint32_t res = 1024;
  for (const CameraView& cam : {make_camera({0, 2, 25}, {0, 2, 0}), make_camera({-20, 8, -20}, {10, 0, 5}),
                                make_camera({3, 40, 3}, {0, 0, 0}), make_camera({0, 1.7f, 0}, {5, 1.7f, 1}, 0.05f, 30.0f)}) {
    for (const glm::vec3 dir : {glm::vec3(0, -1, 0), glm::vec3(0.2f, -0.3f, 0.93f), glm::vec3(-0.6f, -0.6f, -0.5f)}) {
      const CascadeShadow c = directional_cascades(cam, glm::normalize(dir), scene, res, BRUME_SHADOW_CASCADES, kCascadeLambda);
      REQUIRE(c.count == BRUME_SHADOW_CASCADES);
      float begin = cam.near_m;
      for (std::uint32_t i = 0; i < c.count; ++i) {
        CAPTURE(i, dir.x, dir.y, dir.z);
        CHECK(c.split_far_m[i] > begin);
        if (i > 0) CHECK(c.texel_m[i] >= c.texel_m[i - 1]);
        for (const glm::vec3& p : frustum_slice_corners(cam, begin, c.split_far_m[i])) {
          const glm::vec3 n = ndc_of(c.view_proj[i], p);
          CHECK(std::abs(n.x) <= 1.0f);
          CHECK(std::abs(n.y) <= 1.0f);
          CHECK(std::abs(n.z) <= 1.0f);
        }
        // Every caster between the light and the slice is in the depth range: the scene's corners.
        for (int k = 0; k < 8; ++k) {
          const glm::vec3 corner((k & 1) ? scene.max.x : scene.min.x, (k & 2) ? scene.max.y : scene.min.y,
                                 (k & 4) ? scene.max.z : scene.min.z);
          CHECK(std::abs(ndc_of(c.view_proj[i], corner).z) <= 1.0f);
        }
        begin = c.split_far_m[i];
      }
      // The last slice ends at the camera's far plane or at the scene's deepest point, whichever is nearer.
      CHECK(c.split_far_m[c.count - 1] <= cam.far_m * (1.0f + 1e-6f));
    }
  }
}

TEST_CASE("moving or turning the camera by a fraction of a texel leaves each cascade's texel grid fixed",
          "[null][shadow][fit]") {
  // A world point's texel coordinate (ndc/2 + 1/2) * resolution may change by whole texels only:
  // its fractional part and the texel size stay put, so the map does not shimmer.
  const WorldBounds scene = box({-30.0f, -1.0f, -30.0f}, {30.0f, 12.0f, 30.0f});
  const std::uint32_t res = 512;
  const glm::vec3 dir = glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f));
  const glm::vec3 eye(1.0f, 3.0f, 20.0f), target(0.0f, 1.0f, 0.0f);
  const CascadeShadow a = directional_cascades(make_camera(eye, target), dir, scene, res, BRUME_SHADOW_CASCADES, kCascadeLambda);
  const float t0 = a.texel_m[0];
  const std::vector<std::pair<glm::vec3, glm::vec3>> moves = {
      {eye + glm::vec3(0.3f * t0, 0, 0), target + glm::vec3(0.3f * t0, 0, 0)},
      {eye + glm::vec3(0, 0.45f * t0, -0.2f * t0), target + glm::vec3(0, 0.45f * t0, -0.2f * t0)},
      {eye + glm::vec3(2.7f * t0, 0, 0), target + glm::vec3(2.7f * t0, 0, 0)},  // several texels
      {eye, target + glm::vec3(0.02f, 0, 0)}};                                   // a slight turn
  const std::vector<glm::vec3> probes = {{0, 0, 0}, {5.3f, 0.2f, -7.1f}, {-12.0f, 4.0f, 3.3f}, {1.0f, 9.0f, 1.0f}};
  for (const auto& [e, t] : moves) {
    const CascadeShadow b = directional_cascades(make_camera(e, t), dir, scene, res, BRUME_SHADOW_CASCADES, kCascadeLambda);
    for (std::uint32_t i = 0; i < a.count; ++i) {
      CAPTURE(i, e.x, e.y, e.z);
      CHECK(b.texel_m[i] == a.texel_m[i]);
      for (const glm::vec3& p : probes) {
        const glm::vec2 ta = (glm::vec2(ndc_of(a.view_proj[i], p)) * 0.5f + 0.5f) * static_cast<float>(res);
        const glm::vec2 tb = (glm::vec2(ndc_of(b.view_proj[i], p)) * 0.5f + 0.5f) * static_cast<float>(res);
        const glm::vec2 shift = tb - ta;
        CHECK(std::abs(shift.x - std::round(shift.x)) < 2e-3f);
        CHECK(std::abs(shift.y - std::round(shift.y)) < 2e-3f);
      }
    }
  }
}

TEST_CASE("an unbounded light's far plane reaches the scene's farthest corner; near is a fixed fraction of it",
          "[null][shadow][fit]") {
  const WorldBounds scene = box({-1.0f, 0.0f, -2.0f}, {3.0f, 4.0f, 2.0f});
  CHECK(shadow_far_m({0, 0, 0}, 7.5f, scene) == 7.5f);  // a range is the far plane
  CHECK(shadow_far_m({0, 0, 0}, 0.0f, scene) == Approx(std::sqrt(9.0f + 16.0f + 4.0f)));
  CHECK(shadow_far_m({0, 0, 0}, 0.0f, WorldBounds{}) == 1.0f);
  CHECK(shadow_near_m(100.0f) == Approx(100.0f / kShadowNearRatio));
  CHECK(shadow_near_m(1.0f) == kShadowMinNear_m);
}

TEST_CASE("world bounds of a transformed box hold its eight transformed corners", "[null][shadow][fit]") {
  const WorldBounds local = box({-1.0f, -2.0f, -0.5f}, {1.0f, 2.0f, 0.5f});
  const glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0)), 0.5f * kPi, glm::vec3(0, 0, 1));
  WorldBounds w;
  w.add_transformed(local, m);
  // A quarter turn about z swaps the x and y extents; then the box moves 10 m along x.
  CHECK(w.min.x == Approx(8.0f));
  CHECK(w.max.x == Approx(12.0f));
  CHECK(w.min.y == Approx(-1.0f));
  CHECK(w.max.y == Approx(1.0f));
  CHECK(w.min.z == Approx(-0.5f));
  CHECK(w.max.z == Approx(0.5f));
  WorldBounds e;
  e.add_transformed(WorldBounds{}, m);
  CHECK(e.empty());
}

TEST_CASE("a box outside one plane of a face's clip volume is skipped; one reaching into it is not",
          "[null][shadow][fit]") {
  // A spot face looking down -y from 10 m with a 30-degree half-angle, depth 0.1 .. 20 m.
  const PerspectiveShadow s = spot_shadow({0, 10, 0}, {0, -1, 0}, std::cos(0.5236f), 0.1f, 20.0f, 256);
  const glm::mat4& vp = s.view_proj[0];
  CHECK_FALSE(outside_clip_volume(vp, box({-1, 0, -1}, {1, 1, 1})));      // under the light
  CHECK(outside_clip_volume(vp, box({30, 0, -1}, {32, 1, 1})));            // far to the side
  CHECK(outside_clip_volume(vp, box({-1, 11, -1}, {1, 12, 1})));           // behind the light
  CHECK(outside_clip_volume(vp, box({-1, -15, -1}, {1, -12, 1})));         // beyond the far plane
  CHECK_FALSE(outside_clip_volume(vp, box({5, 0, -1}, {30, 1, 1})));      // straddling the side plane
  CHECK_FALSE(outside_clip_volume(vp, box({-50, -1, -50}, {50, 0, 50})));  // the ground under everything
  CHECK(outside_clip_volume(vp, WorldBounds{}));                            // nothing
}

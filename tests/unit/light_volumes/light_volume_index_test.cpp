// The indexed light-volume draw names the same triangles as the vertex-id draw, and the face culling
// never drops a face whose volume reaches the view pyramid (brute force over sampled points).
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "brume/light_volumes/light_volume_draw.hpp"
#include "brume/math/rng.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
using namespace brume::light_volumes::test;

TEST_CASE("The index buffer names light_volume_corner's corners, every node once at least", "[null]") {
  for (const int nodes : {2, 3, 5, 17, 130})
    for (const bool ortho : {false, true})
      for (const bool flip : {false, true}) {
        INFO("nodes " << nodes << (ortho ? " orthographic" : " perspective") << (flip ? " flipped" : ""));
        const std::vector<std::uint32_t> idx = light_volume_indices(nodes, ortho, flip);
        REQUIRE(idx.size() == static_cast<std::size_t>(light_volume_vertex_count(nodes, ortho)));
        const int count = light_volume_node_count(nodes, ortho);
        std::vector<int> used(static_cast<std::size_t>(count), 0);
        int mismatches = 0;
        for (std::size_t k = 0; k < idx.size(); ++k) {
          REQUIRE(idx[k] < static_cast<std::uint32_t>(count));
          ++used[idx[k]];
          const LightVolumeCorner want = light_volume_corner(static_cast<int>(k), nodes, ortho, flip);
          const LightVolumeCorner got = light_volume_node(static_cast<int>(idx[k]), nodes, ortho);
          const bool same = got.kind == want.kind && (want.kind == CornerKind::apex || (got.i == want.i && got.j == want.j));
          mismatches += same ? 0 : 1;
        }
        CHECK(mismatches == 0);
        // No vertex id is shaded for nothing (the null device shades the ids' dense range).
        int unused = 0;
        for (const int u : used) unused += u == 0 ? 1 : 0;
        CHECK(unused == 0);
        // A surface node inside the grid is a corner of six triangles: shaded once instead of six times.
        if (nodes >= 3) CHECK(used[static_cast<std::size_t>(nodes + 1)] == 6);
      }
}

namespace {

// Whether any of `samples` points of the face's volume (the apex's pyramid over the frustum for a
// perspective face, the box for an orthographic one) lies in the camera's pyramid |x|, |y| <= w.
bool some_point_in_view(const glm::mat4& face_vp, bool ortho, const glm::mat4& cam_vp, brume::math::Rng& rng, int samples) {
  const glm::dmat4 inv = glm::inverse(glm::dmat4(face_vp));
  const glm::dvec4 a = inv * glm::dvec4(0.0, 0.0, 1.0, 0.0);
  const glm::dvec3 apex = glm::dvec3(a) / a.w;
  for (int s = 0; s < samples; ++s) {
    const glm::dvec4 q = inv * glm::dvec4(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), 1.0);
    glm::dvec3 p = glm::dvec3(q) / q.w;
    if (!ortho) p = apex + rng.uniform() * (p - apex);
    const glm::dvec4 c = glm::dmat4(cam_vp) * glm::dvec4(p, 1.0);
    if (std::abs(c.x) <= c.w && std::abs(c.y) <= c.w) return true;
  }
  return false;
}

glm::vec3 random_unit(brume::math::Rng& rng) {
  for (;;) {
    const glm::vec3 v(static_cast<float>(rng.uniform(-1.0, 1.0)), static_cast<float>(rng.uniform(-1.0, 1.0)),
                      static_cast<float>(rng.uniform(-1.0, 1.0)));
    const float l = glm::length(v);
    if (l > 0.1f && l <= 1.0f) return v / l;
  }
}

}  // namespace

TEST_CASE("Face culling keeps every face with a point in the view pyramid, and culls some", "[null]") {
  brume::math::Rng rng(0x11u);
  int culled = 0, kept_visible = 0, configs = 0;
  for (int n = 0; n < 400; ++n) {
    const bool ortho = n % 2 == 1;
    const glm::vec3 pos(static_cast<float>(rng.uniform(-20.0, 20.0)), static_cast<float>(rng.uniform(-5.0, 15.0)),
                        static_cast<float>(rng.uniform(-20.0, 20.0)));
    const glm::vec3 dir = random_unit(rng);
    const glm::mat4 face = ortho ? ortho_view_proj(pos, dir, static_cast<float>(rng.uniform(1.0, 10.0)), 0.0f,
                                                   static_cast<float>(rng.uniform(5.0, 40.0)))
                                 : spot_view_proj(pos, dir, static_cast<float>(rng.uniform(0.1, 1.0)), 0.05f,
                                                  static_cast<float>(rng.uniform(5.0, 40.0)));
    const glm::vec3 eye(static_cast<float>(rng.uniform(-10.0, 10.0)), 1.5f, static_cast<float>(rng.uniform(-10.0, 10.0)));
    const glm::vec3 look = random_unit(rng);
    const glm::mat4 cam = glm::perspective(glm::radians(static_cast<float>(rng.uniform(30.0, 100.0))), 16.0f / 9.0f, 0.1f, 200.0f) *
                          glm::lookAt(eye, eye + look, std::abs(look.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0));
    const bool keep = face_volume_reaches_view(glm::mat4(glm::inverse(glm::dmat4(face))), ortho, cam);
    const bool visible = some_point_in_view(face, ortho, cam, rng, 4000);
    ++configs;
    INFO("config " << n);
    if (visible) CHECK(keep);
    culled += keep ? 0 : 1;
    kept_visible += keep && visible ? 1 : 0;
  }
  WARN("face culling: " << culled << " of " << configs << " random faces culled, " << kept_visible
                        << " kept with a sampled point in view");
  CHECK(culled > configs / 10);
  CHECK(kept_visible > configs / 10);
}

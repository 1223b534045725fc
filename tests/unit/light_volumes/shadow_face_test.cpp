// ShadowFace from a ShadowRecord: the tile layout of shadow_maps.hpp, and faces of the engine's own spot and cube matrices.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/shadow_face.hpp"
#include "brume/math/rng.hpp"
#include "brume/render/shadow_fit.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
using namespace brume::light_volumes::test;

namespace {

// A value that names its texel: layer, x, y of a size x size array, scaled into [0, 1].
float code_of(std::uint32_t layer, std::uint32_t x, std::uint32_t y) {
  return static_cast<float>((layer * 64 + y) * 64 + x) / (4.0f * 64.0f * 64.0f);
}

}  // namespace

TEST_CASE("Faces are cut from their tiles: (size / r)^2 per layer, row by row from the bottom, from layer extent.w", "[null]") {
  // r = 16 in a 32 x 32 array: 4 tiles per layer. Faces 0..5 of a cube whose first tile is 3 on layer 1:
  // tiles 3 (layer 1, top right), then 4..7 -> layer 2 tiles 0..3, 8 -> layer 3 tile 0.
  const std::uint32_t size = 32, r = 16;
  std::vector<float> layers(4 * size * size);
  for (std::uint32_t l = 0; l < 4; ++l)
    for (std::uint32_t y = 0; y < size; ++y)
      for (std::uint32_t x = 0; x < size; ++x) layers[(l * size + y) * size + x] = code_of(l, x, y);
  brume::render::ShadowRecord rec{};
  const auto cube = brume::render::cube_shadow(glm::vec3(1.0f, 2.0f, 3.0f), 0.05f, 20.0f, r);
  for (int f = 0; f < 6; ++f) rec.view_proj[f] = cube.view_proj[static_cast<std::size_t>(f)];
  rec.light = glm::vec4(1.0f, 2.0f, 3.0f, 0.0f);
  rec.extent = glm::vec4(static_cast<float>(r), static_cast<float>(r) / size, 1.0f / size, 1.0f);
  rec.info = glm::ivec4(0, BRUME_SHADOW_POINT, 6, 3);
  struct Want {
    std::uint32_t layer, x0, y0;
  };
  const Want want[6] = {{1, 16, 16}, {2, 0, 0}, {2, 16, 0}, {2, 0, 16}, {2, 16, 16}, {3, 0, 0}};
  for (int f = 0; f < 6; ++f) {
    auto face = shadow_face_from_record(rec, f, layers, size, "rec");
    REQUIRE(face.ok());
    CHECK_FALSE(face->orthographic);
    const Want& w = want[f];
    INFO("face " << f);
    CHECK(face->depth[0] == code_of(w.layer, w.x0, w.y0));
    CHECK(face->depth[5 * r + 7] == code_of(w.layer, w.x0 + 7, w.y0 + 5));
    CHECK(face->depth[r * r - 1] == code_of(w.layer, w.x0 + r - 1, w.y0 + r - 1));
  }
  const int code = static_cast<int>(LightVolumesErrc::bad_shadow_face);
  CHECK(shadow_face_from_record(rec, 6, layers, size, "rec").error().code == code);  // only 6 faces
  CHECK(shadow_face_from_record(rec, 5, std::span(layers).first(3 * size * size), size, "rec").error().code == code);
  CHECK(shadow_face_from_record(rec, 0, layers, 24, "rec").error().code == code);  // 16 does not tile 24
}

TEST_CASE("render::spot_shadow's face: unoccluded, a ray's lit interval is the ray in its frustum", "[null]") {
  const glm::vec3 pos(-1.0f, 4.0f, 2.0f), dir(0.2f, -1.0f, -0.1f);
  const std::uint32_t r = 64;
  const auto spot = brume::render::spot_shadow(pos, dir, std::cos(0.5f), 0.02f, 15.0f, r);
  auto face = make_shadow_face(spot.view_proj[0], r, std::vector<float>(r * r, 1.0f), false, glm::dvec3(pos), "spot");
  REQUIRE(face.ok());
  const LightVolumeMesh mesh = build_light_volume_mesh(*face);
  const double lo = centre_ndc(0, r), hi = centre_ndc(r - 1, r);
  const auto planes = clip_box_planes(spot.view_proj[0], lo, hi, lo, hi, -std::numeric_limits<double>::infinity(), 1.0);
  brume::math::Rng rng(64);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    const glm::dvec3 eye = glm::dvec3(pos) + glm::dvec3(rng.uniform(-6.0, 6.0), rng.uniform(-12.0, 1.0), rng.uniform(-6.0, 6.0));
    const glm::dvec3 d = glm::normalize(glm::dvec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
    const Span want = clip_to_planes(planes, eye, d);
    const auto got = lit_intervals(mesh, eye, d);
    INFO("ray " << i);
    if (want.empty()) {
      CHECK(got.empty());
      continue;
    }
    REQUIRE(got.size() == 1);
    CHECK(std::abs(got[0].a - want.lo) <= 1e-9 / want.lo_cos);
    CHECK(std::abs(got[0].b - want.hi) <= 1e-9 / want.hi_cos);
    ++hits;
  }
  CHECK(hits > 30);
}

TEST_CASE("A point light's six unoccluded cube faces: each point of the far cube lies in exactly its face's volume", "[null]") {
  // render::cube_shadow's faces are 90-degree pyramids to a far plane `far` m along ±x, ±y, ±z: together
  // the cube |p − light|_inf <= far. Each mesh covers its texel centres' square, so a point belongs to
  // the face of its major axis unless it lies in the half-texel seam band at a face border
  // (ndc beyond 1 − 1/r), where it belongs to none. Points off the band by 1e-6 are skipped.
  const glm::vec3 light(0.5f, 1.5f, -2.0f);
  const std::uint32_t r = 16;
  const float far = 6.0f;
  const auto cube = brume::render::cube_shadow(light, 0.05f, far, r);
  std::vector<LightVolumeMesh> meshes;
  std::vector<ShadowFace> faces;
  for (std::size_t f = 0; f < 6; ++f) {
    auto face = make_shadow_face(cube.view_proj[f], r, std::vector<float>(r * r, 1.0f), false, glm::dvec3(light), "cube");
    REQUIRE(face.ok());
    meshes.push_back(build_light_volume_mesh(*face));
    faces.push_back(std::move(*face));
  }
  brume::math::Rng rng(6);
  const double band = 1.0 - 1.0 / r;
  int in_face = 0, in_seam = 0;
  for (int i = 0; i < 60; ++i) {
    const glm::dvec3 eye = glm::dvec3(light) + glm::dvec3(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
    const glm::dvec3 d = glm::normalize(glm::dvec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
    std::vector<std::vector<LitInterval>> lit;
    for (const LightVolumeMesh& m : meshes) lit.push_back(lit_intervals(m, eye, d));
    for (int k = 0; k < 2000; ++k) {
      const double x = 15.0 * (k + 0.5) / 2000.0;
      const glm::dvec3 p = eye + x * d, q = p - glm::dvec3(light);
      const glm::dvec3 aq = glm::abs(q);
      const double major = std::max({aq.x, aq.y, aq.z});
      if (std::abs(major - far) < 1e-6) continue;
      int members = 0, member = -1;
      for (int f = 0; f < 6; ++f)
        for (const LitInterval& l : lit[static_cast<std::size_t>(f)])
          if (x > l.a && x < l.b) {
            ++members;
            member = f;
          }
      if (major > far) {
        if (members != 0) FAIL("ray " << i << " x " << x << ": outside the far cube but in face " << member);
        continue;
      }
      // The major axis picks the face (+X -X +Y -Y +Z -Z); the face's own ndc says whether p is in the seam band.
      const int axis = aq.x >= aq.y && aq.x >= aq.z ? 0 : (aq.y >= aq.z ? 1 : 2);
      const int face = 2 * axis + (q[axis] < 0.0 ? 1 : 0);
      const glm::dvec4 c = face_coordinates(faces[static_cast<std::size_t>(face)], p);
      const double nx = 2.0 * c.x / r - 1.0, ny = 2.0 * c.y / r - 1.0;
      const double edge = std::max(std::abs(nx), std::abs(ny));
      if (std::abs(edge - band) < 1e-6) continue;
      if (edge < band) {
        if (members != 1 || member != face) FAIL("ray " << i << " x " << x << ": face " << face << ", in " << members << " volumes");
        ++in_face;
      } else {
        if (members != 0) FAIL("ray " << i << " x " << x << ": in the seam band but in face " << member);
        ++in_seam;
      }
    }
  }
  CHECK(in_face > 20000);
  CHECK(in_seam > 100);
}

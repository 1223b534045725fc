// The light-volume mesh against closed forms: an unoccluded spot / orthographic face is its frustum, an occluding quad its shadow box.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/math/rng.hpp"
#include "light_volumes_test_support.hpp"

using namespace brume::light_volumes;
using namespace brume::light_volumes::test;

namespace {

constexpr std::uint32_t kRes = 32;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct FaceSetup {
  glm::mat4 vp;
  bool ortho;
  glm::dvec3 light;
  glm::dvec3 forward;  // the face's axis (unit), the light's travel direction for ortho
};

FaceSetup spot_setup() {
  const glm::vec3 pos(0.3f, 2.0f, -0.5f), dir(0.1f, -1.0f, 0.2f);
  return {spot_view_proj(pos, dir, 0.6f, 0.05f, 12.0f), false, glm::dvec3(pos), glm::normalize(glm::dvec3(dir))};
}

FaceSetup ortho_setup() {
  const glm::vec3 centre(0.0f, 10.0f, 0.0f), travel(0.2f, -1.0f, 0.1f);
  return {ortho_view_proj(centre, travel, 5.0f, 0.0f, 20.0f), true, glm::dvec3(centre), glm::normalize(glm::dvec3(travel))};
}

ShadowFace face_of(const FaceSetup& s, const std::vector<float>& depth) {
  auto f = make_shadow_face(s.vp, kRes, depth, s.ortho, s.light, "test");
  REQUIRE(f.ok());
  return *f;
}

bool inside(const std::vector<LitInterval>& lit, double x) {
  for (const LitInterval& l : lit)
    if (x >= l.a && x <= l.b) return true;
  return false;
}

double near_z(const FaceSetup& s) { return s.ortho ? 0.0 : -kInf; }

// The texel-centre square of the face, from the light (or the near plane) to window depth 1.
std::vector<glm::dvec4> frustum_planes(const FaceSetup& s) {
  const double lo = centre_ndc(0, kRes), hi = centre_ndc(kRes - 1, kRes);
  return clip_box_planes(s.vp, lo, hi, lo, hi, near_z(s), 1.0);
}

// Random rays around the face: eyes in a box around the light, inside and outside the volume.
void random_ray(brume::math::Rng& rng, const FaceSetup& s, glm::dvec3& eye, glm::dvec3& dir) {
  eye = s.light + s.forward * rng.uniform(-1.0, 12.0) +
        glm::dvec3(rng.uniform(-6.0, 6.0), rng.uniform(-2.0, 2.0), rng.uniform(-6.0, 6.0));
  dir = glm::normalize(glm::dvec3(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
}

}  // namespace

TEST_CASE("Unoccluded faces: the mesh encloses the frustum's volume (closed form)", "[null]") {
  const std::vector<float> far(kRes * kRes, 1.0f);
  // Spot: a pyramid from the light to the far plane (12 m) over the texel centres' square, side
  // 2 far tan_half (1 − 1/r). Ortho: a box (2 half (1 − 1/r))² x 20 m. The matrices are float, and
  // the perspective far plane lies at B / (A + 1) with A + 1 = −2 near / (far − near) = −0.008 held
  // in float: its distance (and the pyramid's volume) is good to 1e-7 / 0.008 ~ 1e-5 x 3. Bound 5e-5.
  const double side_spot = 2.0 * 12.0 * double{0.6f} * (1.0 - 1.0 / kRes);
  const LightVolumeMesh spot = build_light_volume_mesh(face_of(spot_setup(), far));
  CHECK(enclosed_volume(spot) == Approx(side_spot * side_spot * 12.0 / 3.0).epsilon(5e-5));
  const double side_box = 2.0 * 5.0 * (1.0 - 1.0 / kRes);
  const LightVolumeMesh box = build_light_volume_mesh(face_of(ortho_setup(), far));
  CHECK(enclosed_volume(box) == Approx(side_box * side_box * 20.0).epsilon(1e-5));
  CHECK(spot.triangles.size() == 2 * (kRes - 1) * (kRes - 1) + 4 * (kRes - 1));
  CHECK(box.triangles.size() == 2 * (kRes - 1) * (kRes - 1) + 8 * (kRes - 1) + 2);
}

TEST_CASE("Unoccluded faces: every ray's lit interval is the ray in the frustum (half-space clipping)", "[null]") {
  const std::vector<float> far(kRes * kRes, 1.0f);
  for (const FaceSetup& s : {spot_setup(), ortho_setup()}) {
    const LightVolumeMesh mesh = build_light_volume_mesh(face_of(s, far));
    const auto planes = frustum_planes(s);
    brume::math::Rng rng(s.ortho ? 21 : 12);
    int hit = 0, eye_inside = 0;
    for (int i = 0; i < 400; ++i) {
      glm::dvec3 eye, dir;
      random_ray(rng, s, eye, dir);
      const Span want = clip_to_planes(planes, eye, dir);
      const auto got = lit_intervals(mesh, eye, dir);
      INFO((s.ortho ? "ortho" : "spot") << " ray " << i);
      if (want.empty()) {
        CHECK(got.empty());
        continue;
      }
      REQUIRE(got.size() == 1);
      // Both from the same double matrix: rounding of the inverse and of the intersection only,
      // ~1e-10 m of position, which a ray at angle acos(c) to a face's normal turns into 1e-10 / c along it.
      CHECK(std::abs(got[0].a - want.lo) <= 1e-9 / want.lo_cos);
      CHECK(std::abs(got[0].b - want.hi) <= 1e-9 / want.hi_cos);
      ++hit;
      eye_inside += want.lo == 0.0 ? 1 : 0;
    }
    CHECK(hit > 40);
    CHECK(eye_inside > 10);  // rays from inside the volume start lit at the eye
  }
}

TEST_CASE("A single occluding quad: the mesh's shadow lies between the quad's shadow boxes shrunk and grown by a texel", "[null]") {
  // Texels [i0, i1] x [j0, j1] hold the quad's depth zq, the rest the far plane. The mesh's surface
  // is flat at zq over the inner texel centres' square and at the far plane outside the outer one
  // (one texel more each side); between them it is the skirt from one texel centre to the next.
  // So: points in the frustum outside the grown box are lit, points in the shrunk box unlit.
  const std::uint32_t i0 = 9, i1 = 20, j0 = 5, j1 = 14;
  for (const FaceSetup& s : {spot_setup(), ortho_setup()}) {
    const float zq = static_cast<float>(window_depth(s.vp, s.light + (s.ortho ? 9.0 : 4.0) * s.forward));
    std::vector<float> depth(kRes * kRes, 1.0f);
    for (std::uint32_t j = j0; j <= j1; ++j)
      for (std::uint32_t i = i0; i <= i1; ++i) depth[j * kRes + i] = zq;
    const LightVolumeMesh mesh = build_light_volume_mesh(face_of(s, depth));
    const auto frustum = frustum_planes(s);
    const auto inner = clip_box_planes(s.vp, centre_ndc(i0, kRes), centre_ndc(i1, kRes), centre_ndc(j0, kRes),
                                       centre_ndc(j1, kRes), zq, 1.0);
    const auto outer = clip_box_planes(s.vp, centre_ndc(i0 - 1, kRes), centre_ndc(i1 + 1, kRes),
                                       centre_ndc(j0 - 1, kRes), centre_ndc(j1 + 1, kRes), zq, 1.0);
    brume::math::Rng rng(s.ortho ? 5 : 6);
    int shadowed_rays = 0, checked = 0;
    for (int i = 0; i < 600; ++i) {
      glm::dvec3 eye, dir;
      random_ray(rng, s, eye, dir);
      const auto lit = lit_intervals(mesh, eye, dir);
      const Span f = clip_to_planes(frustum, eye, dir), in = clip_to_planes(inner, eye, dir),
                 out = clip_to_planes(outer, eye, dir);
      if (!in.empty() && !f.empty()) ++shadowed_rays;
      auto near_edge = [](double x, const Span& sp) {
        return !sp.empty() && (std::abs(x - sp.lo) < 1e-6 || std::abs(x - sp.hi) < 1e-6);
      };
      for (int k = 0; k <= 2000; ++k) {
        const double x = 30.0 * k / 2000.0;
        if (near_edge(x, f) || near_edge(x, in) || near_edge(x, out)) continue;
        const bool in_f = !f.empty() && x > f.lo && x < f.hi;
        const bool in_in = !in.empty() && x > in.lo && x < in.hi;
        const bool in_out = !out.empty() && x > out.lo && x < out.hi;
        const bool wrong = (in_f && !in_out && !inside(lit, x)) || ((!in_f || in_in) && inside(lit, x));
        if (wrong) FAIL((s.ortho ? "ortho" : "spot") << " ray " << i << " x " << x << " lit " << inside(lit, x));
        ++checked;
      }
    }
    CHECK(shadowed_rays > 25);
    CHECK(checked > 1000000);
  }
}

TEST_CASE("A ray through the middle of the quad's shadow leaves the light exactly at the quad's plane", "[null]") {
  for (const FaceSetup& s : {spot_setup(), ortho_setup()}) {
    const double dist = s.ortho ? 9.0 : 4.0;
    const float zq = static_cast<float>(window_depth(s.vp, s.light + dist * s.forward));
    std::vector<float> depth(kRes * kRes, 1.0f);
    for (std::uint32_t j = 8; j < 24; ++j)
      for (std::uint32_t i = 8; i < 24; ++i) depth[j * kRes + i] = zq;
    const LightVolumeMesh mesh = build_light_volume_mesh(face_of(s, depth));
    // From 1 m along the axis, slanting a little, through the quad's plane near the axis.
    const glm::dvec3 eye = s.light + 1.0 * s.forward;
    const glm::dvec3 dir = glm::normalize(s.forward + glm::dvec3(0.031, 0.017, -0.023));
    const auto lit = lit_intervals(mesh, eye, dir);
    const auto planes = clip_box_planes(s.vp, -1.0, 1.0, -1.0, 1.0, near_z(s), zq);
    const Span want = clip_to_planes(planes, eye, dir);
    REQUIRE(lit.size() == 1);
    CHECK(lit[0].a == 0.0);  // the eye is inside the volume
    CHECK(std::abs(lit[0].b - want.hi) <= 1e-9 / want.hi_cos);
  }
}

TEST_CASE("lit_intervals cut at the scene depth; a surface at the eye leaves nothing", "[null]") {
  const FaceSetup s = spot_setup();
  const LightVolumeMesh mesh = build_light_volume_mesh(face_of(s, std::vector<float>(kRes * kRes, 1.0f)));
  const glm::dvec3 eye = s.light + 1.0 * s.forward;
  const auto all = lit_intervals(mesh, eye, s.forward);
  REQUIRE(all.size() == 1);
  CHECK(all[0].b == Approx(11.0).epsilon(1e-5));  // the far plane 12 m from the light along the axis
  const auto cut = lit_intervals(mesh, eye, s.forward, 3.0);
  REQUIRE(cut.size() == 1);
  CHECK(cut[0].b == 3.0);
  CHECK(lit_intervals(mesh, eye, s.forward, 0.0).empty());
}

TEST_CASE("Bad shadow faces are rejected naming the texel or field", "[null]") {
  const FaceSetup s = spot_setup();
  std::vector<float> depth(kRes * kRes, 1.0f);
  const int code = static_cast<int>(LightVolumesErrc::bad_shadow_face);
  CHECK(make_shadow_face(s.vp, kRes, std::vector<float>(10, 1.0f), false, s.light, "f").error().code == code);
  CHECK(make_shadow_face(s.vp, 1, std::vector<float>(1, 1.0f), false, s.light, "f").error().code == code);
  depth[3 * kRes + 7] = 1.5f;
  const auto bad = make_shadow_face(s.vp, kRes, depth, false, s.light, "f");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("texel 7, 3") != std::string::npos);
  depth[3 * kRes + 7] = std::numeric_limits<float>::quiet_NaN();
  CHECK(make_shadow_face(s.vp, kRes, depth, false, s.light, "f").error().code == code);
  depth[3 * kRes + 7] = 0.5f;
  CHECK(make_shadow_face(glm::mat4(0.0f), kRes, depth, false, s.light, "f").error().code == code);
  // A light that is not the face's centre of projection.
  CHECK(make_shadow_face(s.vp, kRes, depth, false, s.light + glm::dvec3(1.0, 0.0, 0.0), "f").error().code == code);
}

TEST_CASE("Degenerate faces: r = 2 is its frustum; depth 0 everywhere leaves only the apex side of the near plane", "[null]") {
  // r = 2: two surface triangles and four sides, still the frustum of its (two) texel centres.
  const FaceSetup s = spot_setup();
  auto f2 = make_shadow_face(s.vp, 2, std::vector<float>(4, 1.0f), false, s.light, "r2");
  REQUIRE(f2.ok());
  const LightVolumeMesh m2 = build_light_volume_mesh(*f2);
  CHECK(m2.triangles.size() == 2 + 4);
  const auto planes = clip_box_planes(s.vp, centre_ndc(0, 2), centre_ndc(1, 2), centre_ndc(0, 2), centre_ndc(1, 2),
                                      -kInf, 1.0);
  brume::math::Rng rng(2);
  int hits = 0;
  for (int i = 0; i < 200; ++i) {
    glm::dvec3 eye, dir;
    random_ray(rng, s, eye, dir);
    const Span want = clip_to_planes(planes, eye, dir);
    const auto got = lit_intervals(m2, eye, dir);
    if (want.empty()) {
      CHECK(got.empty());
      continue;
    }
    REQUIRE(got.size() == 1);
    CHECK(std::abs(got[0].a - want.lo) <= 1e-9 / want.lo_cos);
    CHECK(std::abs(got[0].b - want.hi) <= 1e-9 / want.hi_cos);
    ++hits;
  }
  CHECK(hits > 10);
  // Everything occluded at the near plane: a perspective volume is the pyramid from the light to the
  // near plane (0.05 m), an orthographic one has no thickness. Rays a metre off the light see nothing.
  const std::vector<float> zero(kRes * kRes, 0.0f);
  for (const FaceSetup& z : {spot_setup(), ortho_setup()}) {
    const LightVolumeMesh mesh = build_light_volume_mesh(face_of(z, zero));
    brume::math::Rng r2(3);
    for (int i = 0; i < 100; ++i) {
      const glm::dvec3 eye = z.light + z.forward * r2.uniform(1.0, 10.0) + glm::dvec3(0.0, 0.0, r2.uniform(-3.0, 3.0));
      const glm::dvec3 dir = glm::normalize(glm::dvec3(r2.uniform(-1.0, 1.0), r2.uniform(-1.0, 1.0), r2.uniform(-1.0, 1.0)));
      const auto lit = lit_intervals(mesh, eye, dir);
      const double len = lit_length(lit, kInf);
      // A ray may still cross the 5 cm pyramid (spot) or graze the flat box (ortho): at most its size.
      CHECK(len <= (z.ortho ? 1e-9 : 0.2));
    }
  }
}

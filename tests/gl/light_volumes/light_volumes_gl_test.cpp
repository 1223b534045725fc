// LightVolumesModule on GL: the rasterised light volumes (mesh built in the vertex stage from the
// shadow map, ±F per fragment) against the double reference of the same shadow map (read back here),
// against a brute-force 4096-sample march of that map along a row of pixels, and against the null
// device's frame of the same scene.
#include <catch2/catch.hpp>

#include "brume/light_volumes/shadow_march.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_volumes_frame.hpp"

using namespace brume;
using namespace brume::light_volumes;

namespace {

double at(const test::FrameResult& r, std::uint32_t x, std::uint32_t y) {
  return r.inscatter[(std::size_t{y} * test::kFrameW + x) * 4];
}

}  // namespace

TEST_CASE("Light volumes on GL equal the double reference of the same shadow map", "[gl]") {
  // Budget: the float F (airlight's exact-HG table with hardware filtering, 3e-4 of F, and the
  // difference of two F where an interval holds little of it) and the float mesh against the
  // double one at shadow edges, where a pixel's ray grazes a side face: mean <= 0.5% of
  // max(reference, 1% of the frame's peak), the worst pixel stated.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  for (const test::FrameCase& c : test::kFrameCases) {
    {
      INFO(c.name);
      test::LightVolumesFrame frame(**device, jobs, c.kind);
      const test::FrameResult r = frame.render(c);
      const test::FrameReference ref(r, frame.view(), c.g);
      REQUIRE(ref.faces() > 0);
      std::vector<double> want;
      double peak = 0.0;
      constexpr std::uint32_t kStride = 4;
      for (std::uint32_t y = 0; y < test::kFrameH; y += kStride)
        for (std::uint32_t x = 0; x < test::kFrameW; x += kStride) {
          want.push_back(ref.la(x, y));
          peak = std::max(peak, want.back());
        }
      REQUIRE(peak > 0.0);
      double mean = 0.0, worst = 0.0;
      std::uint32_t wx = 0, wy = 0;
      std::size_t k = 0;
      for (std::uint32_t y = 0; y < test::kFrameH; y += kStride)
        for (std::uint32_t x = 0; x < test::kFrameW; x += kStride, ++k) {
          REQUIRE(std::isfinite(at(r, x, y)));
          const double e = std::abs(at(r, x, y) - want[k]) / std::max(want[k], 0.01 * peak);
          mean += e;
          if (e > worst) worst = e, wx = x, wy = y;
        }
      mean /= static_cast<double>(k);
      INFO("mean " << mean << ", worst " << worst << " at (" << wx << ", " << wy << ")");
      WARN(c.name << ": GL vs reference, mean " << mean << ", worst " << worst << " at (" << wx << ", " << wy
                  << "), peak " << peak);
      CHECK(mean <= 5e-3);
    }
  }
}

TEST_CASE("Light volumes on GL match a 4096-sample march of the same shadow map", "[gl]") {
  // The point light's six faces, one row of pixels through the shafts: the march reads the mesh's
  // own surface (ShadowReading::kMesh), 4096 midpoint samples per face over the ray to its scene
  // depth (sky: 80 m, beyond the maps' far planes). Budget: the march's midpoint error at the
  // intervals' ends (order 1, bound 2 n dx f_max) plus the GL budget above: mean 0.5%.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  const test::FrameCase& c = test::kFrameCases[0];
  test::LightVolumesFrame frame(**device, jobs, c.kind);
  const test::FrameResult r = frame.render(c);
  const test::FrameReference ref(r, frame.view(), c.g);
  std::vector<ShadowFace> faces;
  for (int f = 0; f < 6; ++f) {
    auto face = shadow_face_from_record(r.maps.records_host[0], f, r.shadow, r.maps.size, "march face");
    REQUIRE(face.ok());
    faces.push_back(*face);
  }
  const glm::dvec3 light(frame.view().point_lights.position_m[0]);
  const double intensity = frame.view().point_lights.intensity_w_per_sr[0].x;
  const std::uint32_t y = test::kFrameH * 2 / 3;
  double mean = 0.0, worst = 0.0, peak = 0.0;
  std::vector<double> march;
  for (std::uint32_t x = 0; x < test::kFrameW; x += 4) {
    glm::dvec3 dir;
    double d_vp = 0.0;
    ref.ray(x, y, dir, d_vp);
    const double len = std::isinf(d_vp) ? 80.0 : d_vp;
    const PointLightRay ray{glm::dvec3(r.camera.position_m), dir, light, test::kKt, intensity};
    double sum = 0.0;
    for (const ShadowFace& f : faces) sum += march_point_inscatter(ray, exact_hg(c.g), f, ShadowReading::kMesh, len, 4096);
    march.push_back(sum);
    peak = std::max(peak, sum);
  }
  REQUIRE(peak > 0.0);
  std::size_t k = 0;
  for (std::uint32_t x = 0; x < test::kFrameW; x += 4, ++k) {
    const double e = std::abs(at(r, x, y) - march[k]) / std::max(march[k], 0.01 * peak);
    mean += e;
    worst = std::max(worst, e);
  }
  mean /= static_cast<double>(k);
  WARN("GL vs 4096-sample march, row " << y << ": mean " << mean << ", worst " << worst);
  CHECK(mean <= 5e-3);
}

TEST_CASE("The light-volume frame on GL and on the null device agree pixel by pixel", "[gl]") {
  // The same scene through the same Renderer; GL runs the GLSL, the null device the CPU twins.
  // Budget: GL's hardware table filtering (3e-4), the two rasterisers' shadow-map depths and
  // edge coverage (a pixel whose ray grazes a volume side lands on either side of it): the mean
  // over every pixel 0.5% of max(null, 1% of the peak), the worst stated.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  // The point light's six faces and the spot's eye term (the null suite checks the others against the reference).
  for (const std::size_t ci : {std::size_t{0}, std::size_t{3}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    {
      INFO(c.name);
      test::LightVolumesFrame gl_frame(**gl, jobs, c.kind);
      test::LightVolumesFrame null_frame(*null, jobs, c.kind);
      const test::FrameResult a = gl_frame.render(c);
      const test::FrameResult b = null_frame.render(c);
      double peak = 0.0;
      for (std::size_t i = 0; i < b.inscatter.size(); i += 4) peak = std::max(peak, static_cast<double>(b.inscatter[i]));
      REQUIRE(peak > 0.0);
      double mean = 0.0, worst = 0.0;
      for (std::size_t i = 0; i < a.inscatter.size(); i += 4) {
        const double e = std::abs(static_cast<double>(a.inscatter[i]) - b.inscatter[i]) /
                         std::max(static_cast<double>(b.inscatter[i]), 0.01 * peak);
        mean += e;
        worst = std::max(worst, e);
      }
      mean /= static_cast<double>(a.inscatter.size() / 4);
      WARN(c.name << ": GL vs null, mean " << mean << ", worst " << worst);
      CHECK(mean <= 5e-3);
    }
  }
}

TEST_CASE("An unshadowed spot light on GL: its cone's interval of each ray", "[gl]") {
  // One full-screen draw, F(clamp(d, lo, hi)) - F(lo), against point_inscatter over the same
  // interval in double; the eye outside the cone.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  const test::FrameCase& c = test::kFrameCases[2];
  test::LightVolumesFrame frame(**device, jobs, c.kind, {.shadowed = false});
  const test::FrameResult r = frame.render(c);
  const test::FrameReference ref(r, frame.view(), c.g);
  double peak = 0.0, mean = 0.0, worst = 0.0;
  std::vector<double> want;
  for (std::uint32_t y = 0; y < test::kFrameH; y += 4)
    for (std::uint32_t x = 0; x < test::kFrameW; x += 4) {
      want.push_back(ref.unshadowed_spot_la(x, y, frame.view()));
      peak = std::max(peak, want.back());
    }
  REQUIRE(peak > 0.0);
  std::size_t k = 0;
  for (std::uint32_t y = 0; y < test::kFrameH; y += 4)
    for (std::uint32_t x = 0; x < test::kFrameW; x += 4, ++k) {
      const double e = std::abs(at(r, x, y) - want[k]) / std::max(want[k], 0.01 * peak);
      mean += e;
      worst = std::max(worst, e);
    }
  mean /= static_cast<double>(k);
  WARN(c.name << ", unshadowed: GL vs reference, mean " << mean << ", worst " << worst);
  CHECK(mean <= 5e-3);
}

namespace {

// Mean of |a - b| / max(b, 1% of b's peak) over every pixel, red channel.
double mean_relative(const std::vector<float>& a, const std::vector<float>& b, double* worst = nullptr) {
  double peak = 0.0;
  for (std::size_t i = 0; i < b.size(); i += 4) peak = std::max(peak, static_cast<double>(b[i]));
  REQUIRE(peak > 0.0);
  REQUIRE(a.size() == b.size());
  double mean = 0.0, w = 0.0;
  for (std::size_t i = 0; i < a.size(); i += 4) {
    REQUIRE(std::isfinite(a[i]));
    const double e = std::abs(static_cast<double>(a[i]) - b[i]) / std::max(static_cast<double>(b[i]), 0.01 * peak);
    mean += e;
    w = std::max(w, e);
  }
  if (worst != nullptr) *worst = w;
  return mean / static_cast<double>(a.size() / 4);
}

LightVolumesModuleDesc march_desc(int samples) {
  LightVolumesModuleDesc d;
  d.method = LightVolumesMethod::raymarch;
  d.march_samples = samples;
  return d;
}

}  // namespace

TEST_CASE("The ray march on GL and on the null device agree pixel by pixel", "[gl]") {
  // light-volumes-raymarch's GLSL against its CPU twin, 64 samples per face: the point light's six
  // faces and the sun's four cascades. Budget: as the light volumes' GL-vs-null check, the two
  // rasterisers' shadow maps differ at edges (a sample near an edge lands on either side): mean
  // 0.5% of max(null, 1% of the peak), the worst stated.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  for (const std::size_t ci : {std::size_t{0}, std::size_t{4}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    INFO(c.name);
    test::LightVolumesFrame gl_frame(**gl, jobs, c.kind, {.desc = march_desc(64)});
    test::LightVolumesFrame null_frame(*null, jobs, c.kind, {.desc = march_desc(64)});
    const test::FrameResult a = gl_frame.render(c);
    const test::FrameResult b = null_frame.render(c);
    double worst = 0.0;
    const double mean = mean_relative(a.inscatter, b.inscatter, &worst);
    WARN(c.name << ": GL march vs null march (64 samples), mean " << mean << ", worst " << worst);
    CHECK(mean <= 5e-3);
  }
}

TEST_CASE("The ray march on GL converges to the light volumes of the same shadow map", "[gl]") {
  // Both read the mesh's surface (64^2 maps, mesh step 1), so the midpoint march converges to the
  // light volumes' exact lit integral; its error is the midpoint rule's at the lit intervals' ends
  // (order dx per end, so about halved per doubling of N). The point light (eye in its lit volume)
  // and the sun's cascades: at 32 samples the error is stated, at 512 it must be under 0.5% mean
  // and at most half the 32-sample one.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  for (const std::size_t ci : {std::size_t{0}, std::size_t{4}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    INFO(c.name);
    test::LightVolumesFrame lv_frame(**gl, jobs, c.kind);
    const test::FrameResult lv = lv_frame.render(c);
    double errors[2] = {0.0, 0.0};
    int k = 0;
    for (const int n : {32, 512}) {
      test::LightVolumesFrame frame(**gl, jobs, c.kind, {.desc = march_desc(n)});
      errors[k++] = mean_relative(frame.render(c).inscatter, lv.inscatter);
    }
    WARN(c.name << ": GL march vs GL light volumes, mean " << errors[0] << " at 32 samples, " << errors[1] << " at 512");
    CHECK(errors[1] <= 5e-3);
    CHECK(errors[1] <= 0.5 * errors[0]);
  }
}

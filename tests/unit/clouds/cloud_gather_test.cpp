// The CPU final gather against closed forms: clear air shows the sky, a purely absorbing box
// the sky times Beer's law along the analytic chord, single scattering of a normal sun in a
// uniform box a p E e^{-kappa d} (1 - e^{-kappa l}); thread-count independence and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/jobs/job_system.hpp"

using namespace brume::clouds;

namespace {

CloudMedium box(double kappa, double albedo, double h = 1.0) {
  CloudMedium m;
  m.size = {10, 8, 12};
  m.spacing_m = glm::dvec3(h);
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = albedo;
  m.g = 0.85;
  return m;
}

// A camera 20 m in front of the box's +z face, looking at its centre along -z.
CloudCamera front_camera(const CloudMedium& m, std::uint32_t w = 24, std::uint32_t h = 18) {
  CloudCamera c;
  const glm::dvec3 centre = m.origin_m + 0.5 * m.extent_m();
  c.position_m = {centre.x, centre.y, m.extent_m().z + 20.0};
  c.forward = {0.0, 0.0, -1.0};
  c.vertical_fov_rad = 0.5;
  c.width = w;
  c.height = h;
  return c;
}

// The chord of the ray through the axis-aligned box [lo, hi] (0 if it misses).
double chord(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& lo, const glm::dvec3& hi) {
  double t0 = 0.0, t1 = 1e30;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) continue;
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return std::max(0.0, t1 - t0);
}

CloudBake baked(const CloudMedium& m, const CloudLighting& l) {
  auto b = bake_cloud(m, l, CloudBakeSettings{});
  REQUIRE(b.ok());
  return std::move(b.value());
}

}  // namespace

TEST_CASE("Gather: clear air shows the sky; an absorbing box the sky times e^{-kappa chord}", "[null]") {
  CloudLighting sky;
  sky.sky_zenith = 0.4;
  sky.sky_horizon = 0.1;
  for (const double kappa : {0.0, 0.125, 1.0}) {
    const CloudMedium m = box(kappa, 0.0);
    const CloudBake bake = baked(m, sky);
    const CloudCamera cam = front_camera(m);
    auto img = gather_cloud(m, sky, bake, cam, GatherSettings{});
    REQUIRE(img.ok());
    double worst = 0.0;
    for (std::uint32_t y = 0; y < cam.height; ++y)
      for (std::uint32_t x = 0; x < cam.width; ++x) {
        const glm::dvec3 d = pixel_direction(cam, x, y);
        const double T = std::exp(-kappa * chord(cam.position_m, d, m.origin_m, m.origin_m + m.extent_m()));
        const double expect = T * sky_radiance(sky, d);
        worst = std::max(worst, std::abs(img->radiance[y * cam.width + x] - expect) / expect);
      }
    std::printf("gather, absorbing box kappa %.3f: worst relative error %.3e\n", kappa, worst);
    CHECK(worst < 1e-5);  // float storage of the image
  }
}

TEST_CASE("Gather: single scattering of a normal sun in a uniform box matches the closed form", "[null]") {
  // A horizontal view ray at depth d below the top sees a p(theta) E e^{-kappa d} (1 - e^{-kappa l})
  // (l its chord). The gather uses the voxel-average sun transmittance interpolated between voxel
  // centres: for e^{-kappa y} the voxel average exceeds the centre value by (kappa h)^2 / 24 and
  // linear interpolation between centres errs by up to (kappa h)^2 / 8, together (kappa h)^2 / 6
  // = 2.60e-3 at kappa h = 0.125.
  const double kappa = 0.125;
  const CloudMedium m = box(kappa, 0.8);
  CloudLighting sun;
  sun.sun_travel = {0.0, -1.0, 0.0};
  sun.sun_irradiance = 3.0;
  const CloudBake bake = baked(m, sun);
  CloudCamera cam = front_camera(m, 1, 1);
  cam.vertical_fov_rad = 1e-4;
  GatherSettings only_single;
  only_single.diffusion = false;
  only_single.sky_background = false;
  only_single.substeps = 16;
  double worst = 0.0;
  for (const double depth : {0.7, 2.5, 4.0, 6.3}) {
    cam.position_m.y = m.extent_m().y - depth;
    auto img = gather_cloud(m, sun, bake, cam, only_single);
    REQUIRE(img.ok());
    const double p = hg_phase(m.g, 0.0);  // sun down, light towards the camera along +z: 90 degrees
    const double expect = m.albedo * p * 3.0 * std::exp(-kappa * depth) * -std::expm1(-kappa * m.extent_m().z);
    worst = std::max(worst, std::abs(img->radiance[0] / expect - 1.0));
  }
  std::printf("gather, single scattering of a normal sun: worst relative error %.3e\n", worst);
  CHECK(worst < 2.7e-3);
}

TEST_CASE("Gather: bit-identical for 0, 1 and 3 workers; bad input named", "[null]") {
  CloudMedium m = box(0.0, 0.9);
  for (std::size_t i = 0; i < m.voxel_count(); ++i) m.extinction[i] = static_cast<float>(0.1 * static_cast<double>(i % 7));
  CloudLighting l;
  l.sun_travel = glm::normalize(glm::dvec3(0.4, -0.8, -0.3));
  l.sun_irradiance = 1.0;
  l.sky_zenith = 0.1;
  const CloudBake bake = baked(m, l);
  const CloudCamera cam = front_camera(m, 16, 12);
  std::vector<float> first;
  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto img = gather_cloud(m, l, bake, cam, GatherSettings{}, brume::jobs::ParallelFor(js));
    REQUIRE(img.ok());
    if (first.empty()) first = img->radiance;
    CHECK(img->radiance == first);
  }
  GatherSettings s;
  s.substeps = 0;
  auto r = gather_cloud(m, l, bake, cam, s);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("substeps"));
  CloudCamera bad = cam;
  bad.up = bad.forward;
  auto r2 = gather_cloud(m, l, bake, bad, GatherSettings{});
  REQUIRE_FALSE(r2.ok());
  CHECK_THAT(r2.error().message, Catch::Contains("up"));
  bad = cam;
  bad.vertical_fov_rad = 4.0;
  auto r3 = gather_cloud(m, l, bake, bad, GatherSettings{});
  REQUIRE_FALSE(r3.ok());
  CHECK_THAT(r3.error().message, Catch::Contains("vertical_fov_rad"));
  CloudBake wrong = bake;
  wrong.i0.pop_back();
  auto r4 = gather_cloud(m, l, wrong, cam, GatherSettings{});
  REQUIRE_FALSE(r4.ok());
  CHECK_THAT(r4.error().message, Catch::Contains("bake"));
}

TEST_CASE("Gather: a thick conservative cloud in a uniform sky stays near the sky's radiance (furnace)", "[null]") {
  // Albedo 1 in a uniform radiance L: the exact radiance is L everywhere, so every pixel through
  // the cloud must see L. The pipeline reaches it only as far as the diffusion approximation of
  // the scattered part (L minus the reduced sky) holds: this test measures how far, and bounds it.
  // (Voxels 2 optical depths thick, g 0.85: the face voxel averages a steep gradient.)
  CloudMedium m;
  m.size = {16, 16, 16};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), 2.0f);  // 32 optical depths across
  m.albedo = 1.0;
  m.g = 0.85;
  CloudLighting sky;
  sky.sky_zenith = 1.0;
  sky.sky_horizon = 1.0;
  const CloudBake bake = baked(m, sky);
  const CloudCamera cam = front_camera(m, 12, 12);
  for (const bool moment : {false, true}) {
    GatherSettings s;
    s.diffusion_first_moment = moment;
    auto img = gather_cloud(m, sky, bake, cam, s);
    REQUIRE(img.ok());
    double lo = 1e9, hi = 0.0;
    for (std::size_t i = 0; i < img->radiance.size(); ++i) {
      if (img->transmittance[i] > 0.01f) continue;
      lo = std::min(lo, static_cast<double>(img->radiance[i]));
      hi = std::max(hi, static_cast<double>(img->radiance[i]));
    }
    std::printf("gather furnace (first moment %s): cloud pixels between %.4f and %.4f of the sky's 1\n", moment ? "on" : "off", lo, hi);
    // Measured 0.847 .. 0.868 without the first moment (the default) and 0.487 .. 0.536 with it:
    // the bounds hold the default to its measured accuracy and record that the moment hurts.
    if (!moment) {
      CHECK(lo > 0.82);
      CHECK(hi < 1.1);
    } else {
      CHECK(hi < 0.82);
    }
  }
}

// The Monte Carlo ground truth against exact facts: a conservative cloud in a uniform sky is
// invisible (every path returns exactly L: the white furnace), an absorbing box shows the sky
// times Beer's law (within the estimator's own error), single scattering of a normal sun matches
// its closed form, and the image does not depend on the thread count. Small and fast: < 5 s.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_path_tracer.hpp"
#include "brume/clouds/grid_traversal.hpp"
#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/jobs/job_system.hpp"

using namespace brume::clouds;

namespace {

CloudMedium lumpy(double albedo) {
  CloudMedium m;
  m.size = {8, 6, 7};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.resize(m.voxel_count());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) m.extinction[i] = static_cast<float>(0.6 * static_cast<double>((i * 5) % 9) / 8.0);
  m.albedo = albedo;
  m.g = 0.85;
  return m;
}

CloudCamera camera(const CloudMedium& m, std::uint32_t w, std::uint32_t h) {
  CloudCamera c;
  const glm::dvec3 centre = m.origin_m + 0.5 * m.extent_m();
  c.position_m = {centre.x, centre.y, m.extent_m().z + 15.0};
  c.forward = {0.0, 0.0, -1.0};
  c.vertical_fov_rad = 0.5;
  c.width = w;
  c.height = h;
  return c;
}

}  // namespace

TEST_CASE("Path tracer: a conservative cloud in a uniform sky is invisible (white furnace)", "[null]") {
  const CloudMedium m = lumpy(1.0);
  CloudLighting sky;
  sky.sky_zenith = 0.7;
  sky.sky_horizon = 0.7;
  PathTracerSettings s;
  s.samples_per_pixel = 16;
  auto img = path_trace_cloud(m, sky, camera(m, 8, 6), s);
  REQUIRE(img.ok());
  const auto total = img->total();
  for (const float v : total) CHECK(std::abs(v - 0.7f) < 1e-6f);
}

TEST_CASE("Path tracer: an absorbing cloud shows the sky times e^{-tau} within its error", "[null]") {
  const CloudMedium m = lumpy(0.0);
  CloudLighting sky;
  sky.sky_zenith = 1.0;
  sky.sky_horizon = 1.0;
  const CloudCamera cam = camera(m, 6, 4);
  PathTracerSettings s;
  s.samples_per_pixel = 4096;
  auto img = path_trace_cloud(m, sky, cam, s);
  REQUIRE(img.ok());
  // Per pixel the mean of 0/1 outcomes: its standard error is sqrt(T (1 - T) / n); the jitter over
  // the pixel makes T the pixel's mean, so compare with a 9 x 9 average of exact transmittances.
  double worst_sigma = 0.0;
  for (std::uint32_t y = 0; y < cam.height; ++y)
    for (std::uint32_t x = 0; x < cam.width; ++x) {
      double T = 0.0;
      for (int j = 0; j < 9; ++j)
        for (int i = 0; i < 9; ++i) {
          const glm::dvec3 d = pixel_direction(cam, x + (i + 0.5) / 9.0 - 0.5, y + (j + 0.5) / 9.0 - 0.5);
          T += std::exp(-optical_depth(m, cam.position_m, d, 1e12)) / 81.0;
        }
      const double got = img->total()[y * cam.width + x];
      const double sigma = std::sqrt(std::max(T * (1.0 - T), 1e-4) / s.samples_per_pixel);
      worst_sigma = std::max(worst_sigma, std::abs(got - T) / sigma);
    }
  std::printf("path tracer, absorbing cloud: worst deviation %.2f standard errors over 24 pixels\n", worst_sigma);
  CHECK(worst_sigma < 4.5);
}

TEST_CASE("Path tracer: single scattering of a normal sun matches the closed form", "[null]") {
  // Uniform box, a horizontal view ray at depth d: a p(90 deg) E e^{-kappa d} (1 - e^{-kappa l}).
  CloudMedium m;
  m.size = {6, 6, 6};
  m.spacing_m = glm::dvec3(1.0);
  const double kappa = 0.25;
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = 0.8;
  m.g = 0.85;
  CloudLighting sun;
  sun.sun_travel = {0.0, -1.0, 0.0};
  sun.sun_irradiance = 2.0;
  CloudCamera cam = camera(m, 1, 1);
  cam.vertical_fov_rad = 1e-5;
  cam.position_m.y = 6.0 - 2.0;
  PathTracerSettings s;
  s.samples_per_pixel = 20000;
  auto img = path_trace_cloud(m, sun, cam, s);
  REQUIRE(img.ok());
  const double expect = m.albedo * hg_phase(m.g, 0.0) * 2.0 * std::exp(-kappa * 2.0) * -std::expm1(-kappa * 6.0);
  // The estimator is the constant a p E e^{-kappa d} times a collision indicator of probability
  // P = 1 - e^{-kappa l} = 0.78: relative standard error sqrt((1 - P) / (P n)) = 0.38%.
  const double rel = img->single[0] / expect - 1.0;  // no sky: single is the sun alone
  std::printf("path tracer, single scattering: relative error %.3e (standard error 3.8e-3)\n", rel);
  CHECK(std::abs(rel) < 0.015);
}

TEST_CASE("Path tracer: bit-identical for 0, 1 and 3 workers; bad settings named", "[null]") {
  const CloudMedium m = lumpy(0.95);
  CloudLighting l;
  l.sun_travel = glm::normalize(glm::dvec3(0.3, -0.9, 0.2));
  l.sun_irradiance = 1.0;
  l.sky_zenith = 0.2;
  PathTracerSettings s;
  s.samples_per_pixel = 8;
  std::vector<float> first;
  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto img = path_trace_cloud(m, l, camera(m, 8, 6), s, brume::jobs::ParallelFor(js));
    REQUIRE(img.ok());
    if (first.empty()) first = img->total();
    CHECK(img->total() == first);
  }
  s.samples_per_pixel = 0;
  auto r = path_trace_cloud(m, l, camera(m, 8, 6), s);
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("samples_per_pixel"));
}

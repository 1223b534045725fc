// Reduced incident radiance against closed forms: Beer's law in a uniform slab (normal and
// oblique sun), energy (the first-scattered source over a cloud = the power the sun's beam loses
// times the albedo, the loss by an independent chord integral), Q1 = g Q0 omega_s for the sun,
// thread-count independence and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/incident_radiance.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"

using namespace brume::clouds;

namespace {

CloudMedium uniform_box(std::array<std::uint32_t, 3> size, double h, double kappa) {
  CloudMedium m;
  m.size = size;
  m.spacing_m = glm::dvec3(h);
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = 0.9;
  m.g = 0.85;
  return m;
}

IncidentRadianceSettings with_rays(double rays_per_voxel) {
  IncidentRadianceSettings s;
  s.rays_per_voxel = rays_per_voxel;
  return s;
}

// The voxel average over a voxel of height h, top at depth d below the lit face, of
// e^{-kappa depth / mu}: e^{-kappa d / mu} (1 - e^{-kappa h / mu}) / (kappa h / mu).
double slab_voxel_average(double kappa, double d, double h, double mu) {
  const double tau = kappa * h / mu;
  return std::exp(-kappa * d / mu) * -std::expm1(-tau) / tau;
}

}  // namespace

TEST_CASE("Incident radiance: a normal sun in a uniform slab follows e^{-kappa z} exactly", "[null]") {
  for (const double kappa_wanted : {0.01, 0.5, 3.0}) {
    const double kappa = static_cast<float>(kappa_wanted);  // the medium stores float
    const CloudMedium m = uniform_box({5, 12, 4}, 0.5, kappa);
    const auto T = voxel_transmittance(m, {0.0, -1.0, 0.0}, IncidentRadianceSettings{});
    double worst = 0.0;
    for (std::uint32_t y = 0; y < m.size[1]; ++y) {
      const double d = (m.size[1] - 1 - y) * 0.5;  // depth of the voxel's top face below the top
      const double expect = slab_voxel_average(kappa, d, 0.5, 1.0);
      for (std::uint32_t z = 0; z < m.size[2]; ++z)
        for (std::uint32_t x = 0; x < m.size[0]; ++x)
          worst = std::max(worst, std::abs(T[m.index(x, y, z)] - expect) / expect);
    }
    std::printf("normal sun, kappa %.2f: worst relative error %.3e\n", kappa, worst);
    CHECK(worst < 1e-12);
  }
}

TEST_CASE("Incident radiance: an oblique sun in a wide slab converges to the slab's closed form", "[null]") {
  // 60 degrees from the vertical (mu = 0.5) in x; voxels whose ray back to the top stays inside
  // the box see only the slab, so their average is the slab's. The rays' sampling of each voxel's
  // volume is the only error and falls as rays_per_voxel grows.
  const double kappa = 0.375, h = 1.0, mu = 0.5;  // kappa exact in float
  const CloudMedium m = uniform_box({40, 8, 40}, h, kappa);
  const double sin_theta = std::sqrt(1.0 - mu * mu);
  const glm::dvec3 travel(sin_theta * 0.8, -mu, sin_theta * 0.6);
  double previous = 1.0;
  for (const double rays : {2.0, 4.0, 8.0}) {
    const auto T = voxel_transmittance(m, travel, with_rays(rays));
    double worst = 0.0;
    for (std::uint32_t y = 0; y < m.size[1]; ++y) {
      const double d = (m.size[1] - 1 - y) * h;
      const double expect = slab_voxel_average(kappa, d, h, mu);
      // x, z >= 20: the ray back reaches the top inside the box (8 tan 60 = 13.9 m sideways).
      for (std::uint32_t z = 20; z < m.size[2]; ++z)
        for (std::uint32_t x = 20; x < m.size[0]; ++x)
          worst = std::max(worst, std::abs(T[m.index(x, y, z)] - expect) / expect);
    }
    std::printf("oblique sun mu 0.5, %g rays per voxel: worst relative error %.3e\n", rays, worst);
    CHECK(worst < 0.03);
    CHECK(worst <= previous);
    previous = worst;
  }
  CHECK(previous < 0.01);
}

TEST_CASE("Incident radiance: Q0 over a cloud equals the albedo times the power removed from the sun's beam", "[null]") {
  // A uniform box of cloud (kappa 0.3/m, 10 x 6 x 8 m) with a 2-voxel clear margin, an oblique sun.
  // Power removed = E int over the beam's cross-section of (1 - e^{-kappa chord}) dA, with the
  // chords from the analytic ray-box intersection on an independent, finer lattice. The source
  // integrates to int Q0 dV = a kappa E / (4 pi) int T dV, and int kappa T dV = removed / E.
  CloudMedium m = uniform_box({14, 10, 12}, 1.0, 0.0);
  const double kappa = 0.3;
  for (std::uint32_t z = 2; z < 10; ++z)
    for (std::uint32_t y = 2; y < 8; ++y)
      for (std::uint32_t x = 2; x < 12; ++x) m.extinction[m.index(x, y, z)] = static_cast<float>(kappa);
  const glm::dvec3 lo(2.0, 2.0, 2.0), hi(12.0, 8.0, 10.0);
  const glm::dvec3 travel = glm::normalize(glm::dvec3(0.45, -1.0, 0.3));
  CloudLighting light;
  light.sun_travel = travel;
  light.sun_irradiance = 2.5;
  auto r = compute_incident_radiance(m, light, with_rays(4.0));
  REQUIRE(r.ok());
  double source = 0.0;
  for (std::size_t i = 0; i < m.voxel_count(); ++i) source += r->q0[i];  // voxel volume 1 m^3
  const double scattered = source * 4.0 * std::numbers::pi;

  // The independent beam integral.
  const glm::dvec3 a = glm::abs(travel);
  const glm::dvec3 u = glm::normalize(glm::cross(travel, a.x < a.z ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 0, 1)));
  const glm::dvec3 v = glm::cross(travel, u);
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double R = 0.5 * glm::length(hi - lo) + 0.1, step = 2.0 * R / 1500.0;
  double removed = 0.0;
  for (int j = 0; j < 1500; ++j)
    for (int i = 0; i < 1500; ++i) {
      const glm::dvec3 o = centre + u * (-R + (i + 0.5) * step) + v * (-R + (j + 0.5) * step) - travel * 2.0 * R;
      double t0 = 0.0, t1 = 1e30;
      for (int k = 0; k < 3; ++k) {
        double ta = (lo[k] - o[k]) / travel[k], tb = (hi[k] - o[k]) / travel[k];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t1 > t0) removed += -std::expm1(-kappa * (t1 - t0)) * step * step;
    }
  removed *= light.sun_irradiance;
  const double expect = m.albedo * removed;
  std::printf("energy: 4 pi int Q0 dV = %.6f, albedo x power removed from the beam = %.6f, relative %.3e\n", scattered,
              expect, scattered / expect - 1.0);
  CHECK(std::abs(scattered / expect - 1.0) < 5e-3);
}

TEST_CASE("Incident radiance: Q1 of the sun alone is g Q0 along its direction; no light, no source", "[null]") {
  CloudMedium m = uniform_box({6, 5, 4}, 2.0, 0.2);
  CloudLighting light;
  light.sun_travel = glm::normalize(glm::dvec3(-0.3, -0.8, 0.52));
  light.sun_irradiance = 7.0;
  auto r = compute_incident_radiance(m, light, {});
  REQUIRE(r.ok());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) {
    const glm::dvec3 expect = m.g * static_cast<double>(r->q0[i]) * light.sun_travel;
    CHECK(glm::length(glm::dvec3(r->q1[i]) - expect) <= 1e-6 * r->q0[i]);
    const double q0 = m.albedo * 0.2 * 7.0 * r->sun_transmittance[i] / (4.0 * std::numbers::pi);
    CHECK(std::abs(r->q0[i] - q0) <= 1e-6 * q0);
  }
  CloudLighting dark;
  auto d = compute_incident_radiance(m, dark, {});
  REQUIRE(d.ok());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) CHECK(d->q0[i] == 0.0f);
}

TEST_CASE("Incident radiance: a uniform sky on a thin cloud gives Q0 = a kappa L (energy of the 96 bins)", "[null]") {
  // kappa -> 0: every bin's transmittance -> 1, so Q0 -> a kappa / (4 pi) L sum_j W_j = a kappa L,
  // and Q1 -> a kappa g L / (4 pi) sum_j m_j = 0 (to the O(kappa h) = 1e-7 that the bins'
  // transmittances still differ by: a voxel's walk back to the box is longer in some directions).
  CloudMedium m = uniform_box({4, 4, 4}, 1.0, 1e-7);
  CloudLighting light;
  light.sky_zenith = 3.0;
  light.sky_horizon = 3.0;
  auto r = compute_incident_radiance(m, light, {});
  REQUIRE(r.ok());
  for (std::size_t i = 0; i < m.voxel_count(); ++i) {
    CHECK(std::abs(r->q0[i] / (m.albedo * 1e-7 * 3.0) - 1.0) < 1e-5);
    CHECK(glm::length(r->q1[i]) <= 1e-6 * r->q0[i]);
  }
}

TEST_CASE("Incident radiance: bit-identical for 0, 1 and 3 worker threads", "[null]") {
  CloudMedium m = uniform_box({9, 7, 8}, 1.5, 0.0);
  for (std::size_t i = 0; i < m.voxel_count(); ++i) m.extinction[i] = static_cast<float>(0.05 * static_cast<double>(i % 13));
  CloudLighting light;
  light.sun_travel = glm::normalize(glm::dvec3(0.2, -0.9, 0.4));
  light.sun_irradiance = 1.0;
  light.sky_zenith = 0.1;
  light.sky_horizon = 0.3;
  std::vector<float> first;
  for (const std::uint32_t workers : {0u, 1u, 3u}) {
    brume::jobs::JobSystem js({.worker_threads = workers});
    auto r = compute_incident_radiance(m, light, {}, brume::jobs::ParallelFor(js));
    REQUIRE(r.ok());
    std::vector<float> all = r->q0;
    for (const glm::vec3& q : r->q1) all.insert(all.end(), {q.x, q.y, q.z});
    all.insert(all.end(), r->sun_transmittance.begin(), r->sun_transmittance.end());
    if (first.empty()) first = all;
    CHECK(all == first);
  }
}

TEST_CASE("Incident radiance: bad input is refused by name", "[null]") {
  CloudMedium m = uniform_box({2, 2, 2}, 1.0, 0.1);
  CloudLighting light;
  auto message = [&](const CloudMedium& mm, const CloudLighting& ll, IncidentRadianceSettings s) {
    auto r = compute_incident_radiance(mm, ll, s);
    REQUIRE_FALSE(r.ok());
    return r.error().message;
  };
  CHECK_THAT(message(m, light, with_rays(1.0)), Catch::Contains("rays_per_voxel"));
  CHECK_THAT(message(m, light, with_rays(std::nan(""))), Catch::Contains("rays_per_voxel"));
  IncidentRadianceSettings sky_rays;
  sky_rays.sky_rays_per_voxel = 1.4;
  CHECK_THAT(message(m, light, sky_rays), Catch::Contains("sky_rays_per_voxel: 1.4"));
  sky_rays.sky_rays_per_voxel = std::numeric_limits<double>::infinity();
  CHECK_THAT(message(m, light, sky_rays), Catch::Contains("sky_rays_per_voxel: inf"));
  CloudMedium bad = m;
  bad.extinction[3] = -1.0f;
  CHECK_THAT(message(bad, light, {}), Catch::Contains("extinction[3]"));
  bad = m;
  bad.g = 1.0;
  CHECK_THAT(message(bad, light, {}), Catch::Contains("g: 1"));
  bad = m;
  bad.albedo = 1.5;
  CHECK_THAT(message(bad, light, {}), Catch::Contains("albedo"));
  bad = m;
  bad.extinction.pop_back();
  CHECK_THAT(message(bad, light, {}), Catch::Contains("extinction: 7 values for 8 voxels"));
  bad = m;
  bad.spacing_m.y = 0.0;
  CHECK_THAT(message(bad, light, {}), Catch::Contains("spacing_m"));
  CloudLighting l2;
  l2.sun_travel = {0.0, -2.0, 0.0};
  CHECK_THAT(message(m, l2, {}), Catch::Contains("sun_travel"));
  l2 = {};
  l2.sky_zenith = -1.0;
  CHECK_THAT(message(m, l2, {}), Catch::Contains("sky_zenith"));
  l2 = {};
  l2.sun_irradiance = std::numeric_limits<double>::infinity();
  CHECK_THAT(message(m, l2, {}), Catch::Contains("sun_irradiance"));
}

TEST_CASE("Incident radiance: three channels in one walk equal three single-channel runs", "[null]") {
  // Exact equality: a channel dark where another is lit only adds 0 * T.
  CloudMedium m = uniform_box({7, 6, 5}, 1.0, 0.0);
  for (std::size_t i = 0; i < m.voxel_count(); ++i) m.extinction[i] = static_cast<float>(0.07 * static_cast<double>(i % 5));
  std::array<CloudLighting, 3> ch{};
  for (std::size_t c = 0; c < 3; ++c) {
    ch[c].sun_travel = glm::normalize(glm::dvec3(0.3, -0.8, 0.5));
    ch[c].sun_irradiance = c == 1 ? 0.0 : 1.0 + static_cast<double>(c);
    ch[c].sky_zenith = 0.1 * static_cast<double>(c);
    ch[c].sky_horizon = 0.05;
  }
  auto all = compute_incident_radiance_channels(m, ch, {});
  REQUIRE(all.ok());
  REQUIRE(all->size() == 3);
  for (std::size_t c = 0; c < 3; ++c) {
    auto one = compute_incident_radiance(m, ch[c], {});
    REQUIRE(one.ok());
    CHECK((*all)[c].q0 == one->q0);
    CHECK((*all)[c].q1 == one->q1);
    CHECK((*all)[c].sky_mean == one->sky_mean);
    CHECK((*all)[c].sky_flux == one->sky_flux);
    if (ch[c].sun_irradiance > 0.0) CHECK((*all)[c].sun_transmittance == one->sun_transmittance);
  }
  ch[2].sun_travel = glm::dvec3(0.0, -1.0, 0.0);
  auto bad = compute_incident_radiance_channels(m, ch, {});
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("channel 2"));
}

// The pipeline's inputs from the scene's components: CloudVolume + DensityGrid -> CloudMedium,
// DirectionalLight + Sky -> CloudLighting per channel, and the scene's own errors passed on by name.
#include <catch2/catch.hpp>

#include <cmath>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_lighting.hpp"
#include "brume/clouds/cloud_medium.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/sky.hpp"

using namespace brume;
using namespace brume::clouds;

TEST_CASE("Scene inputs: a CloudVolume over its grid becomes voxels spanning the bounds, kappa = value x extinction", "[null]") {
  scene::DensityGrid grid;
  grid.size[0] = 4;
  grid.size[1] = 2;
  grid.size[2] = 3;
  grid.values.resize(24);
  for (std::size_t i = 0; i < grid.values.size(); ++i) grid.values[i] = static_cast<float>(i) / 8.0f;
  scene::CloudVolume v;
  v.bounds_min_m = {-10.0f, 100.0f, 5.0f};
  v.bounds_max_m = {30.0f, 120.0f, 35.0f};
  v.density_grid = 0;
  v.extinction_per_m = 0.5f;
  v.albedo = 0.95f;
  v.g = 0.8f;
  auto m = medium_from_scene(v, grid);
  REQUIRE(m.ok());
  CHECK(m->size == std::array<std::uint32_t, 3>{4, 2, 3});
  CHECK(m->origin_m == glm::dvec3(-10.0, 100.0, 5.0));
  CHECK(m->spacing_m == glm::dvec3(10.0, 10.0, 10.0));
  CHECK(m->voxel_centre_m(3, 1, 2) == glm::dvec3(25.0, 115.0, 30.0));
  for (std::size_t i = 0; i < grid.values.size(); ++i) CHECK(m->extinction[i] == grid.values[i] * 0.5f);
  CHECK(m->albedo == Approx(0.95));
  CHECK(m->g == Approx(0.8));

  grid.values[5] = -1.0f;
  auto bad = medium_from_scene(v, grid);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("DensityGrid.values[5]"));
  grid.values[5] = 0.0f;
  v.g = 1.0f;
  auto bad_g = medium_from_scene(v, grid);
  REQUIRE_FALSE(bad_g.ok());
  CHECK_THAT(bad_g.error().message, Catch::Contains("CloudVolume"));
}

TEST_CASE("Scene inputs: the cloudscape's cloud is 100 x 80 x 60 voxels of 40 x 20 x 40 m", "[null]") {
  const scene::SceneData s = scene::build_cloudscape(1);
  auto m = medium_from_scene(s.cloud_volumes.at(0), s.grids.at(0));
  REQUIRE(m.ok());
  CHECK(m->size == std::array<std::uint32_t, 3>{100, 80, 60});
  CHECK(std::abs(m->spacing_m.x - 40.0) < 1e-9);
  CHECK(std::abs(m->spacing_m.y - 20.0) < 1e-9);
  CHECK(std::abs(m->spacing_m.z - 40.0) < 1e-9);
}

TEST_CASE("Scene inputs: each channel of the sun and the sky; the sky's blend and bins", "[null]") {
  scene::DirectionalLight sun;
  sun.irradiance_w_per_m2 = {600.0f, 500.0f, 400.0f};
  scene::Sky sky{{0.02f, 0.04f, 0.10f}, {0.06f, 0.07f, 0.09f}};
  const glm::dvec3 travel = glm::normalize(glm::dvec3(-0.6, -0.5736, -0.557));
  for (int c = 0; c < 3; ++c) {
    auto l = lighting_channel(sun, travel, sky, c);
    REQUIRE(l.ok());
    CHECK(l->sun_irradiance == sun.irradiance_w_per_m2[c]);
    CHECK(l->sky_zenith == sky.zenith_radiance_w_per_m2_sr[c]);
    CHECK(l->sky_horizon == sky.horizon_radiance_w_per_m2_sr[c]);
    // Straight up: the zenith; below the horizon: the horizon value; 30 degrees up: halfway.
    CHECK(sky_radiance(*l, {0.0, 1.0, 0.0}) == Approx(l->sky_zenith));
    CHECK(sky_radiance(*l, {0.0, -1.0, 0.0}) == Approx(l->sky_horizon));
    CHECK(sky_radiance(*l, {std::sqrt(0.75), 0.5, 0.0}) == Approx(0.5 * (l->sky_zenith + l->sky_horizon)));
    // The bins' solid-angle-weighted mean is the sky's sphere mean: half the sphere at the horizon
    // value, the upper half's mean of a blend linear in sin(elevation) at its mean, 1/2.
    const auto bins = binned_sky(*l);
    double mean = 0.0;
    for (std::size_t j = 0; j < kDirectionBins; ++j) mean += bins[j] * direction_bins()[j].solid_angle;
    mean /= 4.0 * 3.14159265358979323846;
    const double expect = 0.5 * l->sky_horizon + 0.5 * (l->sky_horizon + 0.5 * (l->sky_zenith - l->sky_horizon));
    // To the bins' 16 x 16 midpoint quadrature (1.5e-5 relative measured; no bin straddles the
    // horizon, where the blend has its kink).
    CHECK(std::abs(mean - expect) < 5e-5 * expect);
  }
  auto bad = lighting_channel(sun, travel, sky, 3);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("channel"));
  auto not_unit = lighting_channel(sun, 2.0 * travel, sky, 0);
  REQUIRE_FALSE(not_unit.ok());
  CHECK_THAT(not_unit.error().message, Catch::Contains("sun_travel"));
  sun.irradiance_w_per_m2.x = -1.0f;
  auto bad_sun = lighting_channel(sun, travel, sky, 0);
  REQUIRE_FALSE(bad_sun.ok());
  CHECK_THAT(bad_sun.error().message, Catch::Contains("DirectionalLight"));
}

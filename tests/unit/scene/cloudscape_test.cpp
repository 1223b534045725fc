// Cloudscape: the grid has the cloud paper's 100 x 80 x 60 resolution, valid densities in [0, 1]
// with empty top and bottom layers, partial coverage, determinism in the seed, and a valid scene.
#include <catch2/catch.hpp>
#include <algorithm>

#include "brume/scene/cloudscape.hpp"

using namespace brume::scene;

TEST_CASE("cloud grid: size, range, coverage, determinism", "[null][scene]") {
  const DensityGrid g = cloud_density_grid(4);
  CHECK(g.size[0] == 100);
  CHECK(g.size[1] == 80);
  CHECK(g.size[2] == 60);
  REQUIRE(validate(g).ok());
  std::size_t cloudy = 0;
  for (float v : g.values) {
    CHECK(v <= 1.0f);
    cloudy += v > 0.0f ? 1 : 0;
  }
  // Broken cumulus: some but far from all cells hold cloud.
  const double fraction = double(cloudy) / double(g.values.size());
  CHECK(fraction > 0.02);
  CHECK(fraction < 0.6);
  for (std::uint32_t z = 0; z < g.size[2]; ++z)
    for (std::uint32_t x = 0; x < g.size[0]; ++x) {
      CHECK(g.at(x, 0, z) == 0.0f);
      CHECK(g.at(x, g.size[1] - 1, z) == 0.0f);
    }
  CHECK(cloud_density_grid(4).values == g.values);
  CHECK(cloud_density_grid(5).values != g.values);
}

TEST_CASE("cloudscape scene validates, with sun and sky", "[null][scene]") {
  const SceneData s = build_cloudscape(1);
  const auto v = validate(s);
  INFO((v.ok() ? std::string() : v.error().message));
  REQUIRE(v.ok());
  REQUIRE(s.cloud_volumes.size() == 1);
  CHECK(s.sky.has_value());
  CHECK(std::any_of(s.lights.begin(), s.lights.end(),
                    [](const Light& l) { return std::holds_alternative<DirectionalLight>(l.value); }));
  CHECK(non_c1_keyframes(cloudscape_camera_path()).empty());
}

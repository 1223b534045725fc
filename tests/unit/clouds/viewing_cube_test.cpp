// Viewing cubes: with no cloud the cube is the sky binned for light travelling along each bin
// (binned_sky's convention, there on 16 x 16 subcells per bin, here on 4 x 4); through an absorbing slab
// each bin is the sky times Beer's law along its direction, e^{-kappa H / mu}; bad input by name.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_viewing_cube.hpp"

using namespace brume::clouds;

namespace {

// Gather fields of a medium with nothing baked: no sun, no diffusion, no reduced sky.
struct EmptyBake {
  std::vector<float> zeros;
  std::vector<glm::vec3> zeros3;
  std::vector<std::uint8_t> dense;
  GatherFields fields;
  explicit EmptyBake(const CloudMedium& m)
      : zeros(m.voxel_count(), 0.0f), zeros3(m.voxel_count(), glm::vec3(0.0f)), dense(m.voxel_count(), 0) {
    fields.medium = &m;
    fields.sun_transmittance = zeros;
    fields.dense = dense;
    fields.channels[0].i0 = zeros;
    fields.channels[0].flux = zeros3;
    fields.channels[0].sky_mean = zeros;
    fields.channels[0].sky_flux = zeros3;
  }
};

CloudMedium slab(double kappa) {
  CloudMedium m;
  m.size = {50, 2, 50};
  m.spacing_m = glm::dvec3(40.0, 1.0, 40.0);
  m.origin_m = glm::dvec3(-1000.0, -2.0, -1000.0);  // top face at y = 0, 2 m thick
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = 0.0;  // absorbing only: nothing is scattered towards the cube
  return m;
}

}  // namespace

TEST_CASE("Viewing cube: without cloud it is the sky binned by travel direction", "[null]") {
  const CloudMedium m = slab(0.0);
  const EmptyBake bake(m);
  CloudLighting l;
  l.sky_zenith = 0.02;
  l.sky_horizon = 0.06;
  ViewingCubeSettings s;
  s.subcells = 4;  // against binned_sky's 16 x 16: the quadrature's error only
  auto cube = render_viewing_cube(bake.fields, l, glm::dvec3(0.0, 5.0, 0.0), s);
  REQUIRE(cube.ok());
  const auto sky = binned_sky(l);
  double worst = 0.0;
  for (std::size_t j = 0; j < kDirectionBins; ++j) worst = std::max(worst, std::abs(cube->radiance[j] / sky[j] - 1.0));
  s.subcells = 8;
  auto finer = render_viewing_cube(bake.fields, l, glm::dvec3(0.0, 5.0, 0.0), s);
  REQUIRE(finer.ok());
  double worst8 = 0.0;
  for (std::size_t j = 0; j < kDirectionBins; ++j) worst8 = std::max(worst8, std::abs(finer->radiance[j] / sky[j] - 1.0));
  std::printf("viewing cube, no cloud: worst relative difference to binned_sky %.2e (4 subcells), %.2e (8)\n", worst, worst8);
  CHECK(worst < 3e-3);
  CHECK(worst8 < worst / 3.0);  // the midpoint rule's second order
  // The sky's zenith is seen by light travelling down: the -y face's bins are the darkest.
  const auto& bins = direction_bins();
  for (std::size_t j = 0; j < kDirectionBins; ++j)
    if (bins[j].face == 3) CHECK(cube->radiance[j] < 0.04);
}

TEST_CASE("Viewing cube: through an absorbing slab each bin follows e^{-kappa H / mu}", "[null]") {
  const double kappa = 0.375, H = 2.0;  // kappa exact in float
  const CloudMedium m = slab(kappa);
  const EmptyBake bake(m);
  CloudLighting l;
  l.sky_zenith = 1.5;  // uniform sky: the bin's value is 1.5 times its transmittance
  l.sky_horizon = 1.5;
  ViewingCubeSettings s;
  s.subcells = 1;  // one ray per bin, along the bin's subcell centre
  auto cube = render_viewing_cube(bake.fields, l, glm::dvec3(0.0, 0.5, 0.0), s);
  REQUIRE(cube.ok());
  const auto& bins = direction_bins();
  double worst = 0.0;
  int n = 0;
  for (std::size_t j = 0; j < kDirectionBins; ++j) {
    const DirectionBin& b = bins[j];
    const double s0 = equal_angle_boundary(b.s), s1 = equal_angle_boundary(b.s + 1);
    const double t0 = equal_angle_boundary(b.t), t1 = equal_angle_boundary(b.t + 1);
    const glm::dvec3 travel = glm::normalize(cube_face_point(b.face, 0.5 * (s0 + s1), 0.5 * (t0 + t1)));
    // Light travelling up arrives through the slab; the ray back leaves it through its bottom
    // (at most 45 degrees from the vertical on this face: 2 m sideways, far from the slab's sides).
    const double expect = b.face == 2 ? 1.5 * std::exp(-kappa * H / travel.y) : (travel.y <= 0.0 ? 1.5 : -1.0);
    if (expect < 0.0) continue;  // side faces' upward bins cross the slab partly: no closed form here
    worst = std::max(worst, std::abs(cube->radiance[j] / expect - 1.0));
    ++n;
  }
  std::printf("viewing cube, absorbing slab: %d bins, worst relative error %.2e\n", n, worst);
  CHECK(n >= 16 + 16 + 4 * 8);
  CHECK(worst < 1e-9);
}

TEST_CASE("Viewing cube: bad input is refused by name", "[null]") {
  const CloudMedium m = slab(0.1);
  const EmptyBake bake(m);
  CloudLighting l;
  ViewingCubeSettings s;
  s.subcells = 0;
  CHECK_THAT(render_viewing_cube(bake.fields, l, {0, 1, 0}, s).error().message, Catch::Contains("subcells"));
  s.subcells = 17;
  CHECK_THAT(render_viewing_cube(bake.fields, l, {0, 1, 0}, s).error().message, Catch::Contains("subcells"));
  CHECK_THAT(render_viewing_cube(bake.fields, l, {0, std::nan(""), 0}).error().message, Catch::Contains("point"));
  GatherFields none;
  CHECK_THAT(render_viewing_cube(none, l, {0, 1, 0}).error().message, Catch::Contains("medium"));
  ViewingCubeSettings g;
  g.gather.substeps = 0;
  CHECK_THAT(render_viewing_cube(bake.fields, l, {0, 1, 0}, g).error().message, Catch::Contains("substeps"));
}

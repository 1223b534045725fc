// The bake-time cube field of the low-density segments (cloud_cube_field.hpp): the harmonics
// against the addition theorem, a uniform cube against the closed form of the Poisson sum, the
// frame's segment sources against the CPU gather's per-pixel cubes (the approximation's error,
// measured), a thin conservative box in a uniform sky (furnace), thread-count independence and
// bad settings.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <glm/geometric.hpp>

#include "brume/clouds/cloud_cube_field.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/math/rng.hpp"

using namespace brume::clouds;

namespace {

// Legendre P_l by the three-term recurrence (independent of real_sh's associated recurrence).
double legendre(int l, double x) {
  double p0 = 1.0, p1 = x;
  if (l == 0) return p0;
  for (int k = 2; k <= l; ++k) {
    const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

CloudMedium uniform_box(double kappa) {
  CloudMedium m;
  m.size = {8, 6, 8};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.assign(m.voxel_count(), static_cast<float>(kappa));
  m.albedo = 0.99;
  m.g = 0.85;
  return m;
}

// A soft ball (kappa falling from the centre to 0 at radius 6 voxels): thin rims, a dense core
// (the same cloud as low_density_gather_test.cpp).
CloudMedium soft_ball() {
  CloudMedium m;
  m.size = {14, 12, 14};
  m.spacing_m = glm::dvec3(1.0);
  m.extinction.resize(m.voxel_count());
  const glm::dvec3 c = 0.5 * m.extent_m();
  for (std::uint32_t z = 0; z < m.size[2]; ++z)
    for (std::uint32_t y = 0; y < m.size[1]; ++y)
      for (std::uint32_t x = 0; x < m.size[0]; ++x) {
        const double r = glm::length(m.voxel_centre_m(x, y, z) - c) / 6.0;
        m.extinction[m.index(x, y, z)] = static_cast<float>(r < 1.0 ? 1.5 * (1.0 - r * r) : 0.0);
      }
  m.albedo = 0.99;
  m.g = 0.85;
  return m;
}

CloudLighting sun_and_sky() {
  CloudLighting l;
  l.sun_travel = glm::normalize(glm::dvec3(0.3, -0.6, -0.74));
  l.sun_irradiance = 1.0;
  l.sky_zenith = 0.05;
  l.sky_horizon = 0.1;
  return l;
}

CloudBake baked(const CloudMedium& m, const CloudLighting& l, double empty_optical_depth) {
  CloudBakeSettings b;
  b.empty_optical_depth = empty_optical_depth;
  auto r = bake_cloud(m, l, b);
  REQUIRE(r.ok());
  return std::move(r.value());
}

CloudCamera camera_on(const CloudMedium& m, std::uint32_t w, std::uint32_t h) {
  CloudCamera c;
  const glm::dvec3 centre = m.origin_m + 0.5 * m.extent_m();
  c.position_m = {centre.x, centre.y, m.extent_m().z + 12.0};
  c.forward = {0.0, 0.0, -1.0};
  c.vertical_fov_rad = 0.9;
  c.width = w;
  c.height = h;
  return c;
}

// The frame's gather of one channel: every pixel's segments with their sources from the field (at
// most kMaxFrameSegments, as the pass), the sky behind.
std::vector<float> field_image(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake, const CubeField& field,
                               const CloudCamera& cam, const GatherSettings& s) {
  const GatherFields f = gather_fields(m, l, bake);
  std::vector<float> img(std::size_t{cam.width} * cam.height);
  for (std::uint32_t y = 0; y < cam.height; ++y)
    for (std::uint32_t x = 0; x < cam.width; ++x) {
      const glm::dvec3 d = pixel_direction(cam, x, y);
      std::vector<SegmentSource> sources;
      for (const LowDensitySegment& seg : low_density_segments(m, cam.position_m, d, 1e12, s))
        if (sources.size() < kMaxFrameSegments) sources.push_back(field_segment_source(field, f, seg, d));
      const RayGather r = gather_ray(f, cam.position_m, d, 1e12, s, sources);
      img[std::size_t{y} * cam.width + x] = static_cast<float>(r.radiance[0] + r.transmittance * sky_radiance(l, d));
    }
  return img;
}

CubeField field_of(const CloudMedium& m, const CloudLighting& l, const CloudBake& bake, const GatherSettings& s,
                   const CubeFieldSettings& fs, const brume::jobs::ParallelFor& parallel = {}) {
  const GatherFields f = gather_fields(m, l, bake);
  auto r = build_cube_field(f, std::span<const CloudLighting>(&l, 1), s, fs, parallel);
  REQUIRE(r.ok());
  return std::move(r.value());
}

}  // namespace

TEST_CASE("Cube field: the harmonics obey the addition theorem", "[null]") {
  // sum_m Y_lm(a) Y_lm(b) = (2l + 1) / (4 pi) P_l(a . b) for any orthonormal real basis of band l.
  brume::math::Rng rng(7);
  std::array<double, 49> ya{}, yb{};
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    glm::dvec3 a, b;
    do a = glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)); while (glm::length(a) < 0.1 || glm::length(a) > 1.0);
    do b = glm::dvec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)); while (glm::length(b) < 0.1 || glm::length(b) > 1.0);
    a = glm::normalize(a);
    b = glm::normalize(b);
    if (trial == 0) b = a;            // the norm of each band
    if (trial == 1) a = b = {0, 0, 1};  // the pole
    real_sh(a, kMaxCubeFieldBands, ya);
    real_sh(b, kMaxCubeFieldBands, yb);
    for (int l = 0; l <= kMaxCubeFieldBands; ++l) {
      double sum = 0.0;
      for (int m = -l; m <= l; ++m) sum += ya[static_cast<std::size_t>(l * (l + 1) + m)] * yb[static_cast<std::size_t>(l * (l + 1) + m)];
      const double expect = (2.0 * l + 1.0) / (4.0 * std::numbers::pi) * legendre(l, glm::dot(a, b));
      worst = std::max(worst, std::abs(sum - expect));
    }
  }
  std::printf("cube field: real SH addition theorem, l <= %d, 200 pairs: worst error %.2e\n", kMaxCubeFieldBands, worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("Cube field: a uniform cube's source is L e^{-D} (e^{aD} - 1) / (1 - e^{-D}) for any g", "[null]") {
  // Only band 0 of a uniform radiance is non-zero and HG keeps it at weight 1, so the closed form
  // holds whatever g; the higher bands' residue is the bins' projection quadrature.
  ViewingCube cube;
  cube.radiance.fill(2.5);
  const glm::dvec3 w = glm::normalize(glm::dvec3(0.2, -0.3, 0.9));
  double worst = 0.0;
  for (const int bands : {0, 2, 4, 6}) {
    const std::vector<double> c = project_cube(cube, bands);
    CHECK(c[0] == Approx(2.5 * std::sqrt(4.0 * std::numbers::pi)).epsilon(1e-12));
    for (const double D : {1e-6, 0.01, 0.3, 1.0, 4.0, 12.0})
      for (const double a : {0.0, 0.5, 0.9, 1.0})
        for (const double g : {-0.5, 0.0, 0.85, 0.95}) {
          const double expect = 2.5 * std::exp(-D) * std::expm1(a * D) / -std::expm1(-D);
          const double got = cube_part_per_scatter(c, bands, D, a, g, w);
          worst = std::max(worst, std::abs(got - expect) / 2.5);
        }
  }
  std::printf("cube field: uniform cube, bands 0..6, D 1e-6..12, a 0..1, g -0.5..0.95: worst error / L %.2e\n", worst);
  CHECK(worst < 1e-6);
}

TEST_CASE("Cube field: the frame's sources against the CPU gather's per-pixel cubes on a soft ball", "[null]") {
  // The reference: gather_cloud evaluating every pixel's cubes exactly (no hierarchy), 1 x 1 rays
  // per bin, the default phase quadrature. The field renders the same cubes at its probes and
  // keeps L bands; the error is what interpolating the probes and cutting the bands cost.
  const CloudMedium m = soft_ball();
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  const CloudCamera cam = camera_on(m, 32, 24);
  GatherSettings s;
  s.low_density = true;
  s.cube_subcells = 1;
  s.hierarchical = false;
  auto ref = gather_cloud(m, l, bake, cam, s);
  REQUIRE(ref.ok());
  GatherSettings off;
  auto without = gather_cloud(m, l, bake, cam, off);
  REQUIRE(without.ok());
  struct Row {
    int stride, bands;
    double rms, worst, rms_without;
  };
  std::vector<Row> rows;
  for (const auto& [stride, bands] : {std::pair{1, 2}, std::pair{1, 4}, std::pair{1, 6}, std::pair{2, 4}, std::pair{4, 4}}) {
    CubeFieldSettings fs;
    fs.probe_stride = stride;
    fs.max_probes = 0;
    fs.bands = bands;
    fs.cube_subcells = 1;
    const CubeField field = field_of(m, l, bake, s, fs);
    const std::vector<float> img = field_image(m, l, bake, field, cam, s);
    double sq = 0.0, worst = 0.0, sq_without = 0.0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < img.size(); ++i) {
      if (ref->transmittance[i] > 0.999f) continue;
      const double r = ref->radiance[i];
      const double e = (img[i] - r) / r, e0 = (without->radiance[i] - r) / r;
      sq += e * e;
      sq_without += e0 * e0;
      worst = std::max(worst, std::abs(e));
      ++n;
    }
    REQUIRE(n > 100);
    // The ball's core and the empty corners are not next to a thin voxel at stride 1.
    CHECK(field.probes_rendered > 0);
    if (stride == 1) CHECK(field.probes_rendered < field.probe_count());
    rows.push_back({stride, bands, std::sqrt(sq / double(n)), worst, std::sqrt(sq_without / double(n))});
    std::printf("cube field vs per-pixel cubes (soft ball, 32x24, %zu cloud pixels): probe stride %d, L %d (%llu probes): "
                "relative RMS %.3e, worst %.3e (without the segments: RMS %.3e)\n",
                n, stride, bands, static_cast<unsigned long long>(field.probes_rendered), rows.back().rms, worst,
                rows.back().rms_without);
  }
  // Measured (RMS / worst): stride 1 with L 2, 4, 6: 1.2e-2 / 4.4e-2, 8.7e-3 / 2.7e-2, 9.3e-3 /
  // 4.1e-2; L 4 at stride 2, 4: 1.7e-2 / 7.5e-2, 2.8e-2 / 1.1e-1; the segments themselves move
  // the image by 1.05e-1 RMS. Probe interpolation costs more than the band cut beyond L 4.
  for (const Row& r : rows) CHECK(r.rms < 0.35 * r.rms_without);
  CHECK(rows[1].rms < 0.015);
  CHECK(rows[1].worst < 0.05);
  CHECK(rows[4].rms < 0.04);
}

TEST_CASE("Cube field: a thin conservative box in a uniform sky looks like the sky through the frame's sources", "[null]") {
  // Albedo 1 in a uniform radiance 1: the exact radiance is 1 along every ray. A uniform cube has
  // only band 0, so the field's cut loses nothing there and the closed form sums every order.
  CloudMedium m = uniform_box(0.08);
  m.albedo = 1.0;
  CloudLighting sky;
  sky.sky_zenith = sky.sky_horizon = 1.0;
  const CloudBake bake = baked(m, sky, 0.1);
  const CloudCamera cam = camera_on(m, 12, 9);
  GatherSettings s;
  s.low_density = true;
  const CubeField field = field_of(m, sky, bake, s, {});
  const std::vector<float> img = field_image(m, sky, bake, field, cam, s);
  auto off = gather_cloud(m, sky, bake, cam, GatherSettings{});
  REQUIRE(off.ok());
  double worst_off = 0.0, worst_on = 0.0;
  for (std::size_t i = 0; i < img.size(); ++i) {
    if (off->transmittance[i] > 0.999f) continue;
    worst_off = std::max(worst_off, std::abs(1.0 - double(off->radiance[i])));
    worst_on = std::max(worst_on, std::abs(1.0 - double(img[i])));
  }
  std::printf("cube field furnace (voxel optical depth 0.08, albedo 1): worst |L - 1| %.4e without the segments, %.4e with the field\n",
              worst_off, worst_on);
  CHECK(worst_on < 0.03);
  CHECK(worst_on < 0.25 * worst_off);
}

TEST_CASE("Cube field: bit-identical for 0 and 3 worker threads; probes only where thin voxels are", "[null]") {
  const CloudMedium m = soft_ball();
  const CloudLighting l = sun_and_sky();
  const CloudBake bake = baked(m, l, 0.1);
  GatherSettings s;
  s.low_density = true;
  CubeFieldSettings fs;
  fs.probe_stride = 2;
  brume::jobs::JobSystem serial({.worker_threads = 0u});
  brume::jobs::JobSystem js({.worker_threads = 3u});
  const CubeField a = field_of(m, l, bake, s, fs, brume::jobs::ParallelFor(serial));
  const CubeField b = field_of(m, l, bake, s, fs, brume::jobs::ParallelFor(js));
  CHECK(a.coefficients == b.coefficients);
  CHECK(a.size == std::array<std::uint32_t, 3>{7, 6, 7});
  CHECK(a.probes_rendered > 0);
  // The probe budget raises the stride: 14 x 12 x 14 voxels at stride 1 are 2352 probes, at 2 294.
  fs.probe_stride = 1;
  fs.max_probes = 400;
  const CubeField budget = field_of(m, l, bake, s, fs);
  CHECK(budget.stride == 2);
  CHECK(budget.coefficients == a.coefficients);
  // A cloud without thin voxels renders no probe.
  const CloudMedium dense = uniform_box(2.0);
  const CubeField none = field_of(dense, l, baked(dense, l, 0.1), s, fs);
  CHECK(none.probes_rendered == 0);
}

TEST_CASE("Cube field: bad settings are refused by name", "[null]") {
  const auto refused = [](CubeFieldSettings s, const char* field) {
    const auto st = validate(s);
    REQUIRE_FALSE(st.ok());
    CHECK(st.error().message.find(field) != std::string::npos);
  };
  CHECK(validate(CubeFieldSettings{}).ok());
  CubeFieldSettings s;
  s.probe_stride = 0;
  refused(s, "probe_stride");
  s = {};
  s.probe_stride = 33;
  refused(s, "probe_stride");
  s = {};
  s.cube_subcells = 17;
  refused(s, "cube_subcells");
  s = {};
  s.bands = kMaxCubeFieldBands + 1;
  refused(s, "bands");
  s = {};
  s.bands = -1;
  refused(s, "bands");
}

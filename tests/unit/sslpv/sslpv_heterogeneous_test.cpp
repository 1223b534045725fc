// A heterogeneous TranslucentMaterial (a density grid scaling sigma_a and sigma_s') reaches the SSLPV
// grid: component -> GpuScene -> the module's per-cell medium. The density grid is stretched over the
// block's world box with its values at the grid cells' centres, read trilinearly and clamped past them.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "brume/rhi/null/null_device.hpp"
#include "brume/sslpv/lpv_medium.hpp"
#include "sslpv_frame.hpp"

using namespace brume;

namespace {

constexpr double kSigmaA[3] = {2.0, 1.0, 3.0};  // sslpv_scene's block
constexpr double kSigmaS = 12.0;

scene::SceneData veined_scene(scene::DensityGrid grid) {
  scene::SceneData s = test::sslpv_scene();
  s.grids.push_back(std::move(grid));
  s.materials[1].translucent->density_grid = 0;
  return s;
}

struct Medium {
  std::vector<float> buf;
  sslpv::GridDims dims;
  double cell = 0.0;
  std::size_t padded = 0;
  [[nodiscard]] const float* band(int b, int ch) const {
    return buf.data() + (SSLPV_GRID_MEDIUM + 3 * static_cast<std::size_t>(b) + static_cast<std::size_t>(ch)) * padded;
  }
};

Medium frame_medium(scene::SceneData s) {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs, std::move(s));
  REQUIRE(f.module().set_parameter("sslpv.remove_exiting", "false").ok());
  REQUIRE(f.module().set_parameter("sslpv.steps", "1").ok());
  (void)f.render();
  Medium m;
  m.buf = f.grids();
  m.dims = f.module().last_frame().dims;
  m.cell = f.module().last_frame().cell_m;
  m.padded = std::size_t{m.dims.nx + 2} * (m.dims.ny + 2) * (m.dims.nz + 2);
  return m;
}

}  // namespace

TEST_CASE("A density grid of ones gives the homogeneous medium bit for bit", "[sslpv][null]") {
  const Medium plain = frame_medium(test::sslpv_scene());
  scene::DensityGrid ones{"ones", {3, 2, 2}, std::vector<float>(12, 1.0f)};
  const Medium veined = frame_medium(veined_scene(ones));
  REQUIRE(plain.buf.size() == veined.buf.size());
  for (int b = 0; b < 2; ++b)
    for (int ch = 0; ch < 3; ++ch) CHECK(std::memcmp(plain.band(b, ch), veined.band(b, ch), plain.padded * sizeof(float)) == 0);
}

TEST_CASE("A two-value density grid across the block scales sigma per cell: plain at one end, 4x at the other, a ramp between",
          "[sslpv][null]") {
  // Values 1 (x < 0) and 4 (x > 0) at the centres of two grid cells, u = 1/4 and 3/4 of the block's width.
  const Medium m = frame_medium(veined_scene({"veins", {2, 1, 1}, {1.0f, 4.0f}}));
  const double cell = m.cell;
  const double block_lo = static_cast<double>(test::kBlockCentre.x - test::kBlockHalf.x);
  const double block_w = 2.0 * static_cast<double>(test::kBlockHalf.x);
  sslpv::LpvGrid index_of(m.dims);
  std::size_t plain_cells = 0, dense_cells = 0, ramp_cells = 0;
  for (int ch = 0; ch < 3; ++ch) {
    INFO("channel " << ch);
    // The clamped ends against whole homogeneous media of density 1 and 4 (the module's arithmetic on sigma * 4).
    auto one = sslpv::LpvMedium::homogeneous(m.dims, {.sigma_t = kSigmaA[ch], .sigma_s_prime = 1.0 - std::exp(-kSigmaS * cell), .g = 0.0}, cell);
    auto four = sslpv::LpvMedium::homogeneous(
        m.dims, {.sigma_t = kSigmaA[ch] * 4.0, .sigma_s_prime = 1.0 - std::exp(-kSigmaS * 4.0 * cell), .g = 0.0}, cell);
    REQUIRE(one.ok());
    REQUIRE(four.ok());
    for (std::uint32_t z = 0; z < m.dims.nz; ++z)
      for (std::uint32_t y = 0; y < m.dims.ny; ++y)
        for (std::uint32_t x = 0; x < m.dims.nx; ++x) {
          const std::size_t i = index_of.index(x, y, z);
          const double u = (-0.5 + cell * (x + 0.5) - block_lo) / block_w;  // the volume's origin is x = -0.5
          if (u <= 0.25) {
            CHECK(m.band(0, ch)[i] == one->band0()[i]);
            CHECK(m.band(1, ch)[i] == one->band1()[i]);
            plain_cells += ch == 0;
          } else if (u >= 0.75) {
            CHECK(m.band(0, ch)[i] == four->band0()[i]);
            CHECK(m.band(1, ch)[i] == four->band1()[i]);
            dense_cells += ch == 0;
          } else {
            const double d = 1.0 + 3.0 * (2.0 * u - 0.5);
            const double a = std::exp(-kSigmaA[ch] * d * cell);
            CHECK(m.band(0, ch)[i] == Approx(a).epsilon(1e-6));
            CHECK(m.band(1, ch)[i] == Approx(a * std::exp(-kSigmaS * d * cell)).epsilon(1e-6));
            // Strictly between the two ends.
            CHECK(m.band(0, ch)[i] < one->band0()[i]);
            CHECK(m.band(0, ch)[i] > four->band0()[i]);
            ramp_cells += ch == 0;
          }
        }
  }
  CHECK(plain_cells > 0);
  CHECK(dense_cells > 0);
  CHECK(ramp_cells > 0);
}

TEST_CASE("A translucent material's density grid is checked at upload: index and values, the field named", "[sslpv][null]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  {
    scene::SceneData s = veined_scene({"veins", {2, 1, 1}, {1.0f, 4.0f}});
    s.materials[1].translucent->density_grid = 3;
    render::GpuScene gpu;
    const Status st = gpu.upload(*dev, s);
    REQUIRE_FALSE(st.ok());
    CHECK_THAT(st.error().message, Catch::Contains("materials[1].translucent.density_grid = 3"));
    gpu.release(*dev);
  }
  {
    scene::SceneData s = veined_scene({"veins", {2, 1, 1}, {1.0f, -0.5f}});
    render::GpuScene gpu;
    const Status st = gpu.upload(*dev, s);
    REQUIRE_FALSE(st.ok());
    CHECK_THAT(st.error().message, Catch::Contains("materials[1].translucent.density_grid = 0"));
    gpu.release(*dev);
  }
  {
    scene::SceneData s = veined_scene({"veins", {2, 1, 1}, {1.0f, 4.0f}});
    render::GpuScene gpu;
    REQUIRE(gpu.upload(*dev, s).ok());
    REQUIRE(gpu.translucent_materials().size() == 1);
    CHECK(gpu.translucent_materials()[0].density.values == std::vector<float>{1.0f, 4.0f});
    gpu.release(*dev);
  }
}

TEST_CASE("A density of zero is a clear medium: no absorption, no scattering, factors exactly 1", "[sslpv][null]") {
  const Medium m = frame_medium(veined_scene({"clear", {1, 1, 1}, {0.0f}}));
  sslpv::LpvGrid index_of(m.dims);
  for (int b = 0; b < 2; ++b)
    for (int ch = 0; ch < 3; ++ch)
      for (std::uint32_t z = 0; z < m.dims.nz; ++z)
        for (std::uint32_t y = 0; y < m.dims.ny; ++y)
          for (std::uint32_t x = 0; x < m.dims.nx; ++x) REQUIRE(m.band(b, ch)[index_of.index(x, y, z)] == 1.0f);
}

// SslpvModule on GL against the same frame on the null device (the passes' CPU twins): the grid g_0
// after injection, g_8 and g_32 with their accumulations, and the composed 160x90 frame.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "sslpv_frame.hpp"

using namespace brume;

namespace {

struct GridDiff {
  double rel_l1 = 0.0;    // sum |gl - null| / sum |null| over the interior
  double rel_peak = 0.0;  // max |gl - null| / max |null|
};

GridDiff compare(const std::vector<float>& a, const std::vector<float>& b, sslpv::GridDims d, std::uint32_t base) {
  double diff = 0.0, norm = 0.0, worst = 0.0, peak = 0.0;
  for (int ch = 0; ch < 3; ++ch) {
    const sslpv::LpvGrid ga = test::grid_channel(a, d, base, ch), gb = test::grid_channel(b, d, base, ch);
    for (int k = 0; k < 4; ++k)
      for (std::uint32_t z = 0; z < d.nz; ++z)
        for (std::uint32_t y = 0; y < d.ny; ++y)
          for (std::uint32_t x = 0; x < d.nx; ++x) {
            const double va = ga.at(k, x, y, z), vb = gb.at(k, x, y, z);
            REQUIRE(std::isfinite(va));
            diff += std::fabs(va - vb);
            norm += std::fabs(vb);
            worst = std::max(worst, std::fabs(va - vb));
            peak = std::max(peak, std::fabs(vb));
          }
  }
  REQUIRE(norm > 0.0);
  return {diff / norm, worst / peak};
}

}  // namespace

TEST_CASE("SSLPV grids on GL match the null device's after injection, 8 and 32 steps", "[gl][sslpv]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame a(**gl, jobs), b(*null, jobs);
  // Budget: the RSMs come from two rasterisers (texel positions differ in the last bits) and GL may
  // contract multiply-adds into FMAs; the propagation is linear and contracting, so the injected
  // difference carries through and does not grow. Measured on llvmpipe (Mesa 22.3): relative L1
  // 8.1e-8 (g_0), 9.0e-8 (g_8), 8.7e-8 (g_32), worst cell 2.8e-7 of the peak; bounds 1e-6 and 2e-6.
  // A texel moved into the neighbour cell would cost ~1e-3 of the peak and fail them.
  for (const int steps : {1, 8, 32}) {
    for (auto* f : {&a, &b}) REQUIRE(f->module().set_parameter("sslpv.steps", std::to_string(steps)).ok());
    (void)a.render();
    (void)b.render();
    const sslpv::SslpvFrameInfo& info = b.module().last_frame();
    REQUIRE(a.module().last_frame().active);
    const std::vector<float> ga = a.grids(), gb = b.grids();
    REQUIRE(ga.size() == gb.size());
    const GridDiff cur = compare(ga, gb, info.dims, b.module().current_grid_base());
    WARN("steps " << steps << ": current grid relative L1 " << cur.rel_l1 << ", worst cell " << cur.rel_peak);
    CHECK(cur.rel_l1 < 1e-6);
    CHECK(cur.rel_peak < 2e-6);
    if (steps >= 2) {
      const GridDiff acc = compare(ga, gb, info.dims, SSLPV_GRID_ACCUM);
      WARN("steps " << steps << ": accumulation relative L1 " << acc.rel_l1 << ", worst cell " << acc.rel_peak);
      CHECK(acc.rel_l1 < 1e-6);
      CHECK(acc.rel_peak < 2e-6);
    }
  }
}

TEST_CASE("The SSLPV frame on GL matches the null device's", "[gl][sslpv]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame a(**gl, jobs), b(*null, jobs);
  test::SslpvFrame a0(**gl, jobs, false), b0(*null, jobs, false);
  const std::vector<float> ia = a.render(), ib = b.render(), ia0 = a0.render(), ib0 = b0.render();
  const std::vector<float> nrm = b.normals();
  // What SSLPV added on each device, on the translucent pixels both G-buffers agree on.
  double peak = 0.0;
  for (std::size_t i = 0; i < ib.size(); ++i) peak = std::max(peak, static_cast<double>(ib[i] - ib0[i]));
  REQUIRE(peak > 0.0);
  double sum_diff = 0.0, sum = 0.0, worst = 0.0;
  std::size_t pixels = 0;
  for (std::size_t p = 0; p < std::size_t{test::kSslpvW} * test::kSslpvH; ++p) {
    if (render::translucent_index_of(nrm[4 * p + 3]) < 0) continue;
    ++pixels;
    for (std::size_t c = 0; c < 3; ++c) {
      const double da = ia[4 * p + c] - ia0[4 * p + c], db = ib[4 * p + c] - ib0[4 * p + c];
      sum_diff += std::fabs(da - db);
      sum += std::fabs(db);
      worst = std::max(worst, std::fabs(da - db) / peak);
    }
  }
  REQUIRE(pixels > 400);
  WARN("subsurface radiance GL vs null: relative L1 " << sum_diff / sum << ", worst pixel " << worst << " of the peak");
  // Budget: the grid difference above (1e-6), GL's trilinear filtering (the driver's weight precision
  // against the CPU twin's float weights) and the rgba16f SceneColor on both sides (2^-11 of the
  // pixel). Measured: relative L1 8.1e-4, worst pixel
  // 2.5e-3 of the peak; bounds 3e-3 and 1e-2.
  CHECK(sum_diff / sum < 3e-3);
  CHECK(worst < 1e-2);
}

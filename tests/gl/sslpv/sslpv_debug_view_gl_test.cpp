// sslpv.debug_view = cells | flux | sh_lobes on GL against the null device's twin (sslpv_debug_kernel.cpp),
// on the translucent pixels of the 160x90 frame.
#include <catch2/catch.hpp>
#include <cmath>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "sslpv_frame.hpp"

using namespace brume;

TEST_CASE("The SSLPV grid debug views on GL match the null device's", "[gl][sslpv]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto gl = rhi::create_gl_device({});
  REQUIRE(gl.ok());
  auto null = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame a(**gl, jobs), b(*null, jobs);
  for (const char* view : {"cells", "flux", "sh_lobes"}) {
    INFO(view);
    REQUIRE(a.module().set_parameter("sslpv.debug_view", view).ok());
    REQUIRE(b.module().set_parameter("sslpv.debug_view", view).ok());
    const std::vector<float> ia = a.render(), ib = b.render();
    const std::vector<float> nrm = b.normals();
    double sum_diff = 0.0, sum = 0.0;
    std::size_t pixels = 0, differ = 0;
    for (std::size_t p = 0; p < std::size_t{test::kSslpvW} * test::kSslpvH; ++p) {
      if (render::translucent_index_of(nrm[4 * p + 3]) < 0) continue;
      ++pixels;
      bool off = false;
      for (std::size_t c = 0; c < 3; ++c) {
        const double d = std::fabs(static_cast<double>(ia[4 * p + c]) - ib[4 * p + c]);
        sum_diff += d;
        sum += std::fabs(static_cast<double>(ib[4 * p + c]));
        off = off || d > 2e-3 * std::fabs(static_cast<double>(ib[4 * p + c])) + 1e-6;
      }
      differ += off;
    }
    REQUIRE(pixels > 400);
    REQUIRE(sum > 0.0);
    const double frac = static_cast<double>(differ) / static_cast<double>(pixels);
    WARN(view << " GL vs null: relative L1 " << sum_diff / sum << ", pixels beyond half precision " << frac);
    // cells and sh_lobes read the nearest cell: a pixel whose point lies within rounding of a cell face
    // may read the neighbour on one device (the two rasterisers' depths differ in the last bits);
    // flux is trilinear, so its budget is sslpv-render's (filter weights, rgba16f).
    // Measured on llvmpipe (Mesa 22.3): relative L1 3.6e-4 (cells), 3.4e-4 (flux), 3.4e-4 (sh_lobes),
    // no pixel beyond half precision; bounds 1e-3 and 2 %.
    CHECK(sum_diff / sum < 1e-3);
    if (std::string(view) != "flux") CHECK(frac < 0.02);
  }
}

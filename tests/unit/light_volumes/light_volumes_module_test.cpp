// LightVolumesModule on the null device: its CPU twins against the double reference of the same
// shadow map, bit-identical frames for 1 and 3 threads, nothing added where nothing casts a shadow,
// parameters and bad descs.
#include <catch2/catch.hpp>

#include "brume/airlight/airlight_module.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_volumes_frame.hpp"

using namespace brume;
using namespace brume::light_volumes;

namespace {

struct Errors {
  double mean = 0.0, worst = 0.0, peak = 0.0;
  std::uint32_t worst_x = 0, worst_y = 0;
};

// Every `stride`-th pixel in x and y against the reference; relative to max(ref, 1% of the frame's peak).
Errors compare(const test::FrameResult& r, const test::FrameReference& ref, std::uint32_t stride) {
  std::vector<double> want;
  Errors e;
  for (std::uint32_t y = 0; y < test::kFrameH; y += stride)
    for (std::uint32_t x = 0; x < test::kFrameW; x += stride) {
      want.push_back(ref.la(x, y));
      e.peak = std::max(e.peak, want.back());
    }
  std::size_t k = 0;
  for (std::uint32_t y = 0; y < test::kFrameH; y += stride)
    for (std::uint32_t x = 0; x < test::kFrameW; x += stride, ++k) {
      const double got = r.inscatter[(std::size_t{y} * test::kFrameW + x) * 4];
      REQUIRE(std::isfinite(got));
      const double err = std::abs(got - want[k]) / std::max(want[k], 0.01 * e.peak);
      e.mean += err;
      if (err > e.worst) e = {e.mean, err, e.peak, x, y};
    }
  e.mean /= static_cast<double>(k);
  return e;
}

}  // namespace

TEST_CASE("Light volumes on the null device equal the double reference of the same shadow map", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  for (const test::FrameCase& c : test::kFrameCases) {
    SECTION(c.name) {
      test::LightVolumesFrame frame(*device, jobs, c.kind);
      const test::FrameResult r = frame.render(c);
      const test::FrameReference ref(r, frame.view(), c.g);
      REQUIRE(ref.faces() > 0);
      const Errors e = compare(r, ref, 4);
      REQUIRE(e.peak > 0.0);
      INFO("mean " << e.mean << ", worst " << e.worst << " at (" << e.worst_x << ", " << e.worst_y << ")");
      WARN(c.name << ": null vs reference, mean " << e.mean << ", worst " << e.worst << " at (" << e.worst_x << ", "
                  << e.worst_y << "), faces " << r.faces);
      CHECK(e.mean <= 5e-3);
    }
  }
}

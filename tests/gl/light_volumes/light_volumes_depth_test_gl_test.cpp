// The depth-tested accumulate on GL gives the frame of the accumulate without a depth test (see
// the null suite's light_volumes_depth_test_test.cpp for why: the culled crossings' sum is the
// scene terms'). On GL the raster's depth test (llvmpipe's interpolated window depth against the
// copied D32F scene depth) and the scene term's inside test (the mesh's surface in the face's
// window depth) are different arithmetic, so a crossing within float noise of d (1 + push) may be
// counted by both or neither: the worst pixel is stated.
#include <catch2/catch.hpp>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "frame_gap.hpp"

using namespace brume;
using namespace brume::light_volumes;

TEST_CASE("The depth-tested light-volume frame on GL equals the frame without the depth test", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  struct Case {
    std::size_t frame_case;
    int mesh_step;
  };
  for (const Case k : {Case{0, 1}, Case{4, 3}}) {
    const test::FrameCase& c = test::kFrameCases[k.frame_case];
    INFO(c.name);
    test::FrameResult r[2];
    for (const bool tested : {false, true}) {
      test::LightVolumesFrame::Options o;
      o.desc.depth_test = tested;
      o.desc.mesh_step = k.mesh_step;
      test::LightVolumesFrame frame(**device, jobs, c.kind, o);
      r[tested ? 1 : 0] = frame.render(c);
    }
    REQUIRE(r[0].inscatter.size() == r[1].inscatter.size());
    const test::FrameGap g = test::frame_gap(r[1], r[0], static_cast<int>(r[0].camera.width));
    WARN(c.name << ", step " << k.mesh_step << ": GL depth-tested vs not, mean " << g.mean << ", worst " << g.worst
                << " at (" << g.worst_x << ", " << g.worst_y << "); draws " << r[0].faces << " -> " << r[1].faces
                << "; peak " << g.peak);
    CHECK(g.peak > 0.0);
    CHECK(r[1].faces > r[0].faces);
    CHECK(g.mean <= 1e-4);
  }
}

// The depth-tested accumulate gives the frame of the accumulate without a depth test: the faces
// behind the visible surface, which the test culls, sum to G(d) n(d) per face (a closed volume's
// crossings beyond the surface telescope), and each face's full-screen scene term adds exactly
// that. Were the depth test not applied, the scene terms would count those crossings twice; were
// the terms missing, they would be lost: either way the frames would differ by the in-scatter of
// every volume the scene surface lies in.
#include <catch2/catch.hpp>
#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "frame_gap.hpp"

using namespace brume;
using namespace brume::light_volumes;

TEST_CASE("The depth-tested light-volume frame equals the frame without the depth test (null device)", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  // The eye inside the point light's lit volume (the floor and slats lie on the volume's back
  // faces: the surface case the push decides; rays grazing the slats' shadow edges), the four
  // cascades at a coarse mesh step. The frames are not bit-identical (the culled crossings' sum is
  // added in another order), which shows that crossings were culled.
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
      test::LightVolumesFrame frame(*device, jobs, c.kind, o);
      r[tested ? 1 : 0] = frame.render(c);
    }
    REQUIRE(r[0].inscatter.size() == r[1].inscatter.size());
    const test::FrameGap g = test::frame_gap(r[1], r[0], static_cast<int>(r[0].camera.width));
    WARN(c.name << ", step " << k.mesh_step << ": depth-tested vs not, mean " << g.mean << ", worst " << g.worst
                << " at (" << g.worst_x << ", " << g.worst_y << "); draws " << r[0].faces << " -> " << r[1].faces
                << "; peak " << g.peak);
    CHECK(g.peak > 0.0);
    CHECK(r[1].faces > r[0].faces);  // a scene term per face
    CHECK(g.mean <= 1e-4);
  }
}

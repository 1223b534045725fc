// Culling the faces whose volume misses the view pyramid changes no pixel: a face outside every side
// plane of the camera's pyramid has no fragment on the screen, so the frame with culling is the
// frame without it, bit for bit, with fewer draws.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstring>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_volumes_frame.hpp"

using namespace brume;
using namespace brume::light_volumes;

TEST_CASE("Face culling drops draws and leaves the light-volume frame bit-identical (null device)", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  // The point light's cube from below it, looking away (its -z face lies behind the eye), and the
  // spot seen from inside its cone looking down its axis.
  const test::FrameCase cases[] = {
      {"point, looking away from the lamp, g = 0.5", test::LightKind::point, 0.5f, {0.0, 1.5, 2.0}, {0.0, 1.0, 12.0}},
      {"point, looking up past the lamp, g = 0.9", test::LightKind::point, 0.9f, {0.0, 1.0, -3.0}, {0.0, 9.0, -6.0}},
  };
  for (const test::FrameCase& c : cases) {
    INFO(c.name);
    test::FrameResult r[2];
    for (const bool cull : {false, true}) {
      test::LightVolumesFrame::Options o;
      o.desc.cull_faces = cull;
      test::LightVolumesFrame frame(*device, jobs, c.kind, o);
      r[cull ? 1 : 0] = frame.render(c);
    }
    double peak = 0.0;
    for (const float v : r[0].inscatter) peak = std::max(peak, static_cast<double>(v));
    WARN(c.name << ": draws " << r[0].faces << " without culling, " << r[1].faces << " with; peak " << peak);
    CHECK(peak > 0.0);
    CHECK(r[1].faces < r[0].faces);
    REQUIRE(r[0].inscatter.size() == r[1].inscatter.size());
    CHECK(std::memcmp(r[0].inscatter.data(), r[1].inscatter.data(), r[0].inscatter.size() * sizeof(float)) == 0);
  }
}

TEST_CASE("The indexed draw and the draw of one vertex per triangle corner give the same frame bit for bit (null)", "[null]") {
  // The same triangles in the same order, each node's position computed by the same arithmetic:
  // shading a node once or once per corner cannot change a pixel.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  for (const std::size_t ci : {std::size_t{3}, std::size_t{4}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    INFO(c.name);
    test::FrameResult r[2];
    for (const bool indexed : {false, true}) {
      test::LightVolumesFrame::Options o;
      o.desc.indexed_draw = indexed;
      o.desc.mesh_step = 3;
      test::LightVolumesFrame frame(*device, jobs, c.kind, o);
      r[indexed ? 1 : 0] = frame.render(c);
    }
    double peak = 0.0;
    for (const float v : r[0].inscatter) peak = std::max(peak, static_cast<double>(v));
    CHECK(peak > 0.0);
    REQUIRE(r[0].inscatter.size() == r[1].inscatter.size());
    CHECK(std::memcmp(r[0].inscatter.data(), r[1].inscatter.data(), r[0].inscatter.size() * sizeof(float)) == 0);
  }
}

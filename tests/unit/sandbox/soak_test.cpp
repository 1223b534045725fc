// 10,000 frames of the default scene along its camera path on the null device, as
// `brume-sandbox --backend null --frames 10000 --size 32x18 --out DIR` runs them: memory stays
// flat. What could grow is per-frame bookkeeping (graph, pools, framebuffers, timings, report,
// trace), which does not depend on the pixels: the device validates and traces every command
// but runs no draw or dispatch kernel (NullDeviceDesc::execute_kernels), which would otherwise
// cost ~38 ms a frame even at 32x18 with the lanterns' cube maps capped at 64^2. Measured between frame 1,000 (every cache warm, the plot series full) and frame 10,000:
// the bytes live through operator new on every thread (counted exactly by this executable's
// replacement of it), the resident set, and the sizes of what the capture keeps.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "headless_capture.hpp"
#include "live_heap_counter.hpp"
#include "sandbox_session.hpp"

using namespace brume;
namespace fs = std::filesystem;

namespace {

std::int64_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::int64_t size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<std::int64_t>(sysconf(_SC_PAGESIZE));
}

struct Sample {
  std::int64_t live_bytes = 0, rss_bytes = 0;
  std::size_t retained_frames = 0, pending_frames = 0, trace_bytes = 0;
};

}  // namespace

TEST_CASE("10,000 null-device frames along the camera path leave memory flat", "[null][slow]") {
  constexpr std::uint32_t kFrames = 10000, kWarm = 1000;
  const fs::path out = fs::path(BRUME_TEST_WORK_DIR) / "soak";
  fs::remove_all(out);
  sandbox::CliOptions o;
  o.scene = "pavilion";
  o.backend = sandbox::BackendKind::null;
  o.width = 32;
  o.height = 18;
  // The lanterns' cube maps at 64^2, so the pools hold small textures.
  o.max_shadow_resolution = 64;
  o.frames = kFrames;
  o.out_dir = out.string();
  jobs::JobSystem jobs({.worker_threads = 2});
  auto device = rhi::create_null_device({.jobs = &jobs, .execute_kernels = false});
  auto session = sandbox::SandboxSession::create(o, *device, jobs);
  REQUIRE(session.ok());
  auto capture = sandbox::Capture::start(o, **session, device.get(), "null");
  REQUIRE(capture.ok());
  REQUIRE((*capture)->frame_count() == kFrames);

  auto sample = [&] {
    return Sample{test::live_heap_bytes(), resident_bytes(), (*capture)->log().retained_frames(),
                  (*capture)->pending_frames(), device->trace().size()};
  };
  Sample warm, last;
  for (std::uint32_t i = 0; i < kFrames; ++i) {
    const Status s = (*capture)->frame(i);
    INFO("frame " << i << ": " << (s ? std::string() : s.error().message));
    REQUIRE(s.ok());
    if (i + 1 == kWarm) warm = sample();
  }
  last = sample();
  REQUIRE((*capture)->finish().ok());

  const std::int64_t live_growth = last.live_bytes - warm.live_bytes;
  const std::int64_t rss_growth = last.rss_bytes - warm.rss_bytes;
  std::printf("soak: live heap %lld -> %lld bytes (%+lld), RSS %lld -> %lld KiB (%+lld), retained frames %zu -> %zu\n",
              static_cast<long long>(warm.live_bytes), static_cast<long long>(last.live_bytes),
              static_cast<long long>(live_growth), static_cast<long long>(warm.rss_bytes / 1024),
              static_cast<long long>(last.rss_bytes / 1024), static_cast<long long>(rss_growth / 1024),
              warm.retained_frames, last.retained_frames);
  // A timing record that kept every frame would add ~0.3 KiB a frame (measured: the resident
  // set of such a run grows 2.6 MB over 8,500 frames), 2.7 MB between these two samples.
  // 16 KiB over 9,000 frames is under 2 bytes a frame.
  CHECK(live_growth < 16 * 1024);
  // The resident set moves in pages and with the allocator's caches; 1 MiB is far below the
  // unbounded record's growth and far above that noise.
  CHECK(rss_growth < 1024 * 1024);
  // What the capture keeps is bounded by construction; check the bounds hold.
  CHECK(last.retained_frames <= 2 + 1024);
  CHECK(last.pending_frames < graph::FrameGraph::kTimingFrames);
  CHECK(last.trace_bytes == 0);  // cleared after every frame's hash

  // And the streamed report has every frame.
  std::ifstream in(out / "report.json");
  REQUIRE(in);
  const auto report = nlohmann::json::parse(in);
  REQUIRE(report["frames"].size() == kFrames);
  CHECK(report["frames"][kFrames - 1]["index"] == kFrames - 1);
}

// TimingLog: report.json holds every frame in order while memory holds a bounded number; the
// means are the closed-form means of the synthetic times fed in.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "timing_log.hpp"

using namespace brume;
namespace fs = std::filesystem;

namespace {

// Frame i: pass "a" takes i ms on the CPU and 2i ms on the GPU; pass "b" 1 ms CPU, no GPU time.
sandbox::FrameTiming synthetic(std::uint32_t i) {
  sandbox::FrameTiming f;
  f.index = i;
  f.time_s = 0.5 * i;
  f.frame_cpu_ms = 3.0;
  f.passes.push_back({"a", static_cast<double>(i), 2.0 * i});
  f.passes.push_back({"b", 1.0, std::nullopt});
  return f;
}

const sandbox::CaptureInfo kInfo{"pavilion", "null", "null", 160, 90, 0.5};

}  // namespace

TEST_CASE("Means skip the first two frames and equal the closed form", "[null]") {
  const std::uint32_t n = GENERATE(3u, 4u, 10u, 1001u);
  sandbox::TimingLog log;
  for (std::uint32_t i = 0; i < n; ++i) REQUIRE(log.add(synthetic(i)).ok());
  const auto m = log.mean_per_pass();
  REQUIRE(m.size() == 2);
  // Mean of i over i = 2..n-1 is (n + 1) / 2.
  CHECK(m[0].name == "a");
  CHECK(m[0].cpu_ms == Approx((n + 1) / 2.0).epsilon(1e-12));
  REQUIRE(m[0].gpu_ms);
  CHECK(*m[0].gpu_ms == Approx(static_cast<double>(n + 1)).epsilon(1e-12));
  CHECK(m[1].name == "b");
  CHECK(m[1].cpu_ms == 1.0);
  CHECK_FALSE(m[1].gpu_ms);
}

TEST_CASE("With two frames or fewer the last frame stands for the mean", "[null]") {
  const std::uint32_t n = GENERATE(1u, 2u);
  sandbox::TimingLog log;
  for (std::uint32_t i = 0; i < n; ++i) REQUIRE(log.add(synthetic(i)).ok());
  const auto m = log.mean_per_pass();
  REQUIRE(m.size() == 2);
  CHECK(m[0].cpu_ms == static_cast<double>(n - 1));
  CHECK(*m[0].gpu_ms == 2.0 * (n - 1));
}

TEST_CASE("Memory holds at most skip + max_plot_frames frames however long the capture", "[null]") {
  constexpr std::size_t kMaxPlot = 64;
  sandbox::TimingLog log(2, kMaxPlot);
  std::size_t most = 0;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    REQUIRE(log.add(synthetic(i)).ok());
    most = std::max(most, log.retained_frames());
  }
  CHECK(log.frames_added() == 100000);
  CHECK(most <= 2 + kMaxPlot);
  // Thinned, not truncated: the series still spans the capture (at least half the cap kept).
  CHECK(log.retained_frames() >= 2 + kMaxPlot / 2);
}

TEST_CASE("report.json streams every frame in order, with the summary, and the plot is written", "[null]") {
  const fs::path dir = fs::path(BRUME_TEST_WORK_DIR) / "timing_log";
  fs::create_directories(dir);
  const fs::path report = dir / "report.json";
  fs::remove(report);
  constexpr std::uint32_t n = 3000;
  {
    sandbox::TimingLog log(2, 128);
    REQUIRE(log.open_report(report.string(), kInfo).ok());
    for (std::uint32_t i = 0; i < n; ++i) REQUIRE(log.add(synthetic(i)).ok());
    CHECK_FALSE(fs::exists(report));  // only the .tmp until closed
    REQUIRE(log.close_report().ok());
    REQUIRE(log.write_plot((dir / "frame_times.png").string(), kInfo).ok());
  }
  std::ifstream in(report);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["scene"] == "pavilion");
  CHECK(j["backend"] == "null");
  CHECK(j["resolution"] == nlohmann::json({160, 90}));
  CHECK(j["dt_s"] == 0.5);
  REQUIRE(j["frames"].size() == n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto& f = j["frames"][i];
    REQUIRE(f["index"] == i);
    REQUIRE(f["passes"][0]["cpu_ms"] == static_cast<double>(i));
    REQUIRE(f["passes"][0]["gpu_ms"] == 2.0 * i);
    REQUIRE(f["passes"][1]["gpu_ms"].is_null());
  }
  const auto& s = j["mean_per_pass_after_2_frames"];
  REQUIRE(s.size() == 2);
  CHECK(s[0]["mean_cpu_ms"].get<double>() == Approx((n + 1) / 2.0).epsilon(1e-12));
  CHECK(s[1]["mean_gpu_ms"].is_null());
  CHECK(fs::file_size(dir / "frame_times.png") > 0);
}

TEST_CASE("A report never closed is removed, not left half-written", "[null]") {
  const fs::path dir = fs::path(BRUME_TEST_WORK_DIR) / "timing_log_abandoned";
  fs::create_directories(dir);
  const fs::path report = dir / "report.json";
  {
    sandbox::TimingLog log;
    REQUIRE(log.open_report(report.string(), kInfo).ok());
    REQUIRE(log.add(synthetic(0)).ok());
  }
  CHECK_FALSE(fs::exists(report));
  CHECK_FALSE(fs::exists(report.string() + ".tmp"));
}

TEST_CASE("An empty capture still writes a valid report", "[null]") {
  const fs::path dir = fs::path(BRUME_TEST_WORK_DIR) / "timing_log_empty";
  fs::create_directories(dir);
  const fs::path report = dir / "report.json";
  sandbox::TimingLog log;
  REQUIRE(log.open_report(report.string(), kInfo).ok());
  REQUIRE(log.close_report().ok());
  std::ifstream in(report);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["frames"].empty());
  CHECK(j["mean_per_pass_after_2_frames"].empty());
}

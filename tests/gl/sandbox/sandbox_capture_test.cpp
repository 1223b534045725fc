// The README's main job, scaled down: brume-sandbox headless writes frames that are not blank, a
// report with per-pass CPU and GPU times for every frame, and a plot.
#include <stb_image.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace fs = std::filesystem;

namespace {

struct ImageStats {
  int width = 0, height = 0;
  double mean_luma = 0.0;    // 0..255
  double stddev_luma = 0.0;  // spatial variation: a flat frame has ~0
  double bright_fraction = 0.0;  // pixels with luma > 200 (lanterns, lit fog)
};

ImageStats stats_of(const fs::path& png) {
  int w = 0, h = 0, n = 0;
  unsigned char* px = stbi_load(png.string().c_str(), &w, &h, &n, 3);
  REQUIRE(px != nullptr);
  ImageStats s{w, h};
  double sum = 0.0, sum2 = 0.0, bright = 0.0;
  const std::size_t count = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  for (std::size_t i = 0; i < count; ++i) {
    const double y = 0.2126 * px[i * 3] + 0.7152 * px[i * 3 + 1] + 0.0722 * px[i * 3 + 2];
    sum += y;
    sum2 += y * y;
    bright += y > 200.0 ? 1.0 : 0.0;
  }
  stbi_image_free(px);
  s.mean_luma = sum / static_cast<double>(count);
  s.stddev_luma = std::sqrt(std::max(0.0, sum2 / static_cast<double>(count) - s.mean_luma * s.mean_luma));
  s.bright_fraction = bright / static_cast<double>(count);
  return s;
}

int run(const std::string& args) {
  const std::string cmd = std::string(BRUME_SANDBOX_EXE) + " " + args;
  INFO(cmd);
  return std::system(cmd.c_str());
}

}  // namespace

TEST_CASE("Headless capture of the pavilion writes non-blank frames, a per-pass report and a plot", "[gl]") {
  const fs::path out = fs::path(BRUME_TEST_WORK_DIR) / "capture";
  fs::remove_all(out);
  REQUIRE(run("--scene pavilion --headless --frames 4 --size 160x90 --out " + out.string()) == 0);

  for (int i = 0; i < 4; ++i) {
    const auto s = stats_of(out / ("frame_000" + std::to_string(i) + ".png"));
    CHECK(s.width == 160);
    CHECK(s.height == 90);
    // Blank frames (all black, all one colour) have stddev ~0. The lit pavilion in fog has dark sky,
    // a lit floor and bright lanterns: a spread of at least 10 grey levels is far above a flat image
    // and far below what any real frame of this scene shows (~40 when checked by eye).
    CHECK(s.stddev_luma > 10.0);
    CHECK(s.mean_luma > 5.0);
    CHECK(s.mean_luma < 250.0);
  }

  std::ifstream in(out / "report.json");
  REQUIRE(in);
  const auto report = nlohmann::json::parse(in);
  CHECK(report["scene"] == "pavilion");
  CHECK(report["backend"] == "gl");
  REQUIRE(report["frames"].size() == 4);
  for (const auto& f : report["frames"]) {
    REQUIRE(f["passes"].size() >= 3);  // gbuffer, the airlight resolve and the tone map at least
    for (const auto& p : f["passes"]) CHECK(p["cpu_ms"].get<double>() >= 0.0);
  }
  // GPU times arrive a frame or two late; all but the last frame have them, and they are positive.
  for (std::size_t i = 0; i + 1 < report["frames"].size(); ++i)
    for (const auto& p : report["frames"][i]["passes"]) {
      REQUIRE(p["gpu_ms"].is_number());
      CHECK(p["gpu_ms"].get<double>() > 0.0);
    }
  bool has_airlight = false;
  for (const auto& p : report["frames"][0]["passes"]) has_airlight |= p["name"] == "airlight-resolve";
  CHECK(has_airlight);

  const auto plot = stats_of(out / "frame_times.png");
  CHECK(plot.width > 0);
  CHECK(plot.stddev_luma > 5.0);  // axes, bars and labels on a dark background
}

TEST_CASE("User errors end with a non-zero exit code, not a crash", "[gl]") {
  // std::system returns the wait status; 1 and 2 are the sandbox's own error codes, a crash would be a signal.
  const auto exit_code = [](int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -1; };
  CHECK(exit_code(run("--scene no-such-scene --headless --frames 1")) == 1);
  CHECK(exit_code(run("--frames banana")) == 2);
  CHECK(exit_code(run("--camera-path /nonexistent/path.json --headless --frames 1")) == 1);
  CHECK(exit_code(run("--backend vulkan")) == 2);
}

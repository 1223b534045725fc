// report.json's "bakes": a short null capture of the cloudscape (its cloud on a coarse 25 x 20 x 15
// grid so the bake takes milliseconds), the sun moved from the panel's parameters mid-capture.
// Each bake is listed with what started it, its grid, its stages (which are disjoint parts of the
// bake, so their sum cannot exceed its total) and each channel's residual history; the sun set
// by angles is the one the whole frame sees.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "brume/clouds/clouds_module.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/density_grid.hpp"
#include "headless_capture.hpp"
#include "sandbox_fixture.hpp"

namespace fs = std::filesystem;
using namespace brume;

namespace {

constexpr std::uint32_t kGrid[3] = {25, 20, 15};

// The cloudscape's cloud on a grid 4x coarser per axis over the same box and noise.
void coarsen_cloud(ecs::Registry& registry) {
  scene::CloudGridShape shape;
  for (int a = 0; a < 3; ++a) {
    shape.cell_m[a] *= static_cast<float>(shape.size[a]) / static_cast<float>(kGrid[a]);
    shape.size[a] = kGrid[a];
  }
  int volumes = 0;
  registry.view<const scene::CloudVolume>().each([&](ecs::Entity e, const scene::CloudVolume&) {
    auto* g = registry.try_get<scene::DensityGrid>(e);
    REQUIRE(g != nullptr);
    *g = scene::cloud_density_grid(1, shape);
    ++volumes;
  });
  REQUIRE(volumes == 1);
}

void check_bake(const nlohmann::json& b, double tolerance) {
  INFO(b.dump());
  CHECK(b["module"] == "clouds");
  CHECK(b["error"].is_null());
  CHECK(b["grid"] == nlohmann::json({kGrid[0], kGrid[1], kGrid[2]}));
  REQUIRE(b["shown_frame"].is_number());
  CHECK(b["shown_frame"].get<std::uint64_t>() >= b["started_frame"].get<std::uint64_t>());
  const double total = b["total_ms"].get<double>();
  CHECK(total > 0.0);
  double sum = 0.0;
  for (const char* stage : {"incident_ms", "assemble_ms", "solve_ms", "clear_air_ms", "cube_field_ms", "upload_ms"}) {
    INFO(stage);
    REQUIRE(b["stages"].contains(stage));
    const double ms = b["stages"][stage].get<double>();
    CHECK(ms >= 0.0);
    sum += ms;
  }
  CHECK(b["stages"]["incident_ms"].get<double>() > 0.0);
  CHECK(sum <= total);
  REQUIRE(b["solves"].size() == 3);
  for (std::uint32_t c = 0; c < 3; ++c) {
    const auto& s = b["solves"][c];
    CHECK(s["channel"] == c);
    const auto cycles = s["cycles"].get<std::uint32_t>();
    CHECK(cycles > 0);
    const auto history = s["residual_history"].get<std::vector<double>>();
    REQUIRE(history.size() == cycles + 1);
    CHECK(history.front() == 1.0);  // relative to the right-hand side, from phi = 0
    CHECK(history.back() <= tolerance);
    CHECK(s["clear_air_cycles"].size() == b["clear_air_iterations"].get<std::size_t>());
  }
}

}  // namespace

TEST_CASE("report.json lists every cloud bake with its trigger, stages within its total and residual histories", "[null]") {
  test::SandboxFixture f;
  // The low-density cube field is off: it would double each bake's cost (its stage is still listed, 0).
  REQUIRE(f.open("cloudscape", {{"clouds.low_density", "false"}}).ok());
  coarsen_cloud(f.session->registry());
  auto* clouds = dynamic_cast<clouds::CloudsModule*>(f.session->renderer().module("clouds"));
  REQUIRE(clouds != nullptr);

  const fs::path dir = fs::path(BRUME_TEST_WORK_DIR) / "bake_report";
  fs::remove_all(dir);
  sandbox::CliOptions o;
  o.scene = "cloudscape";
  o.width = 160;
  o.height = 90;
  o.dt = 0.1;
  o.frames = 6;
  o.out_dir = dir.string();
  auto capture = sandbox::Capture::start(o, *f.session, f.device.get(), "null");
  REQUIRE(capture.ok());
  auto& c = **capture;
  // Frame 0 waits for the first bake.
  REQUIRE(c.frame(0).ok());
  REQUIRE(c.frame(1).ok());
  // The panel moves the sun; the next frames re-bake, then it is drawn.
  REQUIRE(f.session->parameters().set("clouds.sun_elevation_deg", "8").ok());
  REQUIRE(f.session->parameters().set("clouds.sun_azimuth_deg", "200").ok());
  REQUIRE(c.frame(2).ok());
  clouds->wait_for_bake();
  for (std::uint32_t i = 3; i < 6; ++i) REQUIRE(c.frame(i).ok());
  // The whole frame sees the sun the cloud was baked for: the scene's light was turned to it.
  const double el = 8.0 * std::numbers::pi / 180.0, az = 200.0 * std::numbers::pi / 180.0;
  const glm::dvec3 expected = -glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
  REQUIRE_FALSE(f.session->frame_view().directional_lights.direction.empty());
  CHECK(glm::length(glm::dvec3(f.session->frame_view().directional_lights.direction[0]) - expected) < 1e-6);
  CHECK(glm::length(clouds->current_bake()->lighting[0].sun_travel - expected) < 1e-6);
  REQUIRE(c.finish().ok());

  std::ifstream in(dir / "report.json");
  REQUIRE(in);
  const auto report = nlohmann::json::parse(in);
  REQUIRE(report["frames"].size() == 6);
  const auto& bakes = report["bakes"];
  REQUIRE(bakes.size() == 2);
  CHECK(bakes[0]["trigger"] == "first bake");
  CHECK(bakes[0]["started_frame"] == 0);
  CHECK(bakes[0]["shown_frame"] == 0);  // the capture's frame 0 waited for it
  CHECK(bakes[1]["trigger"] == "sun direction");
  CHECK(bakes[1]["started_frame"] == 2);
  for (const auto& b : bakes) check_bake(b, 1e-8);
}

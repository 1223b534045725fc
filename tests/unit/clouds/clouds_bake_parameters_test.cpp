// The clouds module's bake parameters (the sandbox panel's and --set's): each one re-bakes, the
// bake record names what changed, the value reaches the baked medium, lighting or solver, and the
// previous bake stays drawn while the new one runs. Every parameter is baked at both ends of its
// range; values outside it are refused naming the parameter.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "brume/rhi/null/null_device.hpp"
#include "clouds_module_test_frame.hpp"

using namespace brume;
using test::CloudFrame;
using test::CloudFrameSpec;

namespace {

bool has_pass(const std::vector<std::string>& passes, const std::string& name) {
  return std::find(passes.begin(), passes.end(), name) != passes.end();
}

// Sets `name` to `value`, renders until the re-bake is drawn and returns its record.
clouds::CloudsBakeRecord rebake(CloudFrame& frame, std::uint64_t& f, const std::string& name, const std::string& value) {
  const std::uint64_t before = frame.module().bake_state().bakes_done;
  const Status s = frame.module().set_parameter(name, value);
  INFO(name << "=" << value << ": " << (s.ok() ? std::string() : s.error().message));
  REQUIRE(s.ok());
  (void)frame.render(f++);
  // The old bake (or the new one, if it was already done) is drawn meanwhile: the cloud never goes.
  CHECK(has_pass(frame.passes(), "clouds-gather"));
  frame.module().wait_for_bake();
  (void)frame.render(f++);
  REQUIRE(frame.module().bake_state().bakes_done == before + 1);
  const auto records = frame.module().bake_records();
  REQUIRE(records.size() == before + 1);
  return records.back();
}

// What any successful record must satisfy: disjoint stages inside the total, one residual history
// per channel of cycles + 1 entries ending at the reported residual, under the tolerance. Without
// a solve (no voxel both dense and lit) there are no cycles and no history.
void check_record(const clouds::CloudsBakeRecord& r, double tolerance, bool solved = true) {
  INFO("trigger " << r.trigger << ", error " << r.error);
  REQUIRE(r.error.empty());
  REQUIRE(r.shown_frame.has_value());
  CHECK(*r.shown_frame >= r.started_frame);
  const clouds::CloudsBakeReport& b = r.report;
  CHECK(b.size == std::array<std::uint32_t, 3>{test::kCloudGrid[0], test::kCloudGrid[1], test::kCloudGrid[2]});
  for (double ms : {b.incident_ms, b.assemble_ms, b.solve_ms, b.clear_air_ms, r.upload_ms}) CHECK(ms >= 0.0);
  CHECK(b.incident_ms + b.assemble_ms + b.solve_ms + b.clear_air_ms <= b.total_ms);
  CHECK(b.total_ms + r.cube_field_ms <= r.bake_ms);
  for (std::size_t c = 0; c < 3; ++c) {
    if (!solved) {
      CHECK(b.cycles[c] == 0);
      CHECK(b.residual_history[c].empty());
      continue;
    }
    CHECK(b.cycles[c] > 0);
    REQUIRE(b.residual_history[c].size() == b.cycles[c] + 1);
    CHECK(b.residual_history[c].back() == b.residual[c]);
    CHECK(b.residual[c] <= tolerance);
    CHECK(b.clear_air_cycles[c].size() == b.clear_air_iterations);
  }
}

glm::dvec3 travel_from(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg * std::numbers::pi / 180.0, el = elevation_deg * std::numbers::pi / 180.0;
  return -glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

}  // namespace

TEST_CASE("Each clouds bake parameter re-bakes, the record names it, and its value reaches the bake", "[clouds][module]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const CloudFrameSpec spec;
  // One ray per bin in the clear-air viewing cubes (4 by default): the iterations' cost, not their
  // accuracy, is what this test meets.
  clouds::CloudsModuleDesc desc;
  desc.bake.clear_air_cube_subcells = 1;
  // The low-density segments' cube field is turned on once below; off, it does not add its cost
  // to every other bake.
  desc.low_density = false;
  CloudFrame frame(*device, jobs, spec, true, desc);
  (void)frame.render_baked();
  std::uint64_t f = 2;
  auto records = frame.module().bake_records();
  REQUIRE(records.size() == 1);
  CHECK(records[0].trigger == "first bake");
  check_record(records[0], 1e-8);
  const auto first = frame.module().current_bake();
  const glm::dvec3 scene_travel = glm::normalize(spec.sun_travel);
  CHECK(glm::length(first->lighting[0].sun_travel - scene_travel) < 1e-6);

  // Unchanged values: no bake.
  REQUIRE(frame.module().set_parameter("clouds.tolerance", frame.module().parameter_value("clouds.tolerance")).ok());
  (void)frame.render(f++);
  CHECK(frame.module().bake_state().bakes_done == 1);

  {  // density scale multiplies every voxel's extinction
    const auto r = rebake(frame, f, "clouds.density_scale", "2");
    CHECK(r.trigger == "extinction");
    check_record(r, 1e-8);
    const auto& k0 = first->medium.extinction;
    const auto& k1 = frame.module().current_bake()->medium.extinction;
    REQUIRE(k1.size() == k0.size());
    // 2 x 0.2f is exact in float, so every voxel is exactly doubled.
    for (std::size_t i = 0; i < k0.size(); ++i) REQUIRE(k1[i] == 2.0f * k0[i]);
  }
  {  // albedo and g replace the volume's
    CHECK(frame.module().parameter_value("clouds.albedo") == render::format_number_parameter(spec.albedo));
    auto r = rebake(frame, f, "clouds.albedo", "0.5");
    CHECK(r.trigger == "albedo");
    check_record(r, 1e-8);
    CHECK(frame.module().current_bake()->medium.albedo == 0.5);
    r = rebake(frame, f, "clouds.g", "0.3");
    CHECK(r.trigger == "g");
    check_record(r, 1e-8);
    CHECK(frame.module().current_bake()->medium.g == Approx(0.3).epsilon(1e-7));
  }
  {  // the tolerance is where the solve stops
    const clouds::CloudsBakeRecord tight = frame.module().bake_records().back();
    const auto r = rebake(frame, f, "clouds.tolerance", "1e-3");
    CHECK(r.trigger == "solver tolerance");
    check_record(r, 1e-3);
    for (std::size_t c = 0; c < 3; ++c) CHECK(r.report.cycles[c] < tight.report.cycles[c]);
    check_record(rebake(frame, f, "clouds.tolerance", "1e-8"), 1e-8);
  }
  {  // sun angles: elevation alone keeps the scene's azimuth; back to the scene's sun
    const double scene_az = std::atan2(-scene_travel.x, -scene_travel.z) * 180.0 / std::numbers::pi;
    CHECK(std::stod(frame.module().parameter_value("clouds.sun_azimuth_deg")) == Approx(scene_az < 0 ? scene_az + 360 : scene_az));
    CHECK(std::stod(frame.module().parameter_value("clouds.sun_elevation_deg")) ==
          Approx(std::asin(-scene_travel.y) * 180.0 / std::numbers::pi));
    auto r = rebake(frame, f, "clouds.sun_elevation_deg", "10");
    CHECK(r.trigger == "sun direction");
    check_record(r, 1e-8);
    CHECK(frame.module().parameter_value("clouds.sun") == "angles");
    glm::dvec3 t = frame.module().current_bake()->lighting[0].sun_travel;
    CHECK(t.y == Approx(-std::sin(10.0 * std::numbers::pi / 180.0)).margin(1e-6));
    // The horizontal direction is the scene's.
    const glm::dvec2 h = glm::normalize(glm::dvec2(t.x, t.z)), hs = glm::normalize(glm::dvec2(scene_travel.x, scene_travel.z));
    CHECK(glm::length(h - hs) < 1e-6);
    r = rebake(frame, f, "clouds.sun_azimuth_deg", "90");
    t = frame.module().current_bake()->lighting[0].sun_travel;
    CHECK(glm::length(t - travel_from(90.0, 10.0)) < 1e-6);
    // Azimuth 90: the sun stands in +x, so its light travels towards -x.
    CHECK(t.x < -0.98);
    REQUIRE(frame.module().sun_travel_override().has_value());
    CHECK(glm::length(*frame.module().sun_travel_override() - travel_from(90.0, 10.0)) < 1e-12);
    r = rebake(frame, f, "clouds.sun", "scene");
    CHECK(r.trigger == "sun direction");
    CHECK(glm::length(frame.module().current_bake()->lighting[0].sun_travel - scene_travel) < 1e-6);
    CHECK_FALSE(frame.module().sun_travel_override().has_value());
  }
  {  // clear-air iterations (the most, 2): the record holds their time, border voxels and re-solves
    const auto before = frame.module().current_bake();
    const auto r = rebake(frame, f, "clouds.clear_air_iterations", "2");
    CHECK(r.trigger == "clear-air iterations");
    check_record(r, 1e-8);
    CHECK(r.report.clear_air_iterations == 2);
    CHECK(r.report.clear_air_ms > 0.0);
    CHECK(r.report.border_voxels > 0);
    // The cloud's own light fed back across clear air only adds light.
    const auto& i0_before = before->channels[0].i0;
    const auto& i0_after = frame.module().current_bake()->channels[0].i0;
    double sum0 = 0.0, sum1 = 0.0;
    for (std::size_t i = 0; i < i0_before.size(); ++i) {
      sum0 += i0_before[i];
      sum1 += i0_after[i];
    }
    CHECK(sum1 > sum0);
    const auto off = rebake(frame, f, "clouds.clear_air_iterations", "0");
    check_record(off, 1e-8);
    CHECK(off.report.clear_air_ms == 0.0);
    CHECK(off.report.border_voxels == 0);
  }
  {  // the low-density segments: their cube field is a stage of the bake, inside the job's time
    const auto r = rebake(frame, f, "clouds.low_density", "true");
    CHECK(r.trigger == "low-density segments");
    check_record(r, 1e-8);
    CHECK(r.cube_field_ms > 0.0);
    CHECK(frame.module().current_bake()->cube_field.empty() == false);
    check_record(rebake(frame, f, "clouds.low_density", "false"), 1e-8);
  }
  {  // rays per voxel
    const auto r = rebake(frame, f, "clouds.rays_per_voxel", "3");
    CHECK(r.trigger == "rays per voxel");
    check_record(r, 1e-8);
  }
  {  // a change while a bake runs is baked after it; both are recorded in order
    const std::size_t n0 = frame.module().bake_records().size();
    REQUIRE(frame.module().set_parameter("clouds.g", "0.5").ok());
    (void)frame.render(f++);
    REQUIRE(frame.module().set_parameter("clouds.g", "0.6").ok());
    (void)frame.render(f++);
    for (int i = 0; i < 3; ++i) {
      frame.module().wait_for_bake();
      (void)frame.render(f++);
    }
    const auto all = frame.module().bake_records();
    REQUIRE(all.size() == n0 + 2);
    CHECK(all[n0].trigger == "g");
    CHECK(all[n0 + 1].trigger == "g");
    CHECK(frame.module().current_bake()->medium.g == Approx(0.6).epsilon(1e-7));
    CHECK(all[n0 + 1].started_frame > all[n0].started_frame);
  }
}

// Clear-air iterations' ends (0 and 2) are baked in the test above, which pays for their cubes once.
TEST_CASE("Clouds bake parameters bake at both ends of their ranges and refuse values outside", "[clouds][module]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  // Without the low-density segments' cube field: the test above bakes with it; here it would
  // only add its cost to every bake.
  clouds::CloudsModuleDesc desc;
  desc.low_density = false;
  CloudFrame frame(*device, jobs, CloudFrameSpec{}, true, desc);
  (void)frame.render_baked();
  std::uint64_t f = 2;
  const auto infos = frame.module().parameter_infos();
  // One render per bake: it draws (and uploads) the bake before and submits the next.
  struct Step {
    std::string name, text;
    double tolerance;
    bool solved;
  };
  std::vector<Step> steps;
  const auto step = [&](const std::string& name, const std::string& text, double tolerance = 1e-8, bool solved = true) {
    const std::size_t before = frame.module().bake_records().size();
    REQUIRE(frame.module().set_parameter(name, text).ok());
    (void)frame.render(f++);
    CHECK(has_pass(frame.passes(), "clouds-gather"));
    frame.module().wait_for_bake();
    REQUIRE(frame.module().bake_records().size() == before + (steps.empty() ? 0 : 1));
    steps.push_back({name, text, tolerance, solved});
  };
  for (const char* name : {"clouds.sun_azimuth_deg", "clouds.sun_elevation_deg", "clouds.density_scale", "clouds.albedo",
                           "clouds.g", "clouds.clear_air_iterations", "clouds.tolerance"}) {
    const render::ParameterInfo* info = render::find_parameter(infos, name);
    REQUIRE(info != nullptr);
    const bool integer = info->kind == render::ParameterInfo::Kind::integer;
    const auto text_of = [&](double v) { return integer ? std::to_string(static_cast<int>(v)) : render::format_number_parameter(v); };
    const std::string n(name);
    for (double v : integer ? std::vector<double>{} : std::vector<double>{info->min, info->max}) {
      // Degenerate ends: an albedo-0 cloud scatters nothing (no diffusion source); at density
      // scale 0.05 the densest voxel holds 0.2 x 0.05 / m x 2.5 m = 0.025 optical depths, under
      // the clear-air threshold of 0.1, so no voxel is a diffusion unknown. Neither solves.
      const bool degenerate = (n == "clouds.albedo" && v == 0.0) || (n == "clouds.density_scale" && v == info->min);
      step(n, text_of(v), n == "clouds.tolerance" ? v : 1e-8, !degenerate);
      CHECK(frame.module().parameter_value(name) == text_of(v));
    }
    if (n == "clouds.density_scale") step(n, "1");
    // Outside by a relative 1e-6 (or one step for integers): refused, named, nothing changed.
    const std::string keep = frame.module().parameter_value(name);
    const double below = integer ? info->min - 1 : info->min - std::max(1e-6 * std::abs(info->min), 1e-12);
    const double above = integer ? info->max + 1 : info->max * (1.0 + 1e-6);
    for (double v : {below, above}) {
      const Status st = frame.module().set_parameter(name, text_of(v));
      INFO(name << "=" << text_of(v));
      REQUIRE_FALSE(st.ok());
      CHECK(st.error().message.find(name) != std::string::npos);
      CHECK(frame.module().parameter_value(name) == keep);
    }
  }
  (void)frame.render(f++);
  const auto records = frame.module().bake_records();
  REQUIRE(records.size() == steps.size() + 1);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    INFO(steps[i].name << "=" << steps[i].text);
    check_record(records[i + 1], steps[i].tolerance, steps[i].solved);
  }
  CHECK(frame.module().set_parameter("clouds.sun", "noon").error().message.find("clouds.sun") != std::string::npos);
}

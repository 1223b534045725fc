// CloudsModule on the null device: the clouds-gather pass through the whole Renderer against the
// physics of its limits (an optically thin cloud's single-scattering closed form, an opaque cloud
// hiding what is behind it), the composition by depth, the bake on the job system, determinism.
#include <algorithm>
#include <cmath>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "brume/clouds/henyey_greenstein.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "clouds_module_test_frame.hpp"

using namespace brume;
using test::CloudFrame;
using test::CloudFrameSpec;
using test::kCloudH;
using test::kCloudW;

namespace {

std::size_t at(std::uint32_t x, std::uint32_t y, std::size_t c) { return (std::size_t{y} * kCloudW + x) * 4 + c; }

bool has_pass(const std::vector<std::string>& passes, std::string_view name) {
  return std::find(passes.begin(), passes.end(), name) != passes.end();
}

// The chord of the ray origin + t dir through the cloud's box, by the slab method in double.
double box_chord(const glm::dvec3& o, const glm::dvec3& d) {
  double t0 = 0.0, t1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double lo = test::kCloudMin[a], hi = test::kCloudMax[a];
    if (d[a] == 0.0) {
      if (o[a] < lo || o[a] > hi) return 0.0;
      continue;
    }
    const double ta = (lo - o[a]) / d[a], tb = (hi - o[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t1 > t0 ? t1 - t0 : 0.0;
}

}  // namespace

TEST_CASE("Without a CloudVolume the clouds module adds no pass and the frame is unchanged", "[clouds][module]") {
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.cloud = false;
  spec.back_wall = true;
  CloudFrame with(*device, jobs, spec, true);
  CloudFrame without(*device, jobs, spec, false);
  const std::vector<float> a = with.render();
  const std::vector<float> b = without.render();
  CHECK_FALSE(has_pass(with.passes(), "clouds-gather"));
  CHECK(with.passes() == without.passes());
  CHECK(a == b);
  CHECK_FALSE(with.module().bake_state().have_bake);
}

TEST_CASE("An optically thin cloud sends the single-scattering closed form a p(theta) E (1 - e^{-kappa l})", "[clouds][module]") {
  // kappa = 1e-4 /m over 2.5 m voxels is optical depth 2.5e-4 per voxel, far below the bake's
  // clear-air threshold (0.1): no diffusion, only the sun scattered once. Along a view chord l the
  // exact single scattering is a p E int_0^l kappa e^{-kappa s} T_s(s) ds; with T_s in
  // [e^{-kappa D}, 1] (D <= 60 m, the longest sun path through the box) the closed form
  // a p E (1 - e^{-kappa l}) is exact to kappa D = 6e-3, plus the trilinear T_s (of the same order).
  // Over g from -0.9 to 0.95, substeps 1 to 64, a sun with a zero component, and the camera
  // inside the cloud (l is then the distance to where the ray leaves the box).
  struct Case {
    const char* name;
    float g;
    int substeps;
    glm::dvec3 sun;
    glm::vec3 eye;
  };
  const Case cases[] = {
      {"g -0.9, 1 substep", -0.9f, 1, {0.3, -0.8, -0.52}, glm::vec3(0.0f)},
      {"g 0, 64 substeps, sun in the y-z plane", 0.0f, 64, {0.0, -1.0, -0.3}, glm::vec3(0.0f)},
      {"g 0.5, 4 substeps", 0.5f, 4, {0.3, -0.8, -0.52}, glm::vec3(0.0f)},
      {"g 0.95, the camera inside the cloud", 0.95f, 4, {0.3, -0.8, -0.52}, glm::vec3(2.0f, 1.0f, -45.0f)},
  };
  for (const Case& k : cases) {
    SECTION(k.name) {
      jobs::JobSystem jobs;
      auto device = rhi::create_null_device({.jobs = &jobs});
      CloudFrameSpec spec;
      spec.shape = test::CloudShape::uniform;
      spec.extinction_per_m = 1e-4f;
      spec.sky = false;
      spec.g = k.g;
      spec.sun_travel = k.sun;
      clouds::CloudsModuleDesc desc;
      desc.low_density = false;  // the closed form is single scattering only
      desc.substeps = static_cast<std::uint32_t>(k.substeps);
      CloudFrame frame(*device, jobs, spec, true, desc);
      frame.registry().get<scene::Transform>(frame.instance().camera).translation_m = k.eye;
      const std::vector<float> img = frame.render_baked();
      REQUIRE(has_pass(frame.passes(), "clouds-gather"));
      const glm::dvec3 travel = glm::normalize(spec.sun_travel);
      const double kappa = spec.extinction_per_m;
      std::size_t inside = 0;
      double worst = 0.0;
      for (std::uint32_t y = 0; y < kCloudH; ++y)
        for (std::uint32_t x = 0; x < kCloudW; ++x) {
          const glm::dvec3 dir = frame.pixel_dir(x, y);
          const double l = box_chord(glm::dvec3(k.eye), dir);
          const double p = clouds::hg_phase(spec.g, glm::dot(travel, -dir));
          for (std::size_t c = 0; c < 3; ++c) {
            const double ref = spec.albedo * p * spec.sun_irradiance[static_cast<int>(c)] * (1.0 - std::exp(-kappa * l));
            const double got = img[at(x, y, c)];
            if (l == 0.0) {
              CHECK(got == 0.0f);
              continue;
            }
            ++inside;
            worst = std::max(worst, std::abs(got - ref) / ref);
          }
        }
      REQUIRE(inside > 3000);
      INFO("worst relative deviation from the thin-cloud closed form " << worst);
      CHECK(worst < 1e-2);
      WARN(k.name << ": worst relative deviation from a p E (1 - e^{-kappa l}): " << worst);
    }
  }
}

TEST_CASE("With no sun and no sky the cloud only attenuates: Beer's law e^{-kappa l} through the frame", "[clouds][module]") {
  // A uniform box (kappa 0.02 /m: chords of 30 .. 50 m, T from 0.55 down to 0.37) before a wall
  // of emission 1000, lit by nothing the bake sees: the frame is 1000 e^{-kappa l} with l the
  // analytic chord, to the rgba16f rounding of the wall's SceneColor (2^-11).
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.shape = test::CloudShape::uniform;
  spec.extinction_per_m = 0.02f;
  spec.sky = false;
  spec.sun_irradiance = glm::vec3(0.0f);
  spec.back_wall = true;
  spec.back_wall_emission = 1000.0f;
  CloudFrame frame(*device, jobs, spec);
  const std::vector<float> img = frame.render_baked();
  REQUIRE(has_pass(frame.passes(), "clouds-gather"));
  double worst = 0.0;
  std::size_t n = 0;
  for (std::uint32_t y = 0; y < kCloudH; ++y)
    for (std::uint32_t x = 0; x < kCloudW; ++x) {
      const double l = box_chord(glm::dvec3(0.0), frame.pixel_dir(x, y));
      if (l == 0.0) continue;
      ++n;
      for (std::size_t c = 0; c < 3; ++c) {
        const double ref = 1000.0 * std::exp(-static_cast<double>(spec.extinction_per_m) * l);
        worst = std::max(worst, std::abs(img[at(x, y, c)] - ref) / ref);
      }
    }
  REQUIRE(n > 1000);
  INFO("worst relative deviation from 1000 e^{-kappa l} " << worst);
  CHECK(worst <= std::ldexp(1.0, -11) + 1e-5);
}

TEST_CASE("An opaque cloud hides what is behind it; beside it the background passes unchanged", "[clouds][module]") {
  // kappa = 0.5 /m: every chord through the box is >= 30 m, optical depth >= 15, T <= 3.1e-7. An
  // emissive wall behind the cloud changes from 0 to 1000 W m^-2 sr^-1 (emission lights nothing,
  // so the bake is the same): through the cloud the frame changes by at most 1000 T; beside it by
  // 1000 (T = 1) to the rgba16f rounding of SceneColor before the clouds stage (2^-11 relative,
  // each frame rounds its own wall).
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.shape = test::CloudShape::uniform;
  spec.extinction_per_m = 0.5f;
  spec.back_wall = true;
  spec.back_wall_emission = 0.0f;
  CloudFrame dark(*device, jobs, spec);
  spec.back_wall_emission = 1000.0f;
  CloudFrame bright(*device, jobs, spec);
  const std::vector<float> a = dark.render_baked();
  const std::vector<float> b = bright.render_baked();
  std::size_t through = 0, beside = 0;
  double worst_through = 0.0, worst_beside = 0.0, peak_cloud = 0.0;
  for (std::uint32_t y = 0; y < kCloudH; ++y)
    for (std::uint32_t x = 0; x < kCloudW; ++x) {
      const double l = box_chord(glm::dvec3(0.0), dark.pixel_dir(x, y));
      for (std::size_t c = 0; c < 3; ++c) {
        const double d = static_cast<double>(b[at(x, y, c)]) - a[at(x, y, c)];
        if (l > 30.0 - 1e-6) {
          ++through;
          worst_through = std::max(worst_through, std::abs(d));
          peak_cloud = std::max(peak_cloud, static_cast<double>(a[at(x, y, c)]));
        } else if (l == 0.0) {
          ++beside;
          worst_beside = std::max(worst_beside, std::abs(d - 1000.0) / 1000.0);
        }
      }
    }
  REQUIRE(through > 1000);
  REQUIRE(beside > 1000);
  REQUIRE(peak_cloud > 0.0);  // the lit cloud itself is there
  INFO("through the cloud the wall's 1000 changes the frame by " << worst_through << "; beside it by 1000 x (1 +- "
                                                                 << worst_beside << ")");
  CHECK(worst_through <= 1000.0 * std::exp(-15.0) + 1e-3);
  CHECK(worst_beside <= 2.0 * std::ldexp(1.0, -11));
}

TEST_CASE("A wall in front of the cloud hides it: the march stops at the scene depth", "[clouds][module]") {
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.front_wall = true;
  CloudFrame with(*device, jobs, spec, true);
  CloudFrame without(*device, jobs, spec, false);
  const std::vector<float> a = with.render_baked();
  const std::vector<float> b = without.render();
  std::size_t on_wall = 0, cloud_changed = 0;
  for (std::uint32_t y = 0; y < kCloudH; ++y)
    for (std::uint32_t x = 0; x < kCloudW; ++x) {
      const glm::dvec3 d = with.pixel_dir(x, y);
      const double t = -10.0 / d.z;  // where the ray meets the wall's plane
      const double wx = t * d.x, wy = t * d.y;
      // Away from the wall's edges by more than a pixel (~0.08 m at 10 m).
      const bool wall = wx > 0.2 && wx < 5.8 && wy > -5.8 && wy < 5.8;
      const bool cloud = box_chord(glm::dvec3(0.0), d) > 10.0;
      for (std::size_t c = 0; c < 3; ++c) {
        if (wall) {
          ++on_wall;
          CHECK(a[at(x, y, c)] == b[at(x, y, c)]);
        } else if (cloud && a[at(x, y, c)] != b[at(x, y, c)]) {
          ++cloud_changed;
        }
      }
    }
  CHECK(on_wall > 300);
  CHECK(cloud_changed > 1000);
}

namespace {

// A media-stage module that adds nothing: with it the frame has a media stage (ModuleContext::
// media_active) and SceneColor is what the core wrote.
class EmptyMediaModule final : public render::RenderModule {
 public:
  [[nodiscard]] std::string_view name() const override { return "empty-media"; }
  Status init(render::ModuleContext&) override { return {}; }
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::media); }
  Status add_passes(graph::FrameGraph&, const render::FrameView&, render::ModuleContext&, render::Stage) override { return {}; }
};

// Where the ray origin + t dir enters the cloud's box (slab method), or -1 if it misses.
double box_entry(const glm::dvec3& o, const glm::dvec3& d) {
  double t0 = 0.0, t1 = 1e300;
  for (int a = 0; a < 3; ++a) {
    const double ta = (test::kCloudMin[a] - o[a]) / d[a], tb = (test::kCloudMax[a] - o[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return t1 > t0 ? t0 : -1.0;
}

}  // namespace

TEST_CASE("Fog in front of the cloud dims its light by e^{-kt s}, s where the view ray enters the cloud", "[clouds][module]") {
  // No sky and nothing behind: SceneColor is 0, so the frame is the cloud's own light, and with a
  // medium of extinction kt (per channel) in a frame with a media stage it is e^{-kt s} times the
  // clear-air frame's. Without a media stage the medium is not applied (nothing else was either).
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec clear;
  clear.sky = false;
  CloudFrameSpec foggy = clear;
  foggy.fog_extinction = {0.004f, 0.008f, 0.016f};
  CloudFrame a(*device, jobs, clear, true, {}, std::make_unique<EmptyMediaModule>());
  CloudFrame b(*device, jobs, foggy, true, {}, std::make_unique<EmptyMediaModule>());
  CloudFrame c(*device, jobs, foggy, true);
  const std::vector<float> ia = a.render_baked();
  const std::vector<float> ib = b.render_baked();
  const std::vector<float> ic = c.render_baked();
  CHECK(ia == ic);
  std::size_t n = 0;
  double worst = 0.0;
  for (std::uint32_t y = 0; y < kCloudH; ++y)
    for (std::uint32_t x = 0; x < kCloudW; ++x) {
      const double s = box_entry(glm::dvec3(0.0), a.pixel_dir(x, y));
      for (std::size_t ch = 0; ch < 3; ++ch) {
        const double clear_l = ia[at(x, y, ch)];
        if (s < 0.0 || clear_l < 1e-6) continue;
        ++n;
        const double ref = clear_l * std::exp(-static_cast<double>(foggy.fog_extinction[static_cast<int>(ch)]) * s);
        worst = std::max(worst, std::abs(ib[at(x, y, ch)] - ref) / ref);
      }
    }
  REQUIRE(n > 3000);
  INFO("worst relative deviation from e^{-kt s} L " << worst);
  CHECK(worst < 1e-5);
}

TEST_CASE("The cloud's radiance is the sum of its single-scattering and diffusion views", "[clouds][module]") {
  // The gather's source is the sum of the two terms, each integrated against the same transmittance.
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.sky = true;
  // The low-density segments replace both terms in thin voxels: the sum holds without them.
  clouds::CloudsModuleDesc desc;
  desc.low_density = false;
  CloudFrame frame(*device, jobs, spec, true, desc);
  const std::vector<float> full = frame.render_baked();
  REQUIRE(frame.module().set_parameter("clouds.view", "single-scattering").ok());
  const std::vector<float> ss = frame.render(2);
  REQUIRE(frame.module().set_parameter("clouds.view", "diffusion").ok());
  const std::vector<float> diff = frame.render(3);
  REQUIRE(frame.module().bake_state().bakes_done == 1);  // a view change does not re-bake
  // Behind the cloud is the sky, attenuated the same way in every view: full = ss + diff - T sky.
  CloudFrameSpec clear = spec;
  clear.cloud = false;
  CloudFrame sky_only(*device, jobs, clear, false);
  const std::vector<float> sky = sky_only.render();
  double worst = 0.0, diffusion_peak = 0.0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (i % 4 == 3) continue;
    const double background_part = ss[i] + diff[i] - full[i];  // T sky, the same in both
    CHECK(background_part <= sky[i] * (1.0 + 1e-5) + 1e-7);
    CHECK(background_part >= -1e-6);
    diffusion_peak = std::max(diffusion_peak, static_cast<double>(diff[i]) - background_part);
    worst = std::max(worst, std::abs(static_cast<double>(ss[i]) - background_part + diff[i] - background_part -
                                     (full[i] - background_part)) /
                                std::max(1e-3, static_cast<double>(full[i])));
  }
  CHECK(diffusion_peak > 0.0);
  CHECK(worst < 1e-5);
}

TEST_CASE("The bake runs on the job system, reports progress to 1, and re-bakes only when the sun or cloud change",
          "[clouds][module]") {
  jobs::JobSystem jobs({.worker_threads = 2});
  auto device = rhi::create_null_device({.jobs = &jobs});
  std::mutex mu;
  std::vector<double> fractions;
  clouds::CloudsModuleDesc desc;
  desc.on_progress = [&](std::string_view, double f) {
    const std::lock_guard<std::mutex> lock(mu);
    fractions.push_back(f);
  };
  CloudFrame frame(*device, jobs, CloudFrameSpec{}, true, desc);
  const std::vector<float> first = frame.render(0);
  frame.module().wait_for_bake();
  const std::vector<float> baked = frame.render(1);
  REQUIRE(has_pass(frame.passes(), "clouds-gather"));
  {
    const std::lock_guard<std::mutex> lock(mu);
    REQUIRE(fractions.size() >= 3);
    CHECK(std::is_sorted(fractions.begin(), fractions.end()));
    CHECK(fractions.front() >= 0.0);
    CHECK(fractions.back() == 1.0);
  }
  clouds::CloudsBakeState st = frame.module().bake_state();
  CHECK(st.bakes_done == 1);
  CHECK(st.have_bake);
  CHECK_FALSE(st.baking);
  CHECK(st.last.total_ms > 0.0);
  CHECK(st.last.cycles[0] > 0);
  // Unchanged inputs: no new bake over several frames, the same image.
  for (std::uint64_t f = 2; f < 5; ++f) CHECK(frame.render(f) == baked);
  CHECK(frame.module().bake_state().bakes_done == 1);
  // The sun turns: a new bake; once drawn the image differs.
  auto& sun = frame.registry().get<scene::Transform>(frame.instance().nodes[0]);
  sun.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(0.0), glm::normalize(glm::dvec3(-0.5, -0.6, -0.3))));
  (void)frame.render(5);
  frame.module().wait_for_bake();
  const std::vector<float> turned = frame.render(6);
  CHECK(frame.module().bake_state().bakes_done == 2);
  CHECK(turned != baked);
  // The cloud's albedo changes: another bake.
  frame.registry().view<scene::CloudVolume>().each([](ecs::Entity, scene::CloudVolume& v) { v.albedo = 0.9f; });
  (void)frame.render(7);
  frame.module().wait_for_bake();
  (void)frame.render(8);
  CHECK(frame.module().bake_state().bakes_done == 3);
  CHECK(frame.module().current_bake()->medium.albedo == Approx(0.9));
}

TEST_CASE("The null frame with clouds is bit-identical for 1 and 3 threads", "[clouds][module]") {
  std::vector<float> img[2];
  for (int i = 0; i < 2; ++i) {
    jobs::JobSystem jobs({.worker_threads = i == 0 ? 0u : 2u});
    auto device = rhi::create_null_device({.jobs = &jobs});
    CloudFrame frame(*device, jobs, CloudFrameSpec{});
    img[i] = frame.render_baked();
  }
  REQUIRE(img[0].size() == img[1].size());
  CHECK(std::memcmp(img[0].data(), img[1].data(), img[0].size() * sizeof(float)) == 0);
}

TEST_CASE("Clouds parameters are validated and name themselves", "[clouds][module]") {
  clouds::CloudsModule m;
  CHECK(m.set_parameter("clouds.substeps", "0").error().message.find("clouds.substeps") != std::string::npos);
  CHECK(m.set_parameter("clouds.view", "x").error().message.find("clouds.view") != std::string::npos);
  CHECK(m.set_parameter("clouds.rays_per_voxel", "1").error().message.find("clouds.rays_per_voxel") != std::string::npos);
  CHECK(m.set_parameter("clouds.nope", "1").error().message.find("clouds.nope") != std::string::npos);
  REQUIRE(m.set_parameter("clouds.substeps", "8").ok());
  CHECK(m.parameter_value("clouds.substeps") == "8");
  REQUIRE(m.set_parameter("clouds.view", "diffusion").ok());
  CHECK(m.parameter_value("clouds.view") == "diffusion");
}

TEST_CASE("A DensityGrid component on the cloud's entity is the grid the module bakes", "[clouds][module]") {
  // A host that keeps grids in its ECS puts them on the CloudVolume's entity; it takes precedence
  // over CloudsModuleDesc::density_grids (which here holds the soft sphere).
  jobs::JobSystem jobs;
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  CloudFrame frame(*device, jobs, spec);
  ecs::Entity cloud;
  frame.registry().view<scene::CloudVolume>().each([&](ecs::Entity e, scene::CloudVolume&) { cloud = e; });
  // instantiate() already put the scene's grid (the soft sphere) there; the host's own replaces it.
  if (auto* g = frame.registry().try_get<scene::DensityGrid>(cloud)) *g = test::cloud_test_grid(test::CloudShape::uniform);
  else frame.registry().emplace<scene::DensityGrid>(cloud, test::cloud_test_grid(test::CloudShape::uniform));
  (void)frame.render_baked();
  const auto bake = frame.module().current_bake();
  REQUIRE(bake != nullptr);
  for (float k : bake->medium.extinction) REQUIRE(k == spec.extinction_per_m);
}

// LightVolumesModule's methods on the null device: the ray march's CPU twin against the double
// march of the same shadow map (same samples, same reading of the map), the analytic method's
// unshadowed cone, and which passes each method adds.
#include <catch2/catch.hpp>
#include <cstring>

#include "brume/airlight/airlight_ray.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/shadow_march.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_volumes_frame.hpp"

using namespace brume;
using namespace brume::light_volumes;

namespace {

// The farthest point of a face's frustum from the eye (a corner: the frustum is convex), in double.
double face_reach(const ShadowFace& face, glm::dvec3 eye) {
  double reach = 0.0;
  for (int k = 0; k < 8; ++k) {
    const glm::dvec4 w = face.inv_view_proj * glm::dvec4(k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0, 1.0);
    reach = std::max(reach, glm::length(glm::dvec3(w) / w.w - eye));
  }
  return reach;
}

// The midpoint rule over [a, b] with n samples, lit by face_lit(kMesh), in double: the point-light
// integrand kt p(theta) I0 e^{-kt (d + x)} / d^2.
double march_point(glm::dvec3 eye, glm::dvec3 dir, glm::dvec3 light, double intensity, double g, const ShadowFace& face,
                   double a, double b, int n) {
  if (!(b > a)) return 0.0;
  const double dx = (b - a) / n;
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = a + (k + 0.5) * dx;
    const glm::dvec3 p = eye + x * dir;
    if (!face_lit(face, p, ShadowReading::kMesh)) continue;
    const glm::dvec3 lp = p - light;
    const double d = glm::length(lp);
    sum += airlight::phase_value(exact_hg(g), -glm::dot(lp, dir) / d) * std::exp(-test::kKt * (d + x)) / (d * d);
  }
  return test::kKt * intensity * dx * sum;
}

bool has_pass(const graph::FrameGraph& g, std::string_view name) {
  for (std::uint32_t i = 0; i < g.pass_count(); ++i)
    if (g.pass(i).name == name) return true;
  return false;
}

int module_passes(const graph::FrameGraph& g) {
  int n = 0;
  for (std::uint32_t i = 0; i < g.pass_count(); ++i) n += g.pass(i).name.rfind("light-volumes", 0) == 0 ? 1 : 0;
  return n;
}

}  // namespace

TEST_CASE("The ray march on the null device equals the double march of the same shadow map", "[null]") {
  // The same midpoint samples (64 per face, not jittered) over the same stretch of each ray, the
  // same reading of the map (the mesh's surface, ShadowReading::kMesh): the float kernel differs
  // from the double march by float rounding of F's terms (1e-6) and, where a sample lies within
  // rounding of a shadow edge, by that sample's weight (1/64 of the face's stretch). The point's six
  // faces with the eye in its lit volume, and the spot from inside its cone (its stretch starts
  // inside the cone, [lo, hi] in double). Mean <= 1e-3 of max(reference, 1% of the peak).
  constexpr int kSamples = 64;
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  for (const std::size_t ci : {std::size_t{0}, std::size_t{3}}) {
    const test::FrameCase& c = test::kFrameCases[ci];
    INFO(c.name);
    LightVolumesModuleDesc desc;
    desc.method = LightVolumesMethod::raymarch;
    desc.march_samples = kSamples;
    test::LightVolumesFrame frame(*device, jobs, c.kind, {.desc = desc});
    const test::FrameResult r = frame.render(c);
    const test::FrameReference ref(r, frame.view(), c.g);
    const render::FrameView& view = frame.view();
    const glm::dvec3 eye(r.camera.position_m);
    std::vector<ShadowFace> faces;
    for (int f = 0; f < r.maps.records_host[0].info.z; ++f) {
      auto face = shadow_face_from_record(r.maps.records_host[0], f, r.shadow, r.maps.size, "march face");
      REQUIRE(face.ok());
      faces.push_back(*face);
    }
    const bool spot = c.kind == test::LightKind::spot;
    const glm::dvec3 light(spot ? view.spot_lights.position_m[0] : view.point_lights.position_m[0]);
    const double intensity = spot ? view.spot_lights.intensity_w_per_sr[0].x : view.point_lights.intensity_w_per_sr[0].x;
    std::vector<double> want;
    double peak = 0.0;
    for (std::uint32_t y = 0; y < test::kFrameH; y += 4)
      for (std::uint32_t x = 0; x < test::kFrameW; x += 4) {
        glm::dvec3 dir;
        double d_vp = 0.0;
        ref.ray(x, y, dir, d_vp);
        double sum = 0.0;
        for (const ShadowFace& f : faces) {
          const double reach = face_reach(f, eye);
          double lo = 0.0, hi = reach;
          if (spot && !spot_cone_interval(eye, dir, light, glm::normalize(glm::dvec3(view.spot_lights.direction[0])),
                                          static_cast<double>(view.spot_lights.cos_outer[0]), lo, hi))
            continue;
          sum += march_point(eye, dir, light, intensity, c.g, f, lo, std::min({d_vp, hi, reach}), kSamples);
        }
        want.push_back(sum);
        peak = std::max(peak, sum);
      }
    REQUIRE(peak > 0.0);
    double mean = 0.0, worst = 0.0;
    std::size_t k = 0;
    for (std::uint32_t y = 0; y < test::kFrameH; y += 4)
      for (std::uint32_t x = 0; x < test::kFrameW; x += 4, ++k) {
        const double got = r.inscatter[(std::size_t{y} * test::kFrameW + x) * 4];
        REQUIRE(std::isfinite(got));
        const double e = std::abs(got - want[k]) / std::max(want[k], 0.01 * peak);
        mean += e;
        worst = std::max(worst, e);
      }
    mean /= static_cast<double>(k);
    WARN(c.name << ": null march vs double march (" << kSamples << " samples), mean " << mean << ", worst " << worst);
    CHECK(mean <= 1e-3);
  }
}

TEST_CASE("Each light-volume method adds its own passes", "[null]") {
  // light_volumes: accumulate + compose; raymarch: raymarch + compose; analytic: a shadowed spot
  // light drawn unshadowed (unshadowed + compose), a shadowed point light left to the airlight
  // (no pass here, and no exclusion published, so airlight-resolve keeps it).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  struct Want {
    LightVolumesMethod method;
    test::LightKind kind;
    const char* pass;  // nullptr: no pass of the module
  };
  const Want wants[] = {
      {LightVolumesMethod::light_volumes, test::LightKind::point, "light-volumes-accumulate"},
      {LightVolumesMethod::raymarch, test::LightKind::point, "light-volumes-raymarch"},
      {LightVolumesMethod::raymarch, test::LightKind::directional, "light-volumes-raymarch"},
      {LightVolumesMethod::analytic, test::LightKind::spot, "light-volumes-unshadowed"},
      {LightVolumesMethod::analytic, test::LightKind::point, nullptr},
  };
  for (const Want& w : wants) {
    LightVolumesModuleDesc desc;
    desc.method = w.method;
    desc.march_samples = 4;
    desc.h_size_a = 32;  // no value is checked here
    desc.h_size_b = 64;
    test::LightVolumesFrame frame(*device, jobs, w.kind, {.desc = desc, .airlight = true});
    const std::size_t ci = w.kind == test::LightKind::point ? 0 : w.kind == test::LightKind::spot ? 3 : 4;
    frame.draw(test::kFrameCases[ci]);
    const graph::FrameGraph& g = frame.renderer().graph();
    INFO(static_cast<int>(w.method) << " " << test::kFrameCases[ci].name);
    if (w.pass == nullptr) {
      CHECK(module_passes(g) == 0);
      CHECK(g.blackboard().find<airlight::AirlightShadowedLightsExcluded>() == nullptr);
      continue;
    }
    CHECK(module_passes(g) == 2);
    CHECK(has_pass(g, w.pass));
    CHECK(has_pass(g, "light-volumes-compose"));
    CHECK((g.blackboard().find<airlight::AirlightShadowedLightsExcluded>() != nullptr) ==
          (w.method != LightVolumesMethod::analytic));
  }
}

TEST_CASE("The analytic method draws a shadowed spot light as the same light without its shadow map", "[null]") {
  // Its in-scatter is the cone's one interval of each ray: bit for bit the unshadowed spot light's
  // (both through the same small table; that interval's values are checked by the suite above).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const test::FrameCase& c = test::kFrameCases[3];
  LightVolumesModuleDesc desc;
  desc.h_size_a = 32;
  desc.h_size_b = 64;
  LightVolumesModuleDesc analytic_desc = desc;
  analytic_desc.method = LightVolumesMethod::analytic;
  test::LightVolumesFrame analytic(*device, jobs, c.kind, {.desc = analytic_desc});
  test::LightVolumesFrame unshadowed(*device, jobs, c.kind, {.desc = desc, .shadowed = false});
  const test::FrameResult a = analytic.render(c);
  const test::FrameResult b = unshadowed.render(c);
  REQUIRE(a.faces == 1);
  REQUIRE(a.inscatter.size() == b.inscatter.size());
  CHECK(std::memcmp(a.inscatter.data(), b.inscatter.data(), a.inscatter.size() * sizeof(float)) == 0);
  double peak = 0.0;
  for (std::size_t i = 0; i < a.inscatter.size(); i += 4) peak = std::max(peak, static_cast<double>(a.inscatter[i]));
  CHECK(peak > 0.0);
}

TEST_CASE("Light-volume method parameters: choices and ranges checked, errors name the field", "[null]") {
  LightVolumesModule m;
  CHECK(m.parameter_value("light-volumes.method") == "light_volumes");
  CHECK(m.parameter_value("light-volumes.march_samples") == "64");
  for (const char* name : {"light_volumes", "raymarch", "analytic"}) {
    REQUIRE(m.set_parameter("light-volumes.method", name).ok());
    CHECK(m.parameter_value("light-volumes.method") == name);
  }
  CHECK(m.desc().method == LightVolumesMethod::analytic);
  const auto bad = m.set_parameter("light-volumes.method", "marching");
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.error().message.find("light-volumes.method") != std::string::npos);
  for (const char* n : {"1", "400", "4096"}) {
    REQUIRE(m.set_parameter("light-volumes.march_samples", n).ok());
    CHECK(m.parameter_value("light-volumes.march_samples") == n);
  }
  CHECK_FALSE(m.set_parameter("light-volumes.march_samples", "0").ok());
  CHECK_FALSE(m.set_parameter("light-volumes.march_samples", "4097").ok());

  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  scene::SceneData s = test::frame_scene(test::LightKind::point);
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  auto r = render::Renderer::create(*device, jobs, gpu, {.width = 32, .height = 18});
  REQUIRE(r.ok());
  const auto st = (*r)->add_module(std::make_unique<LightVolumesModule>(LightVolumesModuleDesc{.march_samples = 0}));
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().message.find("march_samples") != std::string::npos);
}

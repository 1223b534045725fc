// Null-device frames of the core lighting: 256 point + 32 spot lights equal the direct per-pixel sum
// (no light dropped), the cutoff's cost against the uncut sum, spot cones and ranges at their edges,
// the sky behind and above everything, directional light at grazing incidence.
#include <catch2/catch.hpp>
#include <numbers>

#include "brume/rhi/null/null_device.hpp"
#include "light_frame.hpp"

using namespace brume;

namespace {

constexpr double kPi = std::numbers::pi;

struct NullRig {
  jobs::JobSystem jobs;
  std::unique_ptr<rhi::Device> device;
  explicit NullRig(std::uint32_t workers = 0)
      : jobs({.worker_threads = workers}),
        device(rhi::create_null_device({.jobs = workers == 0 ? nullptr : &jobs, .record_trace = false})) {}
};

bool drawn(const test::LightFrameImages& f, std::size_t i) { return f.normal[4 * i + 3] > 0.5f; }

// Worst error of the frame's lit pixels against the direct sum, relative to max(reference, floor_frac * peak).
struct Compare {
  double worst_rel = 0.0, peak = 0.0;
  std::size_t pixels = 0;
};
Compare compare_to_direct_sum(const test::LightFrameImages& f, double floor_frac) {
  const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
  std::vector<glm::dvec3> ref(std::size_t{w} * h, glm::dvec3(0.0));
  Compare c;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t i = std::size_t{y} * w + x;
      if (!drawn(f, i)) continue;
      ref[i] = test::pixel_reference(f, x, y);
      c.peak = std::max(c.peak, std::max(ref[i].x, std::max(ref[i].y, ref[i].z)));
    }
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (!drawn(f, i)) continue;
    ++c.pixels;
    for (int ch = 0; ch < 3; ++ch) {
      const double got = f.color[4 * i + static_cast<std::size_t>(ch)];
      c.worst_rel = std::max(c.worst_rel, std::abs(got - ref[i][ch]) / std::max(ref[i][ch], floor_frac * c.peak));
    }
  }
  return c;
}

}  // namespace

TEST_CASE("a null frame with 256 point + 32 spot lights equals the per-pixel sum over every light (none dropped)", "[null]") {
  NullRig rig;
  const scene::SceneData s = test::many_lights_scene(21);
  // A cutoff far below anything the frame holds: the radius is then range_m where one is set (the
  // window is exactly 0 beyond it) and the whole frame otherwise, so the tiles may drop nothing.
  const test::LightFrameImages f = test::render_light_frame(*rig.device, rig.jobs, s, {1e-12f, 1e-12f});
  REQUIRE(f.view.point_lights.size() == 256);
  REQUIRE(f.view.spot_lights.size() == 32);
  const Compare c = compare_to_direct_sum(f, 1e-3);
  // Budget: rgba16f storage of the result (2^-11 = 4.9e-4 relative) plus float against double
  // arithmetic, mostly pow(cos_r, 30) and 1/d^2 of lights 0.15 m above the floor (measured below 1e-3).
  INFO("worst relative error " << c.worst_rel << " over " << c.pixels << " pixels, peak " << c.peak);
  REQUIRE(c.pixels > 8000);
  CHECK(c.worst_rel < 2e-3);
  WARN("256 point + 32 spot lights, null frame vs direct sum: worst relative " << c.worst_rel);

  // The test can see every light: at some pixel each light alone is over 10x the tolerance of the
  // total, so a frame without it fails the check above.
  const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
  std::vector<double> best_share(288, 0.0);
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      if (!drawn(f, std::size_t{y} * w + x)) continue;
      std::vector<glm::dvec3> each;
      const glm::dvec3 all = test::pixel_reference(f, x, y, &each);
      const double total = all.x + all.y + all.z;
      if (!(total > 1e-3 * c.peak)) continue;
      for (std::size_t k = 0; k < 288; ++k)
        best_share[k] = std::max(best_share[k], (each[k].x + each[k].y + each[k].z) / total);
    }
  int hidden = 0;
  for (int k = 0; k < 288; ++k)
    if (best_share[static_cast<std::size_t>(k)] < 10 * 2e-3) {
      ++hidden;
      UNSCOPED_INFO("light " << k << " reaches at most " << best_share[static_cast<std::size_t>(k)] << " of a pixel");
    }
  CHECK(hidden == 0);
}

TEST_CASE("the many-lights null frame is bit-identical for 0, 1 and 3 worker threads", "[null]") {
  const scene::SceneData s = test::many_lights_scene(22);
  NullRig serial;
  const std::vector<float> ref = test::render_light_frame(*serial.device, serial.jobs, s).color;
  for (const std::uint32_t workers : {1u, 3u}) {
    NullRig rig(workers);
    INFO("workers " << workers);
    CHECK(test::render_light_frame(*rig.device, rig.jobs, s).color == ref);
  }
}

TEST_CASE("the irradiance cutoff's cost over a 256-light frame is within its bound: cutoff * (kd + ks) per light left out",
          "[null]") {
  NullRig rig;
  const scene::SceneData s = test::many_lights_scene(23, false);
  constexpr float kCut = 2e-3f;
  const test::LightFrameImages uncut = test::render_light_frame(*rig.device, rig.jobs, s, {1e-12f, 1e-12f});
  const test::LightFrameImages cut = test::render_light_frame(*rig.device, rig.jobs, s, {kCut, 1e-12f});
  const std::uint32_t w = cut.view.camera.width, h = cut.view.camera.height;
  double worst_abs = 0.0, worst_rel = 0.0, worst_over_bound = 0.0;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t i = std::size_t{y} * w + x;
      if (!drawn(cut, i)) continue;
      // The lights that may be left out here: those under the cutoff at this point (their I / d^2 < cut).
      const glm::dvec3 p = test::pixel_world(cut.view, x, y, cut.depth[i]);
      int under = 0;
      const auto& pl = cut.view.point_lights;
      const auto& sl = cut.view.spot_lights;
      const auto count = [&](glm::vec3 pos, glm::vec3 I) {
        const double d2 = glm::dot(glm::dvec3(pos) - p, glm::dvec3(pos) - p);
        if (std::max(I.x, std::max(I.y, I.z)) / d2 < kCut) ++under;
      };
      for (std::size_t k = 0; k < pl.size(); ++k) count(pl.position_m[k], pl.intensity_w_per_sr[k]);
      for (std::size_t k = 0; k < sl.size(); ++k) count(sl.position_m[k], sl.intensity_w_per_sr[k]);
      for (int ch = 0; ch < 3; ++ch) {
        const double a = uncut.color[4 * i + static_cast<std::size_t>(ch)], b = cut.color[4 * i + static_cast<std::size_t>(ch)];
        const double kd_ks = cut.albedo[4 * i + static_cast<std::size_t>(ch)] + cut.specular[4 * i + static_cast<std::size_t>(ch)];
        // Plus the rgba16f rounding of both images (2^-11 relative each).
        const double bound = static_cast<double>(under) * kCut * kd_ks + 1e-3 * std::max(a, b);
        const double err = std::abs(a - b);
        worst_abs = std::max(worst_abs, err);
        if (a > 0) worst_rel = std::max(worst_rel, err / a);
        worst_over_bound = std::max(worst_over_bound, err / bound);
        CHECK(err <= bound);
      }
    }
  REQUIRE(worst_abs > 0.0);  // the cutoff does drop light: the comparison measures something
  WARN("irradiance cutoff " << kCut << " W/m^2, 288 lights: max abs error " << worst_abs << ", max relative "
                            << worst_rel << ", worst error / bound " << worst_over_bound);
}

TEST_CASE("spot cone at its edges: zero beyond the outer angle, full inside the inner, glTF's ramp between", "[null]") {
  NullRig rig;
  // Seen from straight above, a spot 2 m over the floor shining down; the floor's pixel at angle
  // theta from the axis gets I t^2 cos / d^2 (plus Phong).
  for (const auto& [inner, outer] : {std::pair{0.3f, 0.5f}, std::pair{0.5f - 1e-6f, 0.5f}, std::pair{0.0f, 0.2f}}) {
    scene::SceneData s = test::light_floor_scene(20.0f, {0.0, 8.0, 1e-3}, {0.0, 0.0, 0.0});
    test::add_light(s, scene::SpotLight{glm::vec3(3.0f), 0.0f, inner, outer, {}}, {0.0f, 2.0f, 0.0f});
    const test::LightFrameImages f = test::render_light_frame(*rig.device, rig.jobs, s);
    const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
    int beyond = 0, inside = 0;
    double worst = 0.0;
    for (std::uint32_t y = 0; y < h; ++y)
      for (std::uint32_t x = 0; x < w; ++x) {
        const std::size_t i = std::size_t{y} * w + x;
        REQUIRE(drawn(f, i));
        const glm::dvec3 p = test::pixel_world(f.view, x, y, f.depth[i]);
        const double theta = std::atan2(std::hypot(p.x, p.z), 2.0 - p.y);
        const double got = f.color[4 * i];
        REQUIRE(std::isfinite(got));
        if (theta > outer + 1e-4) {
          ++beyond;
          CHECK(got == 0.0);
          continue;
        }
        const double ref = test::pixel_reference(f, x, y).x;
        // Full intensity from cos_outer + max(cos_inner - cos_outer, 1e-3) on (glTF's guard makes the
        // ramp at least 1e-3 wide in cosine, so a gap of 1e-6 rad does not divide by ~0).
        const double co = std::cos(double(outer)), ci = std::cos(double(inner));
        if (std::cos(theta) > co + std::max(ci - co, 1e-3) + 1e-6) {
          ++inside;
          // Full intensity: I cos / d^2 (kd) + Phong, no cone factor.
          const double d2 = p.x * p.x + p.z * p.z + (2.0 - p.y) * (2.0 - p.y);
          CHECK(ref >= 3.0 * 0.8 * std::cos(theta) / d2 * (1 - 1e-9));
        }
        worst = std::max(worst, std::abs(got - ref) / std::max(ref, 1e-3));
      }
    INFO("inner " << inner << " outer " << outer << ": " << beyond << " pixels beyond, " << inside << " inside");
    CHECK(beyond > 1000);
    CHECK(worst < 2e-3);
  }
}

TEST_CASE("range window at its edge: zero at and beyond range_m; range_m = 0 is unbounded inverse square", "[null]") {
  NullRig rig;
  for (const float range : {3.0f, 0.0f}) {
    scene::SceneData s = test::light_floor_scene(30.0f, {0.0, 12.0, 1e-3}, {0.0, 0.0, 0.0});
    test::add_light(s, scene::PointLight{glm::vec3(4.0f), range, {}}, {0.0f, 1.0f, 0.0f});
    const test::LightFrameImages f = test::render_light_frame(*rig.device, rig.jobs, s);
    const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
    int outside = 0;
    double worst = 0.0;
    for (std::uint32_t y = 0; y < h; ++y)
      for (std::uint32_t x = 0; x < w; ++x) {
        const std::size_t i = std::size_t{y} * w + x;
        const glm::dvec3 p = test::pixel_world(f.view, x, y, f.depth[i]);
        const double d = glm::length(p - glm::dvec3(0, 1, 0));
        const double got = f.color[4 * i];
        if (range > 0 && d > range * (1 + 1e-4)) {
          ++outside;
          CHECK(got == 0.0);
          continue;
        }
        const double ref = test::pixel_reference(f, x, y).x;
        if (range == 0) CHECK(got > 0.0);  // every floor pixel is lit by an unbounded light
        worst = std::max(worst, std::abs(got - ref) / std::max(ref, 1e-4));
      }
    INFO("range " << range << ": " << outside << " pixels beyond it");
    if (range > 0) CHECK(outside > 1000);
    CHECK(worst < 2e-3);
  }
}

TEST_CASE("directional light at grazing incidence: E sin(elevation), zero at and below the horizon", "[null]") {
  NullRig rig;
  for (const double elev_deg : {90.0, 30.0, 1.0, 0.0, -1.0}) {
    const double e = elev_deg * kPi / 180.0;
    scene::SceneData s = test::light_floor_scene(30.0f, {0.0, 6.0, 8.0}, {0.0, 0.0, 0.0});
    // Travelling down at `e` below the horizontal (a node's -Z); kd E sin(e) on the floor.
    test::add_light(s, scene::DirectionalLight{glm::vec3(100.0f), 0.0f, {}}, {0.0f, 5.0f, 0.0f},
                    {std::cos(e), -std::sin(e), 0.0});
    const test::LightFrameImages f = test::render_light_frame(*rig.device, rig.jobs, s);
    const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
    double worst = 0.0;
    for (std::uint32_t y = 0; y < h; y += 3)
      for (std::uint32_t x = 0; x < w; x += 3) {
        const std::size_t i = std::size_t{y} * w + x;
        if (!drawn(f, i)) continue;
        const double got = f.color[4 * i];
        if (elev_deg <= 0.0) {
          // At the horizon cos = 0 to float rounding (the direction is unit to ~1e-7): no diffuse light.
          CHECK(got <= 100.0 * 1e-6);
          continue;
        }
        const double diffuse = 100.0 * f.albedo[4 * i] * std::sin(e);
        CHECK(got >= diffuse * (1 - 2e-3));
        const double ref = test::pixel_reference(f, x, y).x;
        worst = std::max(worst, std::abs(got - ref) / ref);
      }
    INFO("elevation " << elev_deg << " deg");
    CHECK(worst < 2e-3);
  }
}

TEST_CASE("the sky where nothing was drawn: horizon radiance below the horizon, linear in sin(elevation) above", "[null]") {
  NullRig rig;
  scene::SceneData s = test::light_floor_scene(1.0f, {0.0, 2.0, 0.0}, {0.0, 2.3, -10.0});
  s.nodes[0].mesh = -1;  // no floor: sky in every direction
  const glm::vec3 zenith(0.02f, 0.05f, 0.3f), horizon(0.2f, 0.1f, 0.05f);
  s.sky = scene::Sky{zenith, horizon};
  const test::LightFrameImages f = test::render_light_frame(*rig.device, rig.jobs, s);
  const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
  int above = 0, below = 0;
  double worst = 0.0;
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::size_t i = std::size_t{y} * w + x;
      REQUIRE_FALSE(drawn(f, i));
      const glm::dvec3 dir = glm::normalize(test::pixel_world(f.view, x, y, 1.0) - glm::dvec3(f.view.camera.position_m));
      (dir.y > 0 ? above : below) += 1;
      const double t = std::max(dir.y, 0.0);
      for (int ch = 0; ch < 3; ++ch) {
        const double ref = horizon[ch] * (1 - t) + zenith[ch] * t;
        worst = std::max(worst, std::abs(f.color[4 * i + static_cast<std::size_t>(ch)] - ref) / ref);
      }
    }
  REQUIRE(above > 1000);
  REQUIRE(below > 1000);
  INFO("worst relative " << worst);
  CHECK(worst < 1e-3);  // rgba16f storage
}

TEST_CASE("sky ambient: kd times the cosine-weighted sky integral, against quadrature, on a sphere's every normal", "[null]") {
  NullRig rig;
  scene::SceneData s = test::light_floor_scene(10.0f, {0.0, 2.5, 4.0}, {0.0, 0.8, 0.0}, true);
  const glm::dvec3 zenith(0.1, 0.2, 0.6), horizon(0.5, 0.3, 0.1);
  s.sky = scene::Sky{glm::vec3(zenith), glm::vec3(horizon)};
  const test::LightFrameImages f = test::render_light_frame(*rig.device, rig.jobs, s);
  // E(n) = int over the sphere of L(w) max(n.w, 0) dw, L = H + (Z - H) max(w_y, 0), by a 400 x 800
  // midpoint rule in (theta, phi) about +Y.
  const auto quadrature = [&](glm::dvec3 n) {
    glm::dvec3 e(0.0);
    const int nt = 400, np = 800;
    for (int a = 0; a < nt; ++a)
      for (int b = 0; b < np; ++b) {
        const double th = kPi * (a + 0.5) / nt, ph = 2 * kPi * (b + 0.5) / np;
        const glm::dvec3 wv(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
        const double c = glm::dot(n, wv);
        if (c <= 0) continue;
        e += (horizon + (zenith - horizon) * std::max(wv.y, 0.0)) * c * std::sin(th);
      }
    return e * (kPi / nt) * (2 * kPi / np);
  };
  const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
  double worst = 0.0, min_ny = 1, max_ny = -1;
  int n_px = 0;
  for (std::uint32_t y = 0; y < h; y += 4)
    for (std::uint32_t x = 0; x < w; x += 4) {
      const std::size_t i = std::size_t{y} * w + x;
      if (!drawn(f, i)) continue;
      const glm::dvec3 n = glm::normalize(glm::dvec3(f.normal[4 * i], f.normal[4 * i + 1], f.normal[4 * i + 2]));
      min_ny = std::min(min_ny, n.y);
      max_ny = std::max(max_ny, n.y);
      const glm::dvec3 e = quadrature(n);
      ++n_px;
      for (int ch = 0; ch < 3; ++ch) {
        const double ref = f.albedo[4 * i + static_cast<std::size_t>(ch)] * e[ch];
        worst = std::max(worst, std::abs(f.color[4 * i + static_cast<std::size_t>(ch)] - ref) / ref);
      }
    }
  INFO("pixels " << n_px << ", normals y in [" << min_ny << ", " << max_ny << "], worst relative " << worst);
  REQUIRE(min_ny < -0.3);  // the sphere's lower half is seen: normals facing down
  REQUIRE(max_ny > 0.99);  // and the floor: straight up
  // rgba16f storage plus the quadrature's error (~1e-5) and the rgba16f normal (~1e-3 in angle).
  CHECK(worst < 3e-3);
}

namespace {

// Takes part in the media stage and adds nothing: the renderer then counts a media module as
// running, and surfaces get light attenuated between light and surface.
class MediaStandIn final : public render::RenderModule {
 public:
  [[nodiscard]] std::string_view name() const override { return "media-stand-in"; }
  Status init(render::ModuleContext&) override { return {}; }
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::media); }
  Status add_passes(graph::FrameGraph&, const render::FrameView&, render::ModuleContext&, render::Stage) override {
    return {};
  }
};

// The floor frame lit by one point, one spot and one directional light in a medium, with or
// without a media module; SceneColor and the G-buffer read back as in render_light_frame.
test::LightFrameImages render_in_medium(rhi::Device& device, jobs::JobSystem& jobs, bool media_module, glm::vec3 kt) {
  scene::SceneData s = test::light_floor_scene(30.0f, {0.0, 8.0, 6.0}, {0.0, 0.0, -2.0});
  test::add_light(s, scene::PointLight{glm::vec3(6.0f), 0.0f, {}}, {-2.0f, 1.5f, -2.0f});
  test::add_light(s, scene::SpotLight{glm::vec3(20.0f), 0.0f, 0.4f, 0.8f, {}}, {3.0f, 3.0f, -4.0f});
  test::add_light(s, scene::DirectionalLight{glm::vec3(2.0f), 0.0f, {}}, {0.0f, 5.0f, 0.0f}, {0.3, -1.0, 0.2});
  scene::ParticipatingMedium m;
  m.extinction_per_m = kt;
  m.albedo = glm::vec3(0.5f);
  s.media.push_back(m);
  render::GpuScene gpu;
  REQUIRE(gpu.upload(device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  render::RendererDesc desc;
  desc.width = test::kLightW;
  desc.height = test::kLightH;
  auto r = render::Renderer::create(device, jobs, gpu, desc);
  REQUIRE(r.ok());
  if (media_module) REQUIRE((*r)->add_module(std::make_unique<MediaStandIn>()).ok());
  test::LightFrameImages f;
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, desc.width, desc.height, 0, 0.0}, f.view).ok());
  REQUIRE((*r)->render(registry, f.view).ok());
  REQUIRE(f.view.medium.present);
  const auto* color = (*r)->graph().blackboard().find<render::SceneColor>();
  const auto* gb = (*r)->graph().blackboard().find<render::SceneGBuffer>();
  const std::size_t n = std::size_t{desc.width} * desc.height;
  f.color = test::read_floats(device, **r, color->color, n * 4);
  f.normal = test::read_floats(device, **r, gb->normal, n * 4);
  f.albedo = test::read_floats(device, **r, gb->albedo, n * 4);
  f.specular = test::read_floats(device, **r, gb->specular, n * 4);
  f.depth = test::read_floats(device, **r, gb->depth, n);
  return f;
}

}  // namespace

TEST_CASE("in a medium that a media module draws, point and spot light reach surfaces attenuated by e^(-kt d); the sun is not",
          "[null]") {
  NullRig rig;
  const glm::vec3 kt(0.1f, 0.25f, 0.05f);
  for (const bool media_module : {true, false}) {
    const test::LightFrameImages f = render_in_medium(*rig.device, rig.jobs, media_module, kt);
    const std::uint32_t w = f.view.camera.width, h = f.view.camera.height;
    double worst = 0.0;
    int checked = 0;
    for (std::uint32_t y = 0; y < h; y += 2)
      for (std::uint32_t x = 0; x < w; x += 2) {
        const std::size_t i = std::size_t{y} * w + x;
        if (!drawn(f, i)) continue;
        std::vector<glm::dvec3> each;
        (void)test::pixel_reference(f, x, y, &each);
        REQUIRE(each.size() == 3);  // point, spot, sun
        const glm::dvec3 p = test::pixel_world(f.view, x, y, f.depth[i]);
        const double d_point = glm::length(glm::dvec3(f.view.point_lights.position_m[0]) - p);
        const double d_spot = glm::length(glm::dvec3(f.view.spot_lights.position_m[0]) - p);
        for (int ch = 0; ch < 3; ++ch) {
          // Without a media module nothing draws the medium, so the frame stays clear air.
          const double t_point = media_module ? std::exp(-double(kt[ch]) * d_point) : 1.0;
          const double t_spot = media_module ? std::exp(-double(kt[ch]) * d_spot) : 1.0;
          const double ref = each[0][ch] * t_point + each[1][ch] * t_spot + each[2][ch];
          worst = std::max(worst, std::abs(f.color[4 * i + static_cast<std::size_t>(ch)] - ref) / std::max(ref, 1e-3));
        }
        ++checked;
      }
    INFO((media_module ? "with" : "without") << " a media module: worst relative " << worst << " over " << checked);
    REQUIRE(checked > 1000);
    CHECK(worst < 2e-3);
  }
}

// Per-light methods on the null device: in-scatter is additive over lights (each light's draws add
// into the target on their own), so a frame whose lights use different methods must equal the sum
// of the single-light frames that run each light with that method as the frame's; and an analytic
// shadowed point light, drawn by the module when another light takes the airlight's shadowed point
// lights, is the unshadowed in-scatter over the whole ray, checked in double.
#include <catch2/catch.hpp>
#include <cstring>

#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_volumes_frame.hpp"

using namespace brume;
using namespace brume::light_volumes;

namespace {

// The test frame's floor and slats with any of: the point lamp above the slats, spot B slanting
// through them from the right, spot C through them from the left (all shadowed, 64^2 maps).
constexpr glm::vec3 kSpotB{4.0f, 4.5f, -8.0f};
constexpr glm::vec3 kSpotC{-3.0f, 5.5f, -7.0f};

scene::SceneData lights_scene(bool point, bool spot_b, bool spot_c) {
  scene::SceneData s = test::frame_scene(test::LightKind::point);
  // frame_scene's light node is the one before the camera: drop it and its light, then add ours.
  std::erase_if(s.nodes, [](const scene::Node& n) { return n.light >= 0; });
  s.lights.clear();
  const scene::LightShadow shadow{true, test::kShadowRes};
  auto add = [&](scene::Light light, glm::vec3 at, glm::dvec3 look) {
    s.lights.push_back(std::move(light));
    scene::Node n;
    n.name = s.lights.back().name;
    n.light = static_cast<std::int32_t>(s.lights.size() - 1);
    n.local.translation_m = at;
    n.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(at), look));
    s.nodes.push_back(n);
  };
  if (point) add({"lamp", scene::PointLight{glm::vec3(40.0f), 0.0f, shadow}}, test::kLampPos, {0.0, 0.0, -8.0});
  if (spot_b) add({"spot-b", scene::SpotLight{glm::vec3(60.0f), 0.0f, 0.3f, 0.6f, shadow}}, kSpotB, {0.5, 0.0, -8.0});
  if (spot_c) add({"spot-c", scene::SpotLight{glm::vec3(50.0f), 0.0f, 0.2f, 0.4f, shadow}}, kSpotC, {-1.0, 0.0, -8.0});
  return s;
}

// One frame of `scene` through the whole Renderer with LightVolumesModule alone.
test::FrameResult render_lights(rhi::Device& device, jobs::JobSystem& jobs, const scene::SceneData& scene,
                         const LightVolumesModuleDesc& desc, const test::FrameCase& c, render::FrameView& view) {
  render::GpuScene gpu;
  REQUIRE(gpu.upload(device, scene).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(scene, registry);
  REQUIRE(inst.ok());
  auto renderer = render::Renderer::create(
      device, jobs, gpu, {.width = test::kFrameW, .height = test::kFrameH, .max_shadow_resolution = test::kShadowRes});
  REQUIRE(renderer.ok());
  REQUIRE((*renderer)->add_module(std::make_unique<LightVolumesModule>(desc)).ok());
  registry.get<scene::ParticipatingMedium>(inst->media.front()).g = c.g;
  auto& tr = registry.get<scene::Transform>(inst->camera);
  tr.translation_m = glm::vec3(c.eye);
  tr.rotation = glm::quat(scene::look_at_rotation(c.eye, c.target));
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, test::kFrameW, test::kFrameH, 0, 0.0}, view).ok());
  const Status st = (*renderer)->render(registry, view);
  INFO((st.ok() ? std::string() : st.error().message));
  REQUIRE(st.ok());
  const auto& bb = (*renderer)->graph().blackboard();
  auto read = [&](graph::TextureHandle h) {
    auto bytes = device.read_texture(render::texture_of((*renderer)->graph().resource(h).backend_id));
    REQUIRE(bytes.ok());
    std::vector<float> out(bytes->size() / sizeof(float));
    std::memcpy(out.data(), bytes->data(), out.size() * sizeof(float));
    return out;
  };
  test::FrameResult r;
  const auto* lv = bb.find<LightVolumesInscatter>();
  REQUIRE(lv != nullptr);
  r.inscatter = read(lv->color);
  r.depth = read(bb.find<render::SceneGBuffer>()->depth);
  const auto* maps = bb.find<render::ShadowMaps>();
  REQUIRE(maps != nullptr);
  r.shadow = read(maps->depth);
  r.maps = *maps;
  r.camera = view.camera;
  r.faces = lv->faces;
  renderer->reset();
  gpu.release(device);
  return r;
}

const test::FrameCase kView{"beside the slats, g = 0.5", test::LightKind::point, 0.5f, {1.0, 1.6, 3.0}, {-0.5, 2.5, -8.0}};

}  // namespace

TEST_CASE("A frame whose lights use different methods is the sum of single-light frames of each method", "[null]") {
  // Point lamp ray-marched (64 samples), spot B by light volumes (the frame's method), spot C
  // analytic (its unshadowed cone), in one frame, against three frames of one light each with that
  // method as the frame's. The draws are the same; only the order of the float additions into the
  // target differs, so the bound is float rounding of the sum: every pixel within 1e-5 of the peak.
  // Every frame uses the same small exact-HG table (64x128: F's accuracy is not what is checked
  // here, and each frame's module builds its own table).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  LightVolumesModuleDesc mixed;
  mixed.h_size_a = 64;
  mixed.h_size_b = 128;
  mixed.method = LightVolumesMethod::light_volumes;
  mixed.point_method[0] = static_cast<int>(LightVolumesMethod::raymarch);
  mixed.spot_method[1] = static_cast<int>(LightVolumesMethod::analytic);  // spot C, if it is spot 1
  render::FrameView view;
  test::FrameResult all = render_lights(*device, jobs, lights_scene(true, true, true), mixed, kView, view);
  // The override slots name lights in FrameView order, which extraction decides: where spot C came
  // first, the frame is drawn again with its slot.
  REQUIRE(view.spot_lights.size() == 2);
  if (glm::vec3(view.spot_lights.position_m[0]) == kSpotC) {
    mixed.spot_method = {kMethodDefault, kMethodDefault, kMethodDefault, kMethodDefault};
    mixed.spot_method[0] = static_cast<int>(LightVolumesMethod::analytic);
    all = render_lights(*device, jobs, lights_scene(true, true, true), mixed, kView, view);
  }
  const std::size_t c_index = mixed.spot_method[0] == kMethodDefault ? 1 : 0;
  REQUIRE(glm::vec3(view.spot_lights.position_m[c_index]) == kSpotC);
  REQUIRE(glm::vec3(view.spot_lights.position_m[1 - c_index]) == kSpotB);

  LightVolumesModuleDesc one;
  one.h_size_a = mixed.h_size_a;
  one.h_size_b = mixed.h_size_b;
  one.method = LightVolumesMethod::raymarch;
  const test::FrameResult point = render_lights(*device, jobs, lights_scene(true, false, false), one, kView, view);
  one.method = LightVolumesMethod::light_volumes;
  const test::FrameResult spot_b = render_lights(*device, jobs, lights_scene(false, true, false), one, kView, view);
  one.method = LightVolumesMethod::analytic;
  const test::FrameResult spot_c = render_lights(*device, jobs, lights_scene(false, false, true), one, kView, view);

  double peak = 0.0, worst = 0.0;
  double part_peak[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < all.inscatter.size(); i += 4) {
    const double sum = double{point.inscatter[i]} + spot_b.inscatter[i] + spot_c.inscatter[i];
    peak = std::max(peak, sum);
    worst = std::max(worst, std::abs(all.inscatter[i] - sum));
    part_peak[0] = std::max(part_peak[0], double{point.inscatter[i]});
    part_peak[1] = std::max(part_peak[1], double{spot_b.inscatter[i]});
    part_peak[2] = std::max(part_peak[2], double{spot_c.inscatter[i]});
  }
  // Each light is in the picture, so a method that drew nothing would show.
  for (const double p : part_peak) CHECK(p > 0.02 * peak);
  // And the methods differ here by far more than the bound (the march's 64 samples against the
  // exact volumes; the slats' shadow in spot C's cone), so a light drawn with the frame's method
  // instead of its own would show.
  one.method = LightVolumesMethod::light_volumes;
  const test::FrameResult point_lv = render_lights(*device, jobs, lights_scene(true, false, false), one, kView, view);
  const test::FrameResult spot_c_lv = render_lights(*device, jobs, lights_scene(false, false, true), one, kView, view);
  double point_gap = 0.0, spot_gap = 0.0;
  for (std::size_t i = 0; i < all.inscatter.size(); i += 4) {
    point_gap = std::max(point_gap, double{std::abs(point.inscatter[i] - point_lv.inscatter[i])});
    spot_gap = std::max(spot_gap, double{std::abs(spot_c.inscatter[i] - spot_c_lv.inscatter[i])});
  }
  WARN("method gaps: point march vs volumes " << point_gap / peak << ", spot C analytic vs volumes " << spot_gap / peak);
  CHECK(point_gap > 100.0 * 1e-5 * peak);
  CHECK(spot_gap > 100.0 * 1e-5 * peak);
  WARN("mixed methods vs the sum of single-light frames: worst " << worst / peak << " of the peak " << peak);
  CHECK(worst <= 1e-5 * peak);
}

TEST_CASE("An analytic shadowed point light beside a light-volume spot is its unshadowed in-scatter to the scene depth", "[null]") {
  // Spot B by light volumes takes the shadowed point lights from the airlight; the lamp, analytic,
  // is then the module's full-screen draw F(d): against point_inscatter over [0, scene depth] in
  // double (the sky: [0, inf)), after subtracting the spot-only frame. Relative to max(reference,
  // 1% of its peak), mean <= 5e-3 (the float exact-HG table, as the unshadowed spot's bound).
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  LightVolumesModuleDesc mixed;
  mixed.point_method[0] = static_cast<int>(LightVolumesMethod::analytic);
  render::FrameView view;
  const test::FrameResult both = render_lights(*device, jobs, lights_scene(true, true, false), mixed, kView, view);
  const test::FrameReference ref(both, view, kView.g);
  const glm::dvec3 lamp(view.point_lights.position_m[0]);
  const double intensity = view.point_lights.intensity_w_per_sr[0].x;
  render::FrameView spot_view;
  const test::FrameResult spot = render_lights(*device, jobs, lights_scene(false, true, false), {}, kView, spot_view);
  std::vector<double> want;
  double peak = 0.0;
  for (std::uint32_t y = 0; y < test::kFrameH; y += 3)
    for (std::uint32_t x = 0; x < test::kFrameW; x += 3) {
      glm::dvec3 dir;
      double d_vp = 0.0;
      ref.ray(x, y, dir, d_vp);
      const LitInterval lit[] = {{0.0, d_vp}};
      const PointLightRay ray{glm::dvec3(both.camera.position_m), dir, lamp, test::kKt, intensity};
      want.push_back(point_inscatter(ray, exact_hg(kView.g), lit));
      peak = std::max(peak, want.back());
    }
  REQUIRE(peak > 0.0);
  double mean = 0.0, worst = 0.0;
  std::size_t k = 0;
  for (std::uint32_t y = 0; y < test::kFrameH; y += 3)
    for (std::uint32_t x = 0; x < test::kFrameW; x += 3, ++k) {
      const std::size_t i = (std::size_t{y} * test::kFrameW + x) * 4;
      const double got = double{both.inscatter[i]} - spot.inscatter[i];
      const double e = std::abs(got - want[k]) / std::max(want[k], 0.01 * peak);
      mean += e;
      worst = std::max(worst, e);
    }
  mean /= static_cast<double>(k);
  WARN("analytic point beside a light-volume spot vs point_inscatter: mean " << mean << ", worst " << worst);
  CHECK(mean <= 5e-3);
}

TEST_CASE("Per-light method parameters: every slot on the panel, default keeps the frame's method, bad values named", "[null]") {
  LightVolumesModule m;
  int slots = 0;
  for (const render::ParameterInfo& p : m.parameter_infos())
    if (p.name.rfind("light-volumes.method.", 0) == 0) {
      ++slots;
      CHECK(p.kind == render::ParameterInfo::Kind::choice);
      CHECK(p.choices == std::vector<std::string>{"default", "light_volumes", "raymarch", "analytic"});
      CHECK(m.parameter_value(p.name) == "default");
    }
  CHECK(slots == 3 * kMethodOverrides);
  REQUIRE(m.set_parameter("light-volumes.method.spot2", "raymarch").ok());
  CHECK(m.desc().spot_method[2] == static_cast<int>(LightVolumesMethod::raymarch));
  CHECK(m.parameter_value("light-volumes.method.spot2") == "raymarch");
  REQUIRE(m.set_parameter("light-volumes.method.directional0", "analytic").ok());
  CHECK(m.desc().directional_method[0] == static_cast<int>(LightVolumesMethod::analytic));
  REQUIRE(m.set_parameter("light-volumes.method.spot2", "default").ok());
  CHECK(m.desc().spot_method[2] == kMethodDefault);
  const Status bad = m.set_parameter("light-volumes.method.point1", "march");
  REQUIRE(!bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("light-volumes.method.point1"));
  const Status slot = m.set_parameter("light-volumes.method.point4", "raymarch");
  REQUIRE(!slot.ok());
  CHECK_THAT(slot.error().message, Catch::Contains("light-volumes.method.point4"));
  CHECK(m.set_parameter("light-volumes.debug", "wireframe").ok());
  CHECK(m.desc().debug == LightVolumesDebug::wireframe);
  CHECK(!m.set_parameter("light-volumes.debug", "lines").ok());
}

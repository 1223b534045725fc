// Host-target mode on the null device: Brume composites its media (and clouds) stages into the
// host's colour texture, reading the host's depth, instead of drawing the scene itself.
//
// The fact checked: the media and clouds stages are functions of (depth, the colour before them,
// the lights, the shadow maps). A host that hands Brume exactly the whole frame's pre-media colour
// and depth must get back exactly the whole frame's composed colour, bit for bit, and the same
// tone-mapped output; and Brume must not run its own G-buffer or scene lighting to get it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/cathedral.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/render/render_error.hpp"
#include "host_target_capture.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 64, kH = 36;

struct Frame {
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  test::CaptureModule* pre = nullptr;
  test::CaptureModule* final = nullptr;
  clouds::CloudsModule* clouds = nullptr;
  render::FrameView view;

  Frame(rhi::Device& device, jobs::JobSystem& jobs, scene::SceneData s, bool god_rays) : scene(std::move(s)) {
    REQUIRE(gpu.upload(device, scene).ok());
    auto i = render::spawn_scene(scene, registry);
    REQUIRE(i.ok());
    inst = *i;
    auto r = render::Renderer::create(device, jobs, gpu, {.width = kW, .height = kH, .max_shadow_resolution = 64});
    REQUIRE(r.ok());
    renderer = std::move(*r);
    auto p = std::make_unique<test::CaptureModule>("capture-pre-media", render::Stage::media, kW, kH);
    pre = p.get();
    REQUIRE(renderer->add_module(std::move(p)).ok());
    REQUIRE(renderer
                ->add_module(std::make_unique<airlight::AirlightModule>(airlight::AirlightModuleDesc{
                    .h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3}))
                .ok());
    if (god_rays)
      REQUIRE(renderer->add_module(std::make_unique<light_volumes::LightVolumesModule>(
                  light_volumes::LightVolumesModuleDesc{.h_size_a = 32, .h_size_b = 64})).ok());
    if (!scene.cloud_volumes.empty()) {
      const scene::SceneData* sd = &scene;
      clouds::CloudsModuleDesc desc;
      desc.density_grids = [sd](std::int32_t g) -> const scene::DensityGrid* {
        return g >= 0 && static_cast<std::size_t>(g) < sd->grids.size() ? &sd->grids[static_cast<std::size_t>(g)] : nullptr;
      };
      auto m = std::make_unique<clouds::CloudsModule>(std::move(desc));
      clouds = m.get();
      REQUIRE(renderer->add_module(std::move(m)).ok());
      // The first frame starts the bake on the job system; the frame after it draws the cloud.
      REQUIRE(render::update_world_transforms(registry).ok());
      REQUIRE(render::extract_frame(registry, {inst.camera, kW, kH, 0, 0.0}, view).ok());
      REQUIRE(renderer->render(registry, view).ok());
      clouds->wait_for_bake();
    }
    auto f = std::make_unique<test::CaptureModule>("capture-final", render::Stage::clouds, kW, kH);
    final = f.get();
    REQUIRE(renderer->add_module(std::move(f)).ok());
    REQUIRE(render::update_world_transforms(registry).ok());
    REQUIRE(render::extract_frame(registry, {inst.camera, kW, kH, 1, 0.0}, view).ok());
  }

  void set_captures(bool on) {
    renderer->set_module_enabled("capture-pre-media", on);
    renderer->set_module_enabled("capture-final", on);
  }

  [[nodiscard]] std::vector<std::string> executed() const {
    std::vector<std::string> names;
    const graph::FrameGraph& g = renderer->graph();
    for (std::uint32_t i : g.execution_order()) names.emplace_back(g.pass(i).name);
    return names;
  }
};

rhi::TextureHandle host_texture(rhi::Device& device, const char* name, rhi::Format f, rhi::TextureUsage usage,
                                const std::vector<std::byte>& bytes, std::uint32_t w = kW, std::uint32_t h = kH) {
  auto t = device.create_texture({.name = name, .format = f, .width = w, .height = h, .usage = usage});
  REQUIRE(t.ok());
  if (!bytes.empty()) REQUIRE(device.update_texture(*t, {}, bytes).ok());
  return *t;
}

// A cloud (an 8x4x6 grid, 40 x 20 x 30 m, 30 to 60 m ahead) in fog under a sun and a sky, before
// a wall 80 m away that ends the view rays over half the frame.
scene::SceneData cloud_in_fog() {
  scene::SceneData s;
  s.name = "host-target-cloud";
  scene::Material wall;
  wall.name = "wall";
  wall.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  wall.metallic_factor = 0.0f;
  s.materials.push_back(wall);
  scene::Primitive quad;
  quad.positions = {{0.0f, -200.0f, -80.0f}, {200.0f, -200.0f, -80.0f}, {200.0f, 200.0f, -80.0f}, {0.0f, 200.0f, -80.0f}};
  quad.normals.assign(4, glm::vec3(0, 0, 1));
  quad.indices = {0, 1, 2, 0, 2, 3};
  quad.material = 0;
  s.meshes.push_back({"wall", {quad}});
  scene::Node wall_node;
  wall_node.name = "wall";
  wall_node.mesh = 0;
  s.nodes.push_back(wall_node);
  s.lights.push_back({"sun", scene::DirectionalLight{glm::vec3(1.0f, 0.8f, 0.6f), 0.0f, {}}});
  scene::Node sun;
  sun.name = "sun";
  sun.light = 0;
  sun.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(0.0), glm::normalize(glm::dvec3(0.3, -0.8, -0.52))));
  s.nodes.push_back(sun);
  scene::Camera cam;
  cam.far_m = 500.0f;
  s.cameras.push_back(cam);
  scene::Node camera;
  camera.name = "camera";
  camera.camera = 0;
  s.nodes.push_back(camera);
  s.sky = scene::Sky{{0.05f, 0.1f, 0.3f}, {0.2f, 0.22f, 0.25f}};
  scene::ParticipatingMedium fog;
  fog.extinction_per_m = glm::vec3(0.01f);
  s.media.push_back(fog);
  scene::DensityGrid g;
  g.name = "cloud";
  g.size[0] = 8;
  g.size[1] = 4;
  g.size[2] = 6;
  g.values.assign(8 * 4 * 6, 1.0f);
  s.grids.push_back(g);
  scene::CloudVolume v;
  v.bounds_min_m = {-20.0f, -10.0f, -60.0f};
  v.bounds_max_m = {20.0f, 10.0f, -30.0f};
  v.density_grid = 0;
  v.extinction_per_m = 0.2f;
  s.cloud_volumes.push_back(v);
  return s;
}

constexpr auto kColorUsage = rhi::TextureUsage::sampled | rhi::TextureUsage::render_target;

void require_ok(const Status& st) {
  INFO((st.ok() ? std::string() : st.error().message));
  REQUIRE(st.ok());
}

bool contains(const std::vector<std::string>& v, std::string_view s) { return std::find(v.begin(), v.end(), s) != v.end(); }

}  // namespace

TEST_CASE("host-target mode on the whole frame's own pre-media colour and depth gives its composed colour bit for bit", "[null]") {
  struct Case {
    const char* name;
    scene::SceneData scene;
    bool god_rays;
  };
  // The pavilion: point lights in fog (airlight-resolve). The cathedral: a shadowed sun and spot
  // light, whose in-scatter the light volumes take from the airlight (their surfaces-stage entry).
  // A cloud in fog before a wall: clouds-gather after the media stage, by the host's depth.
  for (Case& c : std::vector<Case>{{"pavilion", scene::build_pavilion(1), false},
                                   {"cathedral", scene::build_cathedral(1), true},
                                   {"cloud", cloud_in_fog(), false}}) {
    INFO(c.name);
    jobs::JobSystem jobs({.worker_threads = 2});
    auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
    Frame f(*device, jobs, std::move(c.scene), c.god_rays);

    require_ok(f.renderer->render(f.registry, f.view));
    const auto whole = f.executed();
    REQUIRE(contains(whole, "scene-gbuffer"));
    REQUIRE(contains(whole, "airlight-resolve"));
    if (c.god_rays) REQUIRE(contains(whole, "light-volumes-compose"));
    const bool cloud = f.clouds != nullptr;
    if (cloud) REQUIRE(contains(whole, "clouds-gather"));
    auto out = f.renderer->read_output_rgba8();
    REQUIRE(out.ok());
    const std::vector<std::uint8_t> whole_output = *out;
    const auto pre_color = test::read_all(*device, f.pre->color);
    const auto depth = test::read_all(*device, f.pre->depth);
    const auto composed = test::read_all(*device, f.final->color);
    // The media stage changed the colour: the comparison below can fail.
    REQUIRE(pre_color != composed);

    // The host: textures of its own on the device it gave Brume, filled from its CPU images. Its
    // colour is rgba32f, which the pre-media colour (rgba16f) and the airlight's output fit exactly.
    const rhi::TextureHandle host_color = host_texture(*device, "host-color", rhi::Format::rgba32f, kColorUsage, pre_color);
    const rhi::TextureHandle host_depth =
        host_texture(*device, "host-depth", rhi::Format::depth32f, rhi::TextureUsage::sampled, depth);
    f.set_captures(false);
    const Status st = f.renderer->render(f.registry, f.view, {.color = host_color, .depth = host_depth, .tonemap_output = true});
    INFO((st.ok() ? std::string() : st.error().message));
    REQUIRE(st.ok());
    CHECK(test::read_all(*device, host_color) == composed);
    out = f.renderer->read_output_rgba8();
    REQUIRE(out.ok());
    CHECK(*out == whole_output);
    // The host's depth is left as it was.
    CHECK(test::read_all(*device, host_depth) == depth);

    // Brume drew no geometry of its own and lit no surface: only the media passes, the derived
    // G-buffer, the light lists, the shadow maps the light volumes read, the copy and the tone map.
    const auto host = f.executed();
    CHECK_FALSE(contains(host, "scene-gbuffer"));
    CHECK_FALSE(contains(host, "scene-lighting"));
    CHECK(contains(host, "scene-host-gbuffer"));
    CHECK(contains(host, "airlight-resolve"));
    CHECK(contains(host, "scene-host-composite"));
    CHECK(contains(host, "scene-tonemap"));
    CHECK(contains(host, "scene-shadow-directional") == c.god_rays);
    CHECK(contains(host, "light-volumes-compose") == c.god_rays);
    CHECK(contains(host, "clouds-gather") == cloud);
    // Both host textures are imported resources: not pooled, not aliased with any transient.
    const graph::FrameGraph& g = f.renderer->graph();
    int imported = 0;
    for (std::uint32_t i = 0; i < g.resource_count(); ++i) {
      const graph::ResourceInfo r = g.resource(i);
      if (r.name == "host-color" || r.name == "host-depth") {
        ++imported;
        CHECK(r.origin == graph::ResourceOrigin::kImported);
        CHECK(r.used);
      }
    }
    CHECK(imported == 2);
    (void)device->destroy(host_color);
    (void)device->destroy(host_depth);
  }
}

TEST_CASE("host-target mode without a media or clouds module leaves the host's colour as it was and runs no pass", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
  Frame f(*device, jobs, scene::build_pavilion(1), false);
  require_ok(f.renderer->render(f.registry, f.view));
  const auto pre_color = test::read_all(*device, f.pre->color);
  const auto depth = test::read_all(*device, f.pre->depth);
  const rhi::TextureHandle host_color = host_texture(*device, "host-color", rhi::Format::rgba32f, kColorUsage, pre_color);
  const rhi::TextureHandle host_depth = host_texture(*device, "host-depth", rhi::Format::depth32f, rhi::TextureUsage::sampled, depth);
  f.set_captures(false);
  SECTION("the airlight module disabled") { f.renderer->set_module_enabled("airlight", false); }
  SECTION("clear air: the airlight adds no pass") { f.view.medium = {}; }
  require_ok(f.renderer->render(f.registry, f.view, {.color = host_color, .depth = host_depth}));
  CHECK(test::read_all(*device, host_color) == pre_color);
  CHECK(f.executed().empty());
}

TEST_CASE("host targets that do not fit the renderer are refused naming the field, and nothing renders", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
  Frame f(*device, jobs, scene::build_pavilion(1), false);
  f.set_captures(false);
  const auto sampled = rhi::TextureUsage::sampled;
  const rhi::TextureHandle color = host_texture(*device, "color", rhi::Format::rgba16f, kColorUsage, {});
  const rhi::TextureHandle depth = host_texture(*device, "depth", rhi::Format::depth32f, sampled, {});
  require_ok(f.renderer->render(f.registry, f.view, {.color = color, .depth = depth}));
  const std::uint64_t rendered = f.renderer->frames_rendered();
  const rhi::TextureHandle dead = host_texture(*device, "dead", rhi::Format::rgba16f, kColorUsage, {});
  REQUIRE(device->destroy(dead).ok());
  struct Bad {
    const char* what;
    render::HostTargets targets;
    const char* message;
    render::RenderErrc code;
  };
  const std::vector<Bad> bad = {
      {"no colour", {.color = {}, .depth = depth}, "HostTargets.color: not a live texture", render::RenderErrc::missing_input},
      {"destroyed colour", {.color = dead, .depth = depth}, "HostTargets.color: not a live texture", render::RenderErrc::missing_input},
      {"colour too small", {.color = host_texture(*device, "small", rhi::Format::rgba16f, kColorUsage, {}, kW - 1, kH), .depth = depth},
       "HostTargets.color 'small': is 63x36 but the renderer is 64x36", render::RenderErrc::frame_view_mismatch},
      {"depth too high", {.color = color, .depth = host_texture(*device, "tall", rhi::Format::depth32f, sampled, {}, kW, kH + 1)},
       "HostTargets.depth 'tall': is 64x37 but the renderer is 64x36", render::RenderErrc::frame_view_mismatch},
      {"LDR colour", {.color = host_texture(*device, "ldr", rhi::Format::rgba8, kColorUsage, {}), .depth = depth},
       "HostTargets.color 'ldr': format is rgba8, must be rgba16f or rgba32f", render::RenderErrc::unsupported_format},
      {"24-bit depth", {.color = color, .depth = host_texture(*device, "d24", rhi::Format::depth24, sampled, {})},
       "HostTargets.depth 'd24': format is depth24, must be depth32f", render::RenderErrc::unsupported_format},
      {"colour not a render target", {.color = host_texture(*device, "ro", rhi::Format::rgba16f, sampled, {}), .depth = depth},
       "HostTargets.color 'ro': usage lacks render_target", render::RenderErrc::unsupported_format},
      {"depth not sampled",
       {.color = color, .depth = host_texture(*device, "ds", rhi::Format::depth32f, rhi::TextureUsage::render_target, {})},
       "HostTargets.depth 'ds': usage lacks sampled", render::RenderErrc::unsupported_format},
  };
  for (const Bad& b : bad) {
    INFO(b.what);
    const Status st = f.renderer->render(f.registry, f.view, b.targets);
    REQUIRE_FALSE(st.ok());
    INFO(st.error().message);
    CHECK(st.error().message.find(b.message) != std::string::npos);
    CHECK(st.error().code == static_cast<int>(b.code));
    CHECK(f.renderer->frames_rendered() == rendered);
  }
}

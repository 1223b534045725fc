// airlight-resolve through the whole frame (scene -> registry -> extract -> graph -> GL) against the
// CPU: every pixel against pixel_radiance_tabulated (the tables in float: the arithmetic the shader
// is meant to do), and a grid of pixels against pixel_radiance_exact (double-precision physics; its
// surface term is a hemisphere quadrature, too slow for every pixel). The frame: a floor under two
// lights in fog, sky above the horizon (rays to infinity).
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "brume/airlight/airlight_module.hpp"
#include "brume/airlight/airlight_pixel.hpp"
#include "brume/airlight/airlight_tables.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/scene/camera_path.hpp"

namespace {

using namespace brume;
constexpr std::uint32_t kW = 64, kH = 36;

struct Case {
  const char* name;
  glm::vec3 kt;
  glm::vec3 albedo;
  float g;
  scene::PhaseMode mode;
  int order;
};

scene::SceneData floor_scene() {
  scene::SceneData s;
  scene::Material m;
  m.name = "floor";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);  // 204/255: exact in the RGBA8 G-buffer
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.5f;  // ks = 0.04 (1 - 0.5) = 0.02, n = 2 / 0.5^4 - 2 = 30
  s.materials.push_back(m);
  scene::Primitive p;
  const float r = 300.0f;
  p.positions = {{-r, 0, -r}, {r, 0, -r}, {r, 0, r}, {-r, 0, r}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  p.material = 0;
  s.meshes.push_back({"floor", {p}});
  scene::Node floor;
  floor.name = "floor";
  floor.mesh = 0;
  s.nodes.push_back(floor);
  const glm::vec3 pos[2] = {{1.0f, 1.5f, -6.0f}, {-3.0f, 3.0f, -15.0f}};
  const glm::vec3 inten[2] = {{2.0f, 1.5f, 1.0f}, {5.0f, 5.0f, 5.0f}};
  for (int i = 0; i < 2; ++i) {
    s.lights.push_back({"l", scene::PointLight{inten[i], 0.0f}});
    scene::Node n;
    n.name = "light";
    n.local.translation_m = pos[i];
    n.light = i;
    s.nodes.push_back(n);
  }
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  s.media.push_back(scene::ParticipatingMedium{});
  return s;
}

}  // namespace

TEST_CASE("airlight-resolve on GL matches the CPU reference pixel by pixel", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_gl_device({});
  REQUIRE(device.ok());
  const scene::SceneData scene = floor_scene();
  render::GpuScene gpu;
  REQUIRE(gpu.upload(**device, scene).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(scene, registry);
  REQUIRE(inst.ok());
  auto renderer = render::Renderer::create(**device, jobs, gpu, {.width = kW, .height = kH});
  REQUIRE(renderer.ok());
  REQUIRE((*renderer)->add_module(std::make_unique<airlight::AirlightModule>()).ok());

  const glm::dvec3 eye(0.0, 2.0, 0.0);
  auto& tr = registry.get<scene::Transform>(inst->camera);
  tr.translation_m = glm::vec3(eye);
  tr.rotation = glm::quat(scene::look_at_rotation(eye, {0.0, 0.5, -10.0}));

  // The CPU side's own tables, built as the module builds them (same sizes, same code).
  airlight::AirlightTablesDesc tdesc;
  tdesc.legendre = true;
  const airlight::AirlightTables legendre_tables = airlight::build_airlight_tables(tdesc, airlight::job_parallel_for(jobs));

  const Case cases[] = {
      {"grey, Legendre N=7, g=0.5", glm::vec3(0.08f), glm::vec3(1.0f), 0.5f, scene::PhaseMode::legendre, 7},
      {"coloured kt and albedo, Legendre N=7, g=0.3", {0.05f, 0.08f, 0.12f}, {1.0f, 0.9f, 0.8f}, 0.3f,
       scene::PhaseMode::legendre, 7},
      {"grey, exact HG g=0.8", glm::vec3(0.1f), glm::vec3(1.0f), 0.8f, scene::PhaseMode::exact, 7},
  };
  for (const Case& c : cases) {
    SECTION(c.name) {
      auto& m = registry.get<scene::ParticipatingMedium>(inst->media.front());
      m.extinction_per_m = c.kt;
      m.albedo = c.albedo;
      m.g = c.g;
      m.phase_mode = c.mode;
      m.legendre_order = c.order;
      render::FrameView view;
      REQUIRE(render::update_world_transforms(registry).ok());
      REQUIRE(render::extract_frame(registry, {inst->camera, kW, kH, 0, 0.0}, view).ok());
      REQUIRE((*renderer)->render(registry, view).ok());

      const auto* color = (*renderer)->graph().blackboard().find<render::SceneColor>();
      REQUIRE(color != nullptr);
      const std::uint64_t id = (*renderer)->graph().resource(color->color).backend_id;
      auto bytes = (*device)->read_texture(render::texture_of(id));
      REQUIRE(bytes.ok());
      REQUIRE(bytes->size() == std::size_t{kW} * kH * 8);  // rgba16f
      const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());

      airlight::Medium medium;
      medium.kt = {c.kt.x, c.kt.y, c.kt.z};
      medium.albedo = {c.albedo.x, c.albedo.y, c.albedo.z};
      medium.phase = {c.mode == scene::PhaseMode::exact ? airlight::PhaseMode::kExact : airlight::PhaseMode::kLegendre,
                      c.g, c.order};
      std::vector<airlight::PointLightSample> lights;
      for (std::size_t i = 0; i < view.point_lights.size(); ++i) {
        const glm::vec3 p = view.point_lights.position_m[i], I = view.point_lights.intensity_w_per_sr[i];
        lights.push_back({{p.x, p.y, p.z}, {I.x, I.y, I.z}});
      }
      // The G-buffer stores ks and n as half floats: the reference uses the stored values.
      const double ks = rhi::half_to_float(rhi::float_to_half(0.02f));
      const glm::dmat4 inv(view.camera.inv_view_proj);

      airlight::AirlightTables exact_tables;
      if (c.mode == scene::PhaseMode::exact) {
        airlight::AirlightTablesDesc d;
        d.legendre = false;
        d.exact = true;
        d.exact_g = c.g;
        exact_tables = airlight::build_airlight_tables(d, airlight::job_parallel_for(jobs));
      }
      const airlight::AirlightTables& tables = c.mode == scene::PhaseMode::exact ? exact_tables : legendre_tables;

      const auto pixel = [&](std::uint32_t x, std::uint32_t y) {
        // The same ray as the shader: through the pixel centre, from the camera position.
        const glm::dvec2 ndc((x + 0.5) / kW * 2.0 - 1.0, (y + 0.5) / kH * 2.0 - 1.0);
        const glm::dvec4 far = inv * glm::dvec4(ndc, 1.0, 1.0);
        const glm::dvec3 dir = glm::normalize(glm::dvec3(far) / far.w - eye);
        airlight::PixelInput px;
        px.eye = eye;
        px.view_dir = dir;
        px.hit = dir.y < 0.0 && -eye.y / dir.y < 300.0;
        if (px.hit) {
          px.depth = -eye.y / dir.y;
          px.normal = {0.0, 1.0, 0.0};
          px.kd = {0.8, 0.8, 0.8};
          px.ks = {ks, ks, ks};
          px.phong_n = 30.0;
        }
        return px;
      };
      const auto gl_at = [&](std::uint32_t x, std::uint32_t y, int ch) {
        return static_cast<double>(rhi::half_to_float(half[(std::size_t{y} * kW + x) * 4 + static_cast<std::size_t>(ch)]));
      };

      double peak = 0.0;
      std::vector<std::array<float, 3>> tab(std::size_t{kW} * kH);
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x) {
          tab[y * kW + x] = airlight::pixel_radiance_tabulated(pixel(x, y), medium, lights, tables);
          for (float v : tab[y * kW + x]) peak = std::max(peak, static_cast<double>(v));
        }
      REQUIRE(peak > 0.0);

      // Against the float CPU path, every pixel. Budget: hardware filtering of the tables (3e-4
      // relative, measured; modules/airlight/README.md) plus half-float storage of the result
      // (4.9e-4); pixels under 1% of the frame's peak are held to 1% of the peak in absolute terms.
      double worst_tab = 0.0;
      for (std::uint32_t y = 0; y < kH; ++y)
        for (std::uint32_t x = 0; x < kW; ++x)
          for (int ch = 0; ch < 3; ++ch) {
            const double gl = gl_at(x, y, ch);
            REQUIRE(std::isfinite(gl));
            const double r = tab[y * kW + x][static_cast<std::size_t>(ch)];
            worst_tab = std::max(worst_tab, std::abs(gl - r) / std::max(r, 0.01 * peak));
          }
      INFO("worst relative error against the tabulated CPU path " << worst_tab);
      CHECK(worst_tab < 2e-3);

      // Against the double-precision reference on an 8x6 grid of pixels (both sides of the horizon).
      // Budget: the tables themselves (<= 0.23% H and J, 0.73% J between Phong layers) plus the above.
      double worst = 0.0, sum = 0.0;
      std::size_t n = 0, worst_at = 0;
      for (std::uint32_t gy = 0; gy < 6; ++gy)
        for (std::uint32_t gx = 0; gx < 8; ++gx) {
          const std::uint32_t x = gx * kW / 8 + 3, y = gy * kH / 6 + 2;
          const auto ref = airlight::pixel_radiance_exact(pixel(x, y), medium, lights);
          for (int ch = 0; ch < 3; ++ch) {
            const double r = ref[static_cast<std::size_t>(ch)];
            const double e = std::abs(gl_at(x, y, ch) - r) / std::max(r, 0.01 * peak);
            sum += e;
            ++n;
            if (e > worst) {
              worst = e;
              worst_at = y * kW + x;
            }
          }
        }
      INFO("worst relative error " << worst << " at pixel (" << worst_at % kW << ", " << worst_at / kW
                                   << "), mean " << sum / static_cast<double>(n));
      CHECK(worst < 0.01);
      CHECK(sum / static_cast<double>(n) < 0.003);
    }
  }
}

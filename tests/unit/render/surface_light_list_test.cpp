// In a medium the core builds two tile lists: the media list (surface and in-scatter radii, for
// airlight-resolve) and the surfaces' list (surface radii only, for scene-lighting). Read back from
// a null frame: the surfaces' list is a subset of the media list, and every light it leaves out adds
// less than the surface cutoff to every drawn pixel of the tile, so scene-lighting's image differs
// from the one the media list would give by at most (lights left out) * cutoff * (kd + ks) per
// pixel (lighting is a sum over the listed lights). In clear air (no medium, so no media module)
// there is one list and one cull pass.
#include <catch2/catch.hpp>
#include <cstring>

#include "brume/airlight/airlight_module.hpp"
#include "brume/render/scene_lights.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_frame.hpp"

using namespace brume;

namespace {

constexpr float kIrradianceCutoff = 1e-3f;  // W/m^2: surface radii 7..14 m, far below the medium's

// 40 point lights on an 8 m grid over the floor, some with a range, under the camera's whole view.
scene::SceneData lit_floor(bool medium) {
  scene::SceneData s = test::light_floor_scene(40.0f, {0.0, 24.0, 14.0}, {0.0, 0.0, -2.0});
  for (int i = 0; i < 40; ++i) {
    const float x = -28.0f + 8.0f * static_cast<float>(i % 8), z = -30.0f + 8.0f * static_cast<float>(i / 8);
    const float in = 0.05f + 0.15f * static_cast<float>(i % 5) / 4.0f;
    test::add_light(s, scene::PointLight{glm::vec3(in, 0.8f * in, 0.6f * in), i % 4 == 0 ? 6.0f : 0.0f, {}},
                    {x, 0.5f, z});
  }
  if (medium) {
    scene::ParticipatingMedium m;
    m.extinction_per_m = glm::vec3(0.05f);
    m.g = 0.5f;
    s.media.push_back(m);
  }
  return s;
}

struct Grid {
  glm::uvec4 dims{0};
  std::vector<std::uint32_t> data;
  [[nodiscard]] std::span<const std::uint32_t> list(std::uint32_t t) const {
    return std::span<const std::uint32_t>(data).subspan(data[2u * t], data[2u * t + 1u]);
  }
};

Grid read_grid(rhi::Device& device, const render::Renderer& r, graph::BufferHandle h) {
  auto bytes = device.read_buffer(render::buffer_of(r.graph().resource(h).backend_id));
  REQUIRE(bytes.ok());
  REQUIRE(bytes->size() >= sizeof(render::LightGridHeader));
  Grid g;
  std::memcpy(&g.dims, bytes->data(), sizeof(g.dims));
  g.data.resize((bytes->size() - sizeof(render::LightGridHeader)) / sizeof(std::uint32_t));
  std::memcpy(g.data.data(), bytes->data() + sizeof(render::LightGridHeader), g.data.size() * sizeof(std::uint32_t));
  return g;
}

struct Frame {
  std::unique_ptr<render::Renderer> renderer;
  test::LightFrameImages images;
};

Frame render_frame(rhi::Device& device, jobs::JobSystem& jobs, render::GpuScene& gpu, const scene::SceneData& s) {
  REQUIRE(gpu.upload(device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  render::RendererDesc desc;
  desc.width = test::kLightW;
  desc.height = test::kLightH;
  desc.light_cull.irradiance_cutoff_w_per_m2 = kIrradianceCutoff;
  auto r = render::Renderer::create(device, jobs, gpu, desc);
  REQUIRE(r.ok());
  if (!s.media.empty()) REQUIRE((*r)->add_module(std::make_unique<airlight::AirlightModule>()).ok());
  Frame f;
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, test::kLightW, test::kLightH, 0, 0.0}, f.images.view).ok());
  REQUIRE((*r)->render(registry, f.images.view).ok());
  const auto* gb = (*r)->graph().blackboard().find<render::SceneGBuffer>();
  REQUIRE(gb != nullptr);
  const std::size_t n = std::size_t{test::kLightW} * test::kLightH;
  f.images.normal = test::read_floats(device, **r, gb->normal, n * 4);
  f.images.albedo = test::read_floats(device, **r, gb->albedo, n * 4);
  f.images.specular = test::read_floats(device, **r, gb->specular, n * 4);
  f.images.depth = test::read_floats(device, **r, gb->depth, n);
  f.renderer = std::move(*r);
  return f;
}

bool has_pass(const render::Renderer& r, std::string_view name) {
  for (std::uint32_t p = 0; p < r.graph().pass_count(); ++p)
    if (r.graph().pass(p).name == name && !r.graph().pass(p).culled) return true;
  return false;
}

}  // namespace

TEST_CASE("in a medium scene-lighting's list drops only lights below the surface cutoff; airlight keeps the media list", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.record_trace = false});
  render::GpuScene gpu;
  const Frame f = render_frame(*device, jobs, gpu, lit_floor(true));
  const auto* lights = f.renderer->graph().blackboard().find<render::SceneLights>();
  REQUIRE(lights != nullptr);
  REQUIRE(lights->surface_grid.valid());
  REQUIRE(!(lights->surface_grid == lights->grid));
  CHECK(has_pass(*f.renderer, "scene-light-cull-surfaces"));
  const Grid media = read_grid(*device, *f.renderer, lights->grid);
  const Grid surfaces = read_grid(*device, *f.renderer, lights->surface_grid);
  REQUIRE(media.dims == surfaces.dims);
  const auto& v = f.images.view;
  const std::uint32_t w = v.camera.width, h = v.camera.height, ts = media.dims.z;
  std::size_t media_entries = 0, surface_entries = 0, checked = 0;
  for (std::uint32_t ty = 0; ty < media.dims.y; ++ty)
    for (std::uint32_t tx = 0; tx < media.dims.x; ++tx) {
      const std::uint32_t t = ty * media.dims.x + tx;
      const auto m = media.list(t), sl = surfaces.list(t);
      media_entries += m.size();
      surface_entries += sl.size();
      std::vector<std::uint32_t> dropped;
      std::size_t k = 0;
      for (const std::uint32_t i : m) {
        if (k < sl.size() && sl[k] == i) {
          ++k;
        } else {
          dropped.push_back(i);
        }
      }
      INFO("tile " << tx << ", " << ty);
      REQUIRE(k == sl.size());  // every surface entry is in the media list, in the same order
      for (std::uint32_t y = ty * ts; y < std::min((ty + 1u) * ts, h); ++y)
        for (std::uint32_t x = tx * ts; x < std::min((tx + 1u) * ts, w); ++x) {
          const std::size_t p = std::size_t{y} * w + x;
          if (f.images.normal[4 * p + 3] <= 0.5f) continue;
          std::vector<glm::dvec3> each;
          (void)test::pixel_reference(f.images, x, y, &each);
          const double bound = kIrradianceCutoff * (f.images.albedo[4 * p] + f.images.specular[4 * p]);
          for (const std::uint32_t i : dropped) {
            ++checked;
            const glm::dvec3 term = each[i];
            INFO("pixel " << x << ", " << y << " light " << i);
            // Unattenuated: the medium only lowers what reaches the surface.
            CHECK(std::max(term.x, std::max(term.y, term.z)) <= bound * 1.001);
          }
        }
    }
  // The check above is not vacuous: the surfaces' lists are much shorter and were tested on pixels.
  CHECK(surface_entries * 2 < media_entries);
  CHECK(checked > 1000);
}

TEST_CASE("in clear air the core builds one tile list, shared by every pass", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.record_trace = false});
  render::GpuScene gpu;
  const Frame f = render_frame(*device, jobs, gpu, lit_floor(false));
  const auto* lights = f.renderer->graph().blackboard().find<render::SceneLights>();
  REQUIRE(lights != nullptr);
  CHECK(lights->surface_grid == lights->grid);
  CHECK(has_pass(*f.renderer, "scene-light-cull"));
  CHECK_FALSE(has_pass(*f.renderer, "scene-light-cull-surfaces"));
}

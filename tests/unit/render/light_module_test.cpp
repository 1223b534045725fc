// A module's DeferredPass sees the frame's lights: SceneLights' buffer and tile grid are bound at
// BRUME_SSBO_LIGHTS / BRUME_SSBO_LIGHT_GRID, and its tile lists hold every light reaching its pixels.
#include <catch2/catch.hpp>

#include "brume/render/deferred_pass.hpp"
#include "brume/render/light_records.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "light_frame.hpp"

using namespace brume;

namespace {

constexpr const char* kFragment = R"(#version 450 core
#include "lights.glsl"
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() {
  uint tile = brume_light_tile(gl_FragCoord.xy);
  o_color = vec4(float(brume_tile_light_count(tile)), float(u_light_counts.x), float(brume_first_directional()), 1.0);
}
)";

// Writes, per pixel, the length of its tile's light list, the light count and the first directional.
class LightProbe final : public render::RenderModule {
 public:
  [[nodiscard]] std::string_view name() const override { return "light-probe"; }
  Status init(render::ModuleContext& ctx) override {
    render::DeferredPassDesc d;
    d.name = "light-probe-pass";
    d.fragment = {kFragment, {}};
    d.output_name = "light-probe-color";
    d.output_format = graph::TextureFormat::kRGBA32F;
    d.compose = render::DeferredCompose::over_scene_color;
    d.cpu_fragment = [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
      const render::LightBufferView lights(b);
      const render::LightGridView grid(b);
      const std::uint32_t tile = grid.tile(in.x, in.y);
      out.colors[0] = {static_cast<float>(grid.count(tile)), static_cast<float>(lights.total()),
                       static_cast<float>(lights.first_directional()), 1.0f};
    };
    auto p = render::DeferredPass::create(ctx.device, d);
    BRUME_TRY(p);
    pass_ = std::move(*p);
    return {};
  }
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::media); }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage) override {
    struct Empty {
      float unused[4];
    };
    auto out = pass_.add(graph, view, ctx, {}, Empty{});
    BRUME_TRY(out);
    return {};
  }

 private:
  render::DeferredPass pass_;
};

}  // namespace

TEST_CASE("a module's deferred pass walks the frame's light buffer and tile lists (every reaching light listed)", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = nullptr, .record_trace = false});
  scene::SceneData s = test::many_lights_scene(24);
  test::add_light(s, scene::DirectionalLight{glm::vec3(1.0f), 0.0f, {}}, {0, 5, 0});
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  render::RendererDesc desc;
  desc.width = test::kLightW;
  desc.height = test::kLightH;
  desc.light_cull = {0.05f, 0.05f};
  auto r = render::Renderer::create(*device, jobs, gpu, desc);
  REQUIRE(r.ok());
  REQUIRE((*r)->add_module(std::make_unique<LightProbe>()).ok());
  test::LightFrameImages f;
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, desc.width, desc.height, 0, 0.0}, f.view).ok());
  REQUIRE((*r)->render(registry, f.view).ok());
  const auto* color = (*r)->graph().blackboard().find<render::SceneColor>();
  const auto* gb = (*r)->graph().blackboard().find<render::SceneGBuffer>();
  REQUIRE(color != nullptr);
  const std::size_t n = std::size_t{desc.width} * desc.height;
  const std::vector<float> probe = test::read_floats(*device, **r, color->color, n * 4);
  f.normal = test::read_floats(*device, **r, gb->normal, n * 4);
  f.albedo = test::read_floats(*device, **r, gb->albedo, n * 4);
  f.specular = test::read_floats(*device, **r, gb->specular, n * 4);
  f.depth = test::read_floats(*device, **r, gb->depth, n);
  std::size_t listed = 0;
  for (std::uint32_t y = 0; y < desc.height; ++y)
    for (std::uint32_t x = 0; x < desc.width; ++x) {
      const std::size_t i = std::size_t{y} * desc.width + x;
      REQUIRE(probe[4 * i + 1] == 289.0f);  // 256 points + 32 spots + 1 sun
      REQUIRE(probe[4 * i + 2] == 288.0f);
      if (f.normal[4 * i + 3] < 0.5f) continue;
      // The lights whose I / d^2 at this pixel reaches the cutoff must be in its tile's list.
      const glm::dvec3 p = test::pixel_world(f.view, x, y, f.depth[i]);
      std::size_t needed = 0;
      const auto need = [&](glm::vec3 pos, glm::vec3 intensity, float range) {
        const double d = glm::length(glm::dvec3(pos) - p);
        const double imax = std::max(intensity.x, std::max(intensity.y, intensity.z));
        needed += imax / (d * d) >= 0.05 * (1 + 1e-3) && (range == 0.0f || d < range * (1 - 1e-3));
      };
      for (std::size_t k = 0; k < f.view.point_lights.size(); ++k)
        need(f.view.point_lights.position_m[k], f.view.point_lights.intensity_w_per_sr[k], f.view.point_lights.range_m[k]);
      for (std::size_t k = 0; k < f.view.spot_lights.size(); ++k)
        need(f.view.spot_lights.position_m[k], f.view.spot_lights.intensity_w_per_sr[k], f.view.spot_lights.range_m[k]);
      CHECK(probe[4 * i] >= static_cast<float>(needed));
      CHECK(probe[4 * i] <= 288.0f);
      listed += static_cast<std::size_t>(probe[4 * i]);
    }
  REQUIRE(listed > 0);
  WARN("module pass: mean tile list " << double(listed) / double(n) << " lights per pixel (cutoff 0.05 W/m^2)");
}

// The composition order on the null device: for every subset of stage writers (small modules
// standing in for the techniques), every declared pass runs, in the documented stage order, and the
// frame's radiance is the composition of all of them — no stage discards another's output.
//
// The scene has a camera and nothing else, so the core lighting writes black and each probe's
// operation is known exactly: surfaces add a radiance, media apply T * L + b, clouds blend
// (1 - a) * L + a * c. The expected pixel is that arithmetic followed by Reinhard and sRGB encoding
// written out here, independent of the tone-map pass's code.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/render/deferred_pass.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/rhi/cpu_sampling.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/scene_data.hpp"
#include "brume/scene/transform.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 16, kH = 8;

// Valid GLSL for the GL backend; the null device runs the CPU twin below.
constexpr std::string_view kFragment = R"(#version 450 core
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
layout(binding = 4) uniform sampler2D t_scene_color;
layout(std140, binding = 2) uniform ProbeBlock { vec4 u_value; vec4 u_params; };
void main() {
  vec3 l = texelFetch(t_scene_color, ivec2(gl_FragCoord.xy), 0).rgb;
  o_color = u_params.x < 0.5 ? vec4(u_value.rgb, 0.0) : vec4(u_params.y * l + u_value.rgb * u_params.z, 1.0);
}
)";

struct ProbeBlock {
  glm::vec4 value;   // rgb: the radiance added (surfaces), b (media) or c (clouds)
  glm::vec4 params;  // x: 0 additive contribution, 1 reads SceneColor; y: factor on L; z: factor on value
};

using Rgb = std::array<float, 3>;

struct ProbeSpec {
  std::string name;
  render::Stage stage;
  Rgb value;
  float factor_l = 1.0f;      // media: T; clouds: 1 - a
  float factor_value = 1.0f;  // media: 1;  clouds: a
};

class StageProbe final : public render::RenderModule {
 public:
  explicit StageProbe(ProbeSpec spec) : spec_(std::move(spec)) {}
  [[nodiscard]] std::string_view name() const override { return spec_.name; }
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(spec_.stage); }
  Status init(render::ModuleContext& ctx) override {
    const bool additive = spec_.stage == render::Stage::surfaces;
    pass_name_ = spec_.name + "-pass";
    output_name_ = spec_.name + "-color";
    render::DeferredPassDesc d;
    d.name = pass_name_;
    d.fragment = {kFragment, {}};
    d.output_name = output_name_;
    d.compose = additive ? render::DeferredCompose::add_to_scene_color : render::DeferredCompose::over_scene_color;
    d.cpu_fragment = [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
      const auto block = b.uniform<ProbeBlock>(BRUME_UBO_PASS);
      if (block.params.x < 0.5f) {
        out.colors[0] = {block.value.r, block.value.g, block.value.b, 0.0f};
        return;
      }
      const rhi::Float4 l = rhi::texel_fetch(b.texture(BRUME_TEX_SCENE_COLOR), static_cast<std::int32_t>(in.x),
                                             static_cast<std::int32_t>(in.y));
      out.colors[0] = {block.params.y * l[0] + block.value.r * block.params.z,
                       block.params.y * l[1] + block.value.g * block.params.z,
                       block.params.y * l[2] + block.value.b * block.params.z, 1.0f};
    };
    auto p = render::DeferredPass::create(ctx.device, d);
    BRUME_TRY(p);
    pass_ = std::move(*p);
    return {};
  }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage stage) override {
    if (stage != spec_.stage) return {};
    const bool additive = spec_.stage == render::Stage::surfaces;
    const ProbeBlock block{glm::vec4(spec_.value[0], spec_.value[1], spec_.value[2], 0.0f),
                           glm::vec4(additive ? 0.0f : 1.0f, spec_.factor_l, spec_.factor_value, 0.0f)};
    auto out = pass_.add(graph, view, ctx, {}, block);
    BRUME_TRY(out);
    return {};
  }

  // What this probe does to a pixel's radiance, stated directly.
  [[nodiscard]] Rgb apply(const Rgb& l) const {
    Rgb r{};
    for (int c = 0; c < 3; ++c) {
      const auto i = static_cast<std::size_t>(c);
      r[i] = spec_.stage == render::Stage::surfaces ? l[i] + spec_.value[i]
                                                   : spec_.factor_l * l[i] + spec_.factor_value * spec_.value[i];
    }
    return r;
  }

 private:
  ProbeSpec spec_;
  std::string pass_name_, output_name_;
  render::DeferredPass pass_;
};

// Values exact in half precision, so the rgba16f SceneColor holds them without rounding.
ProbeSpec surfaces_a() { return {"probe-surfaces-a", render::Stage::surfaces, {0.25f, 0.5f, 0.125f}}; }
ProbeSpec surfaces_b() { return {"probe-surfaces-b", render::Stage::surfaces, {0.0625f, 0.0f, 0.25f}}; }
ProbeSpec media() { return {"probe-media", render::Stage::media, {0.0625f, 0.125f, 0.25f}, 0.5f, 1.0f}; }
ProbeSpec clouds() { return {"probe-clouds", render::Stage::clouds, {1.0f, 0.5f, 0.25f}, 0.75f, 0.25f}; }

float srgb_encode(float c) { return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f; }
std::uint8_t display_byte(float radiance) {  // exposure 1, Reinhard, sRGB, unorm8
  const float ldr = radiance / (1.0f + radiance);
  return static_cast<std::uint8_t>(std::lround(std::clamp(srgb_encode(ldr), 0.0f, 1.0f) * 255.0f));
}

struct Frame {
  std::vector<std::string> passes;
  std::vector<std::uint8_t> pixels;
  std::uint64_t trace_hash = 0;
};

// Adds the probes in the order given (the renderer must still run them in stage order).
Frame render_with(const std::vector<ProbeSpec>& specs, std::uint32_t threads) {
  jobs::JobSystem jobs({.worker_threads = threads});
  auto device = rhi::create_null_device({.jobs = &jobs});
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, scene::SceneData{}).ok());
  ecs::Registry registry;
  const ecs::Entity camera = registry.create();
  registry.emplace<scene::Camera>(camera);
  registry.emplace<scene::Transform>(camera);
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = kW, .height = kH, .aces = false});
  REQUIRE(renderer.ok());
  for (const ProbeSpec& s : specs) {
    REQUIRE((*renderer)->add_module(std::make_unique<StageProbe>(s)).ok());
  }
  render::FrameView view;
  Frame out;
  device->clear_trace();
  for (std::uint64_t f = 0; f < 2; ++f) {
    REQUIRE(render::update_world_transforms(registry).ok());
    REQUIRE(render::extract_frame(registry, {camera, kW, kH, f, 0.0}, view).ok());
    const Status s = (*renderer)->render(registry, view);
    INFO((s.ok() ? std::string() : s.error().message));
    REQUIRE(s.ok());
  }
  for (std::uint32_t i : (*renderer)->graph().execution_order())
    out.passes.emplace_back((*renderer)->graph().pass(i).name);
  auto px = (*renderer)->read_output_rgba8();
  REQUIRE(px.ok());
  out.pixels = std::move(*px);
  out.trace_hash = device->trace_hash();
  return out;
}

std::ptrdiff_t position(const std::vector<std::string>& passes, const std::string& name) {
  const auto it = std::find(passes.begin(), passes.end(), name);
  return it == passes.end() ? -1 : it - passes.begin();
}

}  // namespace

TEST_CASE("Every subset of surface, media and clouds writers composes in stage order, none discarding another", "[null]") {
  const std::vector<ProbeSpec> all{surfaces_a(), surfaces_b(), media(), clouds()};
  // Each bit of the mask picks one writer; they are added in reverse so order of addition across
  // stages cannot be what puts them in order.
  const auto mask = GENERATE(range(0u, 16u));
  std::vector<ProbeSpec> specs;
  for (std::size_t i = all.size(); i-- > 0;)
    if ((mask >> i) & 1u) specs.push_back(all[i]);
  const Frame frame = render_with(specs, 2);
  INFO("mask " << mask);

  // Every declared pass ran; none of them was culled, though only the tone map reads the last one.
  const std::ptrdiff_t lighting = position(frame.passes, "scene-lighting");
  const std::ptrdiff_t tonemap = position(frame.passes, "scene-tonemap");
  REQUIRE(position(frame.passes, "scene-gbuffer") == 0);
  REQUIRE(lighting > 0);
  REQUIRE(tonemap == static_cast<std::ptrdiff_t>(frame.passes.size()) - 1);
  std::array<std::ptrdiff_t, 3> first{}, last{};
  first.fill(1 << 20);
  last.fill(-1);
  for (const ProbeSpec& p : specs) {
    const std::ptrdiff_t at = position(frame.passes, p.name + "-pass");
    INFO(p.name);
    REQUIRE(at > lighting);
    REQUIRE(at < tonemap);
    const auto st = static_cast<std::size_t>(p.stage);
    first[st] = std::min(first[st], at);
    last[st] = std::max(last[st], at);
  }
  // The documented order: surfaces, then media, then clouds.
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = a + 1; b < 3; ++b)
      if (last[a] >= 0 && last[b] >= 0) CHECK(last[a] < first[b]);

  // The radiance: the core's black, then each writer's operation in stage order.
  Rgb l{0.0f, 0.0f, 0.0f};
  for (const render::Stage stage : render::kStageOrder)
    for (const ProbeSpec& s : all)
      if (s.stage == stage && std::find_if(specs.begin(), specs.end(), [&](const ProbeSpec& x) { return x.name == s.name; }) != specs.end())
        l = StageProbe(s).apply(l);
  for (std::size_t p = 0; p < std::size_t{kW} * kH; ++p)
    for (std::size_t c = 0; c < 3; ++c) {
      INFO("pixel " << p << " channel " << c << " radiance " << l[c]);
      REQUIRE(std::abs(int{frame.pixels[p * 4 + c]} - int{display_byte(l[c])}) <= 1);
    }
}

TEST_CASE("A composed frame's command trace is the same for every thread count", "[null]") {
  const std::vector<ProbeSpec> specs{clouds(), media(), surfaces_b(), surfaces_a()};
  const std::uint64_t serial = render_with(specs, 0).trace_hash;
  CHECK(render_with(specs, 1).trace_hash == serial);
  CHECK(render_with(specs, 3).trace_hash == serial);
  // And the trace sees the composition: without the media writer it differs.
  CHECK(render_with({clouds(), surfaces_b(), surfaces_a()}, 0).trace_hash != serial);
}

namespace {
class BadStages final : public render::RenderModule {
 public:
  [[nodiscard]] std::string_view name() const override { return "bad-stages"; }
  [[nodiscard]] render::StageMask stages() const override { return render::StageMask{1} << 7; }
  Status init(render::ModuleContext&) override { return {}; }
  Status add_passes(graph::FrameGraph&, const render::FrameView&, render::ModuleContext&, render::Stage) override {
    return {};
  }
};
}  // namespace

TEST_CASE("A module that declares a stage the renderer does not have is refused by name", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, scene::SceneData{}).ok());
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = kW, .height = kH});
  REQUIRE(renderer.ok());
  const Status s = (*renderer)->add_module(std::make_unique<BadStages>());
  REQUIRE_FALSE(s.ok());
  CHECK_THAT(s.error().message, Catch::Contains("bad-stages") && Catch::Contains("unknown stages"));
}

TEST_CASE("A compose-mode pass with no SceneColor before it names the pass and what is missing", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  render::DeferredPassDesc d;
  d.name = "probe-orphan";
  d.fragment = {kFragment, {}};
  d.output_name = "probe-orphan-color";
  d.compose = render::DeferredCompose::over_scene_color;
  auto pass = render::DeferredPass::create(*device, d);
  REQUIRE(pass.ok());
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, scene::SceneData{}).ok());
  render::RhiFrameBackend backend(*device);
  graph::FrameGraph graph(backend);
  render::FramebufferCache fbs(*device);
  render::FrameView view;
  view.camera.width = kW;
  view.camera.height = kH;
  (void)graph.blackboard().add(render::SceneGBuffer{});
  render::ModuleContext ctx{*device, jobs, gpu, fbs, {}, {}, {}};
  const auto out = pass->add(graph, view, ctx, {}, ProbeBlock{});
  REQUIRE_FALSE(out.ok());
  CHECK_THAT(out.error().message, Catch::Contains("probe-orphan") && Catch::Contains("SceneColor"));
}

// DeferredPass on the null device: the pass it declares (G-buffer and imported inputs sampled, one
// colour output), its errors, and the pixels its CPU twin draws: v_uv at each pixel centre, the
// module's block and an input texel reach the fragment stage as the GLSL would see them.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/deferred_pass.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/texture_upload.hpp"
#include "brume/rhi/cpu_sampling.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 20, kH = 12;

// Any valid GLSL: the null device runs the CPU twin.
constexpr std::string_view kFragment = R"(#version 450 core
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(v_uv, 0.0, 1.0); }
)";

struct TestBlock {
  float value[4];
};

class TestModule final : public render::RenderModule {
 public:
  [[nodiscard]] std::string_view name() const override { return "test"; }
  Status init(render::ModuleContext& ctx) override {
    device_ = &ctx.device;
    const float texels[] = {0.0f, 0.0f, 0.0f, 0.0f, 7.5f, 0.0f, 0.0f, 0.0f};  // 2x1, texel 1 = 7.5
    auto t = render::create_float_table(ctx.device, {.name = "test-input", .width = 2, .height = 1}, texels);
    BRUME_TRY(t);
    input_ = *t;
    render::DeferredPassDesc d;
    d.name = "test-deferred";
    d.fragment = {kFragment, {}};
    d.output_name = "test-color";
    d.cpu_fragment = [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
      const auto block = b.uniform<TestBlock>(BRUME_UBO_PASS);
      out.colors[0] = {in.varyings[0][0], in.varyings[0][1], block.value[0],
                       rhi::texel_fetch(b.texture(BRUME_TEX_MODULE_FIRST), 1, 0)[0]};
    };
    auto p = render::DeferredPass::create(ctx.device, d);
    BRUME_TRY(p);
    pass_ = std::move(*p);
    return {};
  }
  [[nodiscard]] render::StageMask stages() const override { return render::stage_bit(render::Stage::media); }
  Status add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                    render::Stage) override {
    const render::DeferredInput inputs[] = {{"test-input", input_, ctx.nearest_clamp}};
    auto out = pass_.add(graph, view, ctx, inputs, TestBlock{{0.625f, 0, 0, 0}});
    BRUME_TRY(out);
    output = out->color;
    return graph.blackboard().replace(render::SceneColor{out->color});
  }
  ~TestModule() override {
    if (device_ != nullptr) (void)device_->destroy(input_);
  }
  graph::TextureHandle output;

 private:
  rhi::Device* device_ = nullptr;
  rhi::TextureHandle input_;
  render::DeferredPass pass_;
};

}  // namespace

TEST_CASE("A deferred pass samples the G-buffer and its inputs and writes one colour target", "[null]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const scene::SceneData s = scene::build_pavilion(1);
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = kW, .height = kH});
  REQUIRE(renderer.ok());
  auto module = std::make_unique<TestModule>();
  TestModule* m = module.get();
  REQUIRE((*renderer)->add_module(std::move(module)).ok());
  render::FrameView view;
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, kW, kH, 0, 0.0}, view).ok());
  REQUIRE((*renderer)->render(registry, view).ok());

  const graph::FrameGraph& g = (*renderer)->graph();
  bool found = false;
  for (std::uint32_t i : g.execution_order()) found = found || g.pass(i).name == "test-deferred";
  CHECK(found);
  for (std::uint32_t r = 0; r < g.resource_count(); ++r) {
    const graph::ResourceInfo info = g.resource(r);
    if (info.name == "test-input") {
      CHECK(info.origin == graph::ResourceOrigin::kImported);
      CHECK(info.texture_usage == graph::TextureUsage::sampled);
    }
    if (info.name == "scene-normal") CHECK((info.texture_usage & graph::TextureUsage::sampled) != graph::TextureUsage::none);
  }
  const graph::ResourceInfo out = g.resource(m->output);
  CHECK(out.origin == graph::ResourceOrigin::kTransient);
  CHECK((out.texture_usage & graph::TextureUsage::color_target) != graph::TextureUsage::none);

  // The CPU twin's pixels: v_uv = ((i + 0.5) / W, (j + 0.5) / H) at pixel (i, j), stored as
  // rgba16f (relative rounding 2^-11); the block's 0.625 and the texel's 7.5 are exact in half.
  auto bytes = device->read_texture(render::texture_of(out.backend_id));
  REQUIRE(bytes.ok());
  REQUIRE(bytes->size() == std::size_t{kW} * kH * 8);
  const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
  for (std::uint32_t j = 0; j < kH; ++j)
    for (std::uint32_t i = 0; i < kW; ++i) {
      const std::size_t p = (std::size_t{j} * kW + i) * 4;
      const float u = (static_cast<float>(i) + 0.5f) / kW, v = (static_cast<float>(j) + 0.5f) / kH;
      CHECK(std::abs(rhi::half_to_float(half[p + 0]) - u) <= u * 0x1p-11f);
      CHECK(std::abs(rhi::half_to_float(half[p + 1]) - v) <= v * 0x1p-11f);
      CHECK(rhi::half_to_float(half[p + 2]) == 0.625f);
      CHECK(rhi::half_to_float(half[p + 3]) == 7.5f);
    }
}

TEST_CASE("DeferredPass errors name the pass: no G-buffer, too many inputs, a dead input", "[null]") {
  auto device = rhi::create_null_device();
  jobs::JobSystem jobs;
  render::GpuScene gpu;
  render::FramebufferCache fbs(*device);
  render::RhiFrameBackend backend(*device);
  graph::FrameGraph graph(backend);
  render::ModuleContext ctx{*device, jobs, gpu, fbs, {}, {}, {}};
  render::FrameView view;
  view.camera.width = 4;
  view.camera.height = 4;

  auto pass = render::DeferredPass::create(*device, {.name = "test-pass", .fragment = {kFragment, {}}, .output_name = "o"});
  REQUIRE(pass.ok());
  auto r = pass->add(graph, view, ctx, {}, TestBlock{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("test-pass") && Catch::Contains("scene-gbuffer"));

  std::vector<render::DeferredInput> many(11, render::DeferredInput{"x", {}, {}});
  r = pass->add(graph, view, ctx, many, TestBlock{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("test-pass") && Catch::Contains("11 inputs"));

  const render::DeferredInput dead[] = {{"stale-lut", rhi::TextureHandle{}, {}}};
  r = pass->add(graph, view, ctx, dead, TestBlock{});
  REQUIRE_FALSE(r.ok());
  CHECK_THAT(r.error().message, Catch::Contains("stale-lut"));

  CHECK_FALSE(render::DeferredPass::create(*device, {.name = "", .fragment = {kFragment, {}}, .output_name = "o"}).ok());
  auto no_output = render::DeferredPass::create(*device, {.name = "p", .fragment = {kFragment, {}}});
  REQUIRE_FALSE(no_output.ok());
  CHECK_THAT(no_output.error().message, Catch::Contains("output_name"));
}

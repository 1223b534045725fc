// Host-target mode's passes: `scene-host-gbuffer` (GLSL + CPU twin) and `scene-host-composite` (a copy).
#include "host_target_passes.hpp"

#include <cmath>
#include <utility>

#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/gbuffer_surface.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/render_shaders.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/rhi/cpu_sampling.hpp"

namespace brume::render {
namespace {

// host_gbuffer.frag, statement by statement.
rhi::CpuFragmentKernel host_gbuffer_fragment() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto x = static_cast<std::int32_t>(std::floor(in.x)), y = static_cast<std::int32_t>(std::floor(in.y));
    const float depth = rhi::texel_fetch(b.texture(BRUME_TEX_GBUFFER_DEPTH), x, y)[0];
    out.colors[0] = depth < 1.0f ? rhi::Float4{0.0f, 1.0f, 0.0f, kSurfaceIdOpaque} : rhi::Float4{0.0f, 0.0f, 0.0f, kSurfaceIdSky};
    // colors[1..3] stay zero: no albedo, specular or emission.
  };
}

struct GBufferData {
  graph::TextureHandle depth, normal, albedo, specular, emission;
  std::uint32_t framebuffer = 0;
};

// host_composite.frag.
rhi::CpuFragmentKernel host_composite_fragment() {
  return [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
    const auto x = static_cast<std::int32_t>(std::floor(in.x)), y = static_cast<std::int32_t>(std::floor(in.y));
    out.colors[0] = rhi::texel_fetch(b.texture(BRUME_TEX_SCENE_COLOR), x, y);
  };
}

struct CompositeData {
  graph::TextureHandle from, to;
  std::uint32_t framebuffer = 0;
};

graph::TextureDesc target(std::uint32_t w, std::uint32_t h, graph::TextureFormat f) {
  graph::TextureDesc d;
  d.width = w;
  d.height = h;
  d.format = f;
  return d;
}

}  // namespace

Result<HostTargetPasses> HostTargetPasses::create(rhi::Device& device) {
  rhi::ShaderDesc sd{.name = "scene-host-gbuffer",
                     .vertex = fullscreen_vertex_stage(),
                     .fragment = {shaders::host_gbuffer_frag, shaders::host_gbuffer_frag_files}};
  sd.cpu_raster = {.vertex = rhi::fullscreen_vertex_kernel(), .fragment = host_gbuffer_fragment(), .varyings = 1};
  auto shader = device.create_shader(sd);
  BRUME_TRY(shader);
  rhi::GraphicsPipelineDesc pd{.name = "scene-host-gbuffer", .shader = *shader};
  pd.color_targets = 4;
  auto pipeline = device.create_graphics_pipeline(pd);
  if (!pipeline) {
    (void)device.destroy(*shader);
    return pipeline.error();
  }
  auto composite = create_fullscreen_pipeline(device, "scene-host-composite",
                                              {shaders::host_composite_frag, shaders::host_composite_frag_files},
                                              host_composite_fragment());
  if (!composite) {
    (void)device.destroy(*pipeline);
    (void)device.destroy(*shader);
    return composite.error();
  }
  HostTargetPasses p;
  p.device_ = &device;
  p.shader_ = *shader;
  p.pipeline_ = *pipeline;
  p.composite_ = *composite;
  return p;
}

HostTargetPasses::HostTargetPasses(HostTargetPasses&& o) noexcept
    : device_(std::exchange(o.device_, nullptr)), shader_(o.shader_), pipeline_(o.pipeline_), composite_(o.composite_) {}

HostTargetPasses& HostTargetPasses::operator=(HostTargetPasses&& o) noexcept {
  if (this != &o) {
    release();
    device_ = std::exchange(o.device_, nullptr);
    shader_ = o.shader_;
    pipeline_ = o.pipeline_;
    composite_ = o.composite_;
  }
  return *this;
}

HostTargetPasses::~HostTargetPasses() { release(); }

void HostTargetPasses::release() {
  if (device_ == nullptr) return;
  (void)device_->destroy(pipeline_);
  (void)device_->destroy(shader_);
  destroy_fullscreen_pipeline(*device_, composite_);
  device_ = nullptr;
}

SceneGBuffer HostTargetPasses::add_gbuffer(graph::FrameGraph& graph, FramebufferCache& framebuffers,
                                           graph::TextureHandle depth, std::uint32_t w, std::uint32_t h,
                                           rhi::SamplerHandle nearest) const {
  const FramebufferCache* fbs = &framebuffers;
  const auto pipeline = pipeline_;
  auto& data = graph.add_pass<GBufferData>(
      "scene-host-gbuffer",
      [&](graph::PassBuilder& b, GBufferData& d) {
        d.depth = b.read(depth, graph::TextureUsage::sampled);
        const auto color = [&](std::string_view name, graph::TextureFormat f) {
          return b.write(b.create_texture(name, target(w, h, f)), graph::TextureUsage::color_target);
        };
        d.normal = color("scene-normal", graph::TextureFormat::kRGBA16F);
        d.albedo = color("scene-albedo", graph::TextureFormat::kRGBA8);
        d.specular = color("scene-specular", graph::TextureFormat::kRGBA16F);
        d.emission = color("scene-emission", graph::TextureFormat::kRGBA16F);
        d.framebuffer = framebuffers.request({d.normal, d.albedo, d.specular, d.emission});
      },
      [pipeline, fbs, nearest](const GBufferData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        rhi::RenderPassDesc rp;
        rp.framebuffer = fbs->get(d.framebuffer);
        for (std::size_t i = 0; i < 4; ++i) rp.colors[i].op = rhi::LoadOp::dont_care;
        cl.begin_render_pass(rp);
        cl.bind_pipeline(pipeline);
        cl.bind_texture(BRUME_TEX_GBUFFER_DEPTH, texture_of(res.texture(d.depth)), nearest);
        draw_fullscreen(cl);
      });
  return SceneGBuffer{data.depth, data.normal, data.albedo, data.specular, data.emission};
}

graph::TextureHandle HostTargetPasses::add_composite(graph::FrameGraph& graph, FramebufferCache& framebuffers,
                                                     graph::TextureHandle composed, graph::TextureHandle host_color,
                                                     rhi::SamplerHandle nearest) const {
  const FramebufferCache* fbs = &framebuffers;
  const auto pipeline = composite_.pipeline;
  auto& data = graph.add_pass<CompositeData>(
      "scene-host-composite",
      [&](graph::PassBuilder& b, CompositeData& d) {
        d.from = b.read(composed, graph::TextureUsage::sampled);
        d.to = b.write(host_color, graph::TextureUsage::color_target);
        d.framebuffer = framebuffers.request({d.to});
      },
      [pipeline, fbs, nearest](const CompositeData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        begin_fullscreen(cl, fbs->get(d.framebuffer), pipeline);
        cl.bind_texture(BRUME_TEX_SCENE_COLOR, texture_of(res.texture(d.from)), nearest);
        draw_fullscreen(cl);
      });
  return data.to;
}

}  // namespace brume::render

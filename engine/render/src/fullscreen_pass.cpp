// Full-screen pass helpers shared by the core passes and the modules' deferred passes.
#include "brume/render/fullscreen_pass.hpp"

#include <utility>

#include "brume/graph/pass_builder.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"

namespace brume::render {

Result<FullscreenPipeline> create_fullscreen_pipeline(rhi::Device& device, std::string_view name,
                                                      rhi::StageSource fragment, rhi::CpuFragmentKernel cpu_fragment,
                                                      rhi::BlendMode blend) {
  rhi::ShaderDesc desc{.name = name, .vertex = fullscreen_vertex_stage(), .fragment = fragment};
  if (cpu_fragment)
    desc.cpu_raster = {.vertex = rhi::fullscreen_vertex_kernel(), .fragment = std::move(cpu_fragment), .varyings = 1};
  auto shader = device.create_shader(desc);
  BRUME_TRY(shader);
  rhi::GraphicsPipelineDesc pd{.name = name, .shader = *shader};
  pd.blend[0] = blend;
  auto pipeline = device.create_graphics_pipeline(pd);
  if (!pipeline) {
    (void)device.destroy(*shader);
    return pipeline.error();
  }
  return FullscreenPipeline{*shader, *pipeline};
}

void destroy_fullscreen_pipeline(rhi::Device& device, FullscreenPipeline& p) {
  (void)device.destroy(p.pipeline);
  (void)device.destroy(p.shader);
  p = {};
}

void begin_fullscreen(rhi::CommandList& cl, rhi::FramebufferHandle framebuffer, rhi::PipelineHandle pipeline,
                      rhi::LoadOp op) {
  rhi::RenderPassDesc rp;
  rp.framebuffer = framebuffer;
  rp.colors[0].op = op;
  cl.begin_render_pass(rp);
  cl.bind_pipeline(pipeline);
}

void draw_fullscreen(rhi::CommandList& cl) {
  cl.draw(3);
  cl.end_render_pass();
}

void bind_gbuffer(rhi::CommandList& cl, const graph::PassResources& res, const SceneGBuffer& g, rhi::SamplerHandle s) {
  cl.bind_texture(BRUME_TEX_GBUFFER_DEPTH, texture_of(res.texture(g.depth)), s);
  cl.bind_texture(BRUME_TEX_GBUFFER_NORMAL, texture_of(res.texture(g.normal)), s);
  cl.bind_texture(BRUME_TEX_GBUFFER_ALBEDO, texture_of(res.texture(g.albedo)), s);
  cl.bind_texture(BRUME_TEX_GBUFFER_SPECULAR, texture_of(res.texture(g.specular)), s);
  cl.bind_texture(BRUME_TEX_GBUFFER_EMISSION, texture_of(res.texture(g.emission)), s);
}

SceneGBuffer read_gbuffer(graph::PassBuilder& b, const SceneGBuffer& g) {
  constexpr auto kSampled = graph::TextureUsage::sampled;
  return {b.read(g.depth, kSampled), b.read(g.normal, kSampled), b.read(g.albedo, kSampled),
          b.read(g.specular, kSampled), b.read(g.emission, kSampled)};
}

}  // namespace brume::render

// Helpers every deferred (full-screen) pass needs: its shader and pipeline, and the G-buffer bindings.
#pragma once

#include <string_view>

#include "brume/base/error.hpp"
#include "brume/graph/pass_builder.hpp"
#include "brume/graph/pass_resources.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

// A full-screen triangle (fullscreen_vertex_stage()) with `fragment`; no depth, one target, `blend`.
// With `cpu_fragment` the shader also carries its CPU twin (rhi::fullscreen_vertex_kernel() and
// the kernel, v_uv as varying 0), so the null device rasterises the pass instead of only recording it.
struct FullscreenPipeline {
  rhi::ShaderHandle shader;
  rhi::PipelineHandle pipeline;
};
[[nodiscard]] Result<FullscreenPipeline> create_fullscreen_pipeline(rhi::Device& device, std::string_view name,
                                                                   rhi::StageSource fragment,
                                                                   rhi::CpuFragmentKernel cpu_fragment = {},
                                                                   rhi::BlendMode blend = rhi::BlendMode::replace);
void destroy_fullscreen_pipeline(rhi::Device& device, FullscreenPipeline& p);

// Opens a render pass on `framebuffer` and binds `pipeline`; draw_fullscreen() draws the triangle
// and closes the pass. Contents are not loaded (the pass covers every pixel) unless `op` is load
// (a pass that blends onto what is there).
void begin_fullscreen(rhi::CommandList& cl, rhi::FramebufferHandle framebuffer, rhi::PipelineHandle pipeline,
                      rhi::LoadOp op = rhi::LoadOp::dont_care);
void draw_fullscreen(rhi::CommandList& cl);

// Binds depth, normal, albedo, specular and emission at their BRUME_TEX_GBUFFER_* slots.
void bind_gbuffer(rhi::CommandList& cl, const graph::PassResources& res, const SceneGBuffer& gbuffer,
                  rhi::SamplerHandle sampler);

// Declares reads of every G-buffer texture; returns the entry with the handles as read.
[[nodiscard]] SceneGBuffer read_gbuffer(graph::PassBuilder& b, const SceneGBuffer& gbuffer);

}  // namespace brume::render

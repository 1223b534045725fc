// translucent-brdf-thickness: the back faces of the frame's translucent meshes in a camera-sized depth
// target, the exit point of each translucent pixel's view ray that the transmission pass (Lcr) needs.
//
// Front faces are culled and depth-tested `less`, so a texel keeps the nearest back face behind the
// pixel: the one closing the object the pixel shows, even where another translucent object lies
// further back (a max-depth target of both faces would take the further object's). It needs the
// meshes wound counter-clockwise seen from outside (glTF's rule; the procedural builders' too).
// The vertex stage is the core's shadow_depth.vert (world matrix per draw, one view-projection).
#pragma once

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/render_module.hpp"
#include "brume/rhi/device.hpp"

namespace brume::translucent_brdf {

struct ThicknessPipeline {
  rhi::ShaderHandle shader;
  rhi::PipelineHandle pipeline;
};
[[nodiscard]] Result<ThicknessPipeline> create_thickness_pipeline(rhi::Device& device);
void destroy_thickness_pipeline(rhi::Device& device, ThicknessPipeline& p);

// Adds the pass drawing every translucent primitive of `view`'s draws; returns its depth texture
// (1 where no back face was drawn).
[[nodiscard]] Result<graph::TextureHandle> add_thickness_pass(graph::FrameGraph& graph, const render::FrameView& view,
                                                              render::ModuleContext& ctx, const ThicknessPipeline& p);

}  // namespace brume::translucent_brdf

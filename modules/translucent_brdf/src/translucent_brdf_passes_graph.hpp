// Declaring one translucent-brdf full-screen pass in the frame graph: G-buffer, the frame's lights and
// shadow maps, earlier passes' transients as inputs, one new output.
//
// DeferredPass imports persistent textures only; these passes read each other's transients, so the
// module declares them itself with the same bindings DeferredPass documents.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/render_module.hpp"
#include "brume/translucent_brdf/translucent_brdf_passes.hpp"

namespace brume::translucent_brdf {

struct GraphPassSpec {
  std::string_view name;
  rhi::PipelineHandle pipeline;
  std::vector<graph::TextureHandle> inputs;  // sampled at BRUME_TEX_MODULE_FIRST + i, nearest
  bool scene_color = false;                  // samples SceneColor at BRUME_TEX_SCENE_COLOR and replaces it
  bool lights = false;                       // binds SceneLights, and ShadowMaps when the frame has them
  std::string_view output_name;
  graph::TextureFormat format = graph::TextureFormat::kRGBA32F;
};

// Adds the pass; returns its output. Errors name the pass and the blackboard entry it lacks.
[[nodiscard]] Result<graph::TextureHandle> add_graph_pass(graph::FrameGraph& graph, const render::FrameView& view,
                                                          const render::ModuleContext& ctx, const GraphPassSpec& spec,
                                                          std::shared_ptr<const TranslucentBrdfBlock> block,
                                                          rhi::SamplerHandle shadow_compare);

}  // namespace brume::translucent_brdf

// The core's light passes: `scene-light-upload` (the light buffer) and `scene-light-cull` (the tile grid).
#pragma once

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/render/light_cull.hpp"
#include "brume/render/scene_lights.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

[[nodiscard]] Result<LightCullPipeline> create_light_cull_pipeline(rhi::Device& device);
void destroy_light_cull_pipeline(rhi::Device& device, LightCullPipeline& p);

// Adds both passes (the cull reads `depth`, the scene's depth after the G-buffer) and returns
// the entry; the caller publishes it. Buffers are sized for this frame's lights, none dropped.
[[nodiscard]] SceneLights add_light_passes(graph::FrameGraph& graph, const LightBufferData& lights,
                                           const LightCullBlock& block, graph::TextureHandle depth,
                                           const LightCullPipeline& pipeline, rhi::SamplerHandle nearest);

}  // namespace brume::render

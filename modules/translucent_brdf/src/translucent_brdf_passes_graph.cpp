// One translucent-brdf pass in the frame graph: reads, output, and the bindings its GLSL and CPU kernel see.
#include "translucent_brdf_passes_graph.hpp"

#include "brume/render/blackboard_entries.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/render_error.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_lights.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/shadow_maps.hpp"

namespace brume::translucent_brdf {
namespace {

struct PassData {
  render::SceneGBuffer gbuffer;
  std::vector<graph::TextureHandle> inputs;
  graph::TextureHandle scene_color;
  graph::TextureHandle color;
  graph::BufferHandle lights, grid;
  graph::TextureHandle shadow_depth;
  graph::BufferHandle shadow_records;
  std::uint32_t framebuffer = 0;
};

}  // namespace

Result<graph::TextureHandle> add_graph_pass(graph::FrameGraph& graph, const render::FrameView& view,
                                            const render::ModuleContext& ctx, const GraphPassSpec& spec,
                                            std::shared_ptr<const TranslucentBrdfBlock> block,
                                            rhi::SamplerHandle shadow_compare) {
  const auto* gb = graph.blackboard().find<render::SceneGBuffer>();
  if (gb == nullptr)
    return make_error(render::RenderErrc::missing_input, "{} needs the core G-buffer (scene-gbuffer) on the blackboard", spec.name);
  const auto* scene_color = graph.blackboard().find<render::SceneColor>();
  if (spec.scene_color && scene_color == nullptr)
    return make_error(render::RenderErrc::missing_input, "{} composes onto SceneColor, but no stage before it wrote one", spec.name);
  const auto* lights = graph.blackboard().find<render::SceneLights>();
  if (spec.lights && lights == nullptr)
    return make_error(render::RenderErrc::missing_input, "{} lights with SceneLights (scene-lights), which the frame lacks", spec.name);
  const auto* shadows = spec.lights ? graph.blackboard().find<render::ShadowMaps>() : nullptr;

  const rhi::PipelineHandle pipeline = spec.pipeline;
  const rhi::SamplerHandle nearest = ctx.nearest_clamp;
  const render::FramebufferCache* framebuffers = &ctx.framebuffers;
  const render::CameraBlock camera = ctx.camera;
  const auto& data = graph.add_pass<PassData>(
      spec.name,
      [&](graph::PassBuilder& b, PassData& d) {
        d.gbuffer = render::read_gbuffer(b, *gb);
        for (const graph::TextureHandle h : spec.inputs) d.inputs.push_back(b.read(h, graph::TextureUsage::sampled));
        if (spec.scene_color) d.scene_color = b.read(scene_color->color, graph::TextureUsage::sampled);
        if (spec.lights) {
          d.lights = b.read(lights->lights, graph::BufferUsage::storage_read);
          d.grid = b.read(lights->grid, graph::BufferUsage::storage_read);
          if (shadows != nullptr) {
            d.shadow_depth = b.read(shadows->depth, graph::TextureUsage::sampled);
            d.shadow_records = b.read(shadows->records, graph::BufferUsage::storage_read);
          }
        }
        graph::TextureDesc out;
        out.width = view.camera.width;
        out.height = view.camera.height;
        out.format = spec.format;
        d.color = b.write(b.create_texture(spec.output_name, out), graph::TextureUsage::color_target);
        d.framebuffer = ctx.framebuffers.request({d.color});
      },
      [pipeline, nearest, shadow_compare, framebuffers, camera, block](const PassData& d, const graph::PassResources& res,
                                                                      graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        render::begin_fullscreen(cl, framebuffers->get(d.framebuffer), pipeline);
        cl.push_uniforms(BRUME_UBO_CAMERA, camera);
        cl.push_uniforms(BRUME_UBO_PASS, *block);
        render::bind_gbuffer(cl, res, d.gbuffer, nearest);
        if (d.lights.valid()) {
          cl.bind_storage_buffer(BRUME_SSBO_LIGHTS, render::buffer_of(res.buffer(d.lights)), 0, 0,
                                 rhi::StorageAccess::read_only);
          cl.bind_storage_buffer(BRUME_SSBO_LIGHT_GRID, render::buffer_of(res.buffer(d.grid)), 0, 0,
                                 rhi::StorageAccess::read_only);
        }
        if (d.shadow_depth.valid()) {
          cl.bind_texture(BRUME_TEX_SHADOW_MAPS, render::texture_of(res.texture(d.shadow_depth)), shadow_compare);
          cl.bind_storage_buffer(BRUME_SSBO_SHADOW_RECORDS, render::buffer_of(res.buffer(d.shadow_records)), 0, 0,
                                 rhi::StorageAccess::read_only);
        }
        if (d.scene_color.valid())
          cl.bind_texture(BRUME_TEX_SCENE_COLOR, render::texture_of(res.texture(d.scene_color)), nearest);
        for (std::size_t i = 0; i < d.inputs.size(); ++i)
          cl.bind_texture(static_cast<std::uint32_t>(BRUME_TEX_MODULE_FIRST + i), render::texture_of(res.texture(d.inputs[i])),
                          nearest);
        render::draw_fullscreen(cl);
      });
  if (spec.scene_color) BRUME_TRY(graph.blackboard().replace(render::SceneColor{data.color}));
  return data.color;
}

}  // namespace brume::translucent_brdf

// translucent-brdf-thickness: the translucent primitives' back faces (front faces culled) into a depth32f target.
#include "translucent_brdf_thickness_pass.hpp"

#include <vector>

#include "brume/render/gpu_scene.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/translucent_brdf/translucent_brdf_thickness_shaders.hpp"
#include "shadow_cpu_kernels.hpp"

namespace brume::translucent_brdf {
namespace {

struct ThicknessDraw {
  render::ShadowDrawBlock block;
  rhi::BufferHandle vertices, indices;
  std::uint32_t index_count = 0;
};

struct ThicknessData {
  graph::TextureHandle depth;
  std::uint32_t framebuffer = 0;
};

}  // namespace

Result<ThicknessPipeline> create_thickness_pipeline(rhi::Device& device) {
  ThicknessPipeline p;
  auto sh = device.create_shader({.name = "translucent-brdf-thickness",
                                  .vertex = {thickness_shaders::shadow_depth_vert, thickness_shaders::shadow_depth_vert_files},
                                  .cpu_raster = render::shadow_depth_stages()});
  BRUME_TRY(sh);
  p.shader = *sh;
  rhi::GraphicsPipelineDesc gp;
  gp.name = "translucent-brdf-thickness";
  gp.shader = p.shader;
  gp.vertex_layout.attributes[0] = {rhi::VertexFormat::float3, 0, 0};
  gp.vertex_layout.buffers[0] = {render::GpuScene::kVertexStride, false};
  gp.raster.cull = rhi::CullMode::front;
  gp.raster.front_face = rhi::FrontFace::ccw;
  gp.depth = {.test = true, .write = true, .compare = rhi::CompareOp::less};
  gp.color_targets = 0;
  auto pipe = device.create_graphics_pipeline(gp);
  if (!pipe) {
    (void)device.destroy(p.shader);
    return pipe.error();
  }
  p.pipeline = *pipe;
  return p;
}

void destroy_thickness_pipeline(rhi::Device& device, ThicknessPipeline& p) {
  (void)device.destroy(p.pipeline);
  (void)device.destroy(p.shader);
  p = {};
}

Result<graph::TextureHandle> add_thickness_pass(graph::FrameGraph& graph, const render::FrameView& view,
                                                render::ModuleContext& ctx, const ThicknessPipeline& p) {
  std::vector<ThicknessDraw> draws;
  const auto& meshes = ctx.scene.meshes();
  for (std::size_t i = 0; i < view.draws.size(); ++i) {
    const std::uint32_t mi = view.draws.mesh[i];
    if (mi >= meshes.size()) continue;
    for (const render::GpuPrimitive& prim : meshes[mi].primitives)
      if (prim.translucent >= 0)
        draws.push_back({render::ShadowDrawBlock{view.draws.world[i]}, prim.vertices, prim.indices, prim.index_count});
  }
  const rhi::PipelineHandle pipeline = p.pipeline;
  const render::FramebufferCache* framebuffers = &ctx.framebuffers;
  const render::ShadowFaceBlock camera{ctx.camera.view_proj};
  const auto& data = graph.add_pass<ThicknessData>(
      "translucent-brdf-thickness",
      [&](graph::PassBuilder& b, ThicknessData& d) {
        graph::TextureDesc td;
        td.width = view.camera.width;
        td.height = view.camera.height;
        td.format = graph::TextureFormat::kDepth32F;
        d.depth = b.write(b.create_texture("translucent-brdf-back-depth", td), graph::TextureUsage::depth_target);
        d.framebuffer = ctx.framebuffers.request({}, d.depth);
      },
      [pipeline, framebuffers, camera, draws = std::move(draws)](const ThicknessData& d, const graph::PassResources&,
                                                                  graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        rhi::RenderPassDesc rp;
        rp.framebuffer = framebuffers->get(d.framebuffer);
        rp.depth_op = rhi::LoadOp::clear;
        rp.clear_depth = 1.0f;
        cl.begin_render_pass(rp);
        cl.bind_pipeline(pipeline);
        cl.push_uniforms(BRUME_UBO_PASS, camera);
        for (const ThicknessDraw& dr : draws) {
          cl.push_uniforms(BRUME_UBO_DRAW, dr.block);
          cl.bind_vertex_buffer(0, dr.vertices);
          cl.bind_index_buffer(dr.indices, rhi::IndexType::uint32);
          cl.draw_indexed(dr.index_count);
        }
        cl.end_render_pass();
      });
  return data.depth;
}

}  // namespace brume::translucent_brdf

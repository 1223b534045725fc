// `scene-light-upload` writes the frame's light records; `scene-light-cull` builds the tile lists from the depth.
#include <cstring>
#include <vector>

#include "brume/render/light_shaders.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "light_passes.hpp"

namespace brume::render {
namespace {

struct UploadData {
  graph::BufferHandle lights;
};
struct CullData {
  graph::BufferHandle lights, grid;
  graph::TextureHandle depth;
};

}  // namespace

Result<LightCullPipeline> create_light_cull_pipeline(rhi::Device& device) {
  LightCullPipeline p;
  auto shader = device.create_shader({.name = "scene-light-cull",
                                      .compute = {light_shaders::light_cull_comp, light_shaders::light_cull_comp_files},
                                      .cpu_kernel = light_cull_kernel()});
  BRUME_TRY(shader);
  p.shader = *shader;
  auto pipeline = device.create_compute_pipeline({.name = "scene-light-cull", .shader = p.shader});
  if (!pipeline) {
    (void)device.destroy(p.shader);
    return pipeline.error();
  }
  p.pipeline = *pipeline;
  return p;
}

void destroy_light_cull_pipeline(rhi::Device& device, LightCullPipeline& p) {
  if (p.pipeline.valid()) (void)device.destroy(p.pipeline);
  if (p.shader.valid()) (void)device.destroy(p.shader);
  p = {};
}

SceneLights add_light_passes(graph::FrameGraph& graph, const LightBufferData& lights, const LightCullBlock& block,
                             graph::TextureHandle depth, const LightCullPipeline& pipeline, rhi::SamplerHandle nearest) {
  std::vector<std::byte> bytes(light_buffer_bytes(lights.records.size()));
  std::memcpy(bytes.data(), &lights.header, sizeof(LightBufferHeader));
  if (!lights.records.empty())
    std::memcpy(bytes.data() + sizeof(LightBufferHeader), lights.records.data(), lights.records.size() * sizeof(LightRecord));
  auto& upload = graph.add_pass<UploadData>(
      "scene-light-upload",
      [&](graph::PassBuilder& b, UploadData& d) {
        d.lights = b.write(b.create_buffer("scene-light-buffer", {.size = bytes.size()}), graph::BufferUsage::copy_dst);
      },
      [bytes](const UploadData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        cl.update_buffer(buffer_of(res.buffer(d.lights)), 0, bytes);
      });
  const graph::BufferHandle light_buffer = upload.lights;
  const std::uint64_t grid_bytes = light_grid_bytes(block.grid.x, block.grid.y, block.grid.w);
  const rhi::PipelineHandle pipe = pipeline.pipeline;
  auto& cull = graph.add_pass<CullData>(
      "scene-light-cull",
      [&](graph::PassBuilder& b, CullData& d) {
        d.lights = b.read(light_buffer, graph::BufferUsage::storage_read);
        d.depth = b.read(depth, graph::TextureUsage::sampled);
        d.grid = b.write(b.create_buffer("scene-light-grid", {.size = grid_bytes}), graph::BufferUsage::storage_write);
      },
      [pipe, block, nearest](const CullData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        cl.bind_pipeline(pipe);
        cl.push_uniforms(BRUME_UBO_PASS, block);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHTS, buffer_of(res.buffer(d.lights)), 0, 0, rhi::StorageAccess::read_only);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHT_GRID, buffer_of(res.buffer(d.grid)), 0, 0, rhi::StorageAccess::write_only);
        cl.bind_texture(BRUME_TEX_GBUFFER_DEPTH, texture_of(res.texture(d.depth)), nearest);
        cl.dispatch(block.grid.x, block.grid.y);
      });
  if (block.viewport.z == 0u) return SceneLights{light_buffer, cull.grid, cull.grid};
  const LightCullBlock surface_block = surface_light_cull_block(block);
  auto& surfaces = graph.add_pass<CullData>(
      "scene-light-cull-surfaces",
      [&](graph::PassBuilder& b, CullData& d) {
        d.lights = b.read(light_buffer, graph::BufferUsage::storage_read);
        d.depth = b.read(depth, graph::TextureUsage::sampled);
        d.grid = b.write(b.create_buffer("scene-light-grid-surfaces", {.size = grid_bytes}),
                         graph::BufferUsage::storage_write);
      },
      [pipe, surface_block, nearest](const CullData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        cl.bind_pipeline(pipe);
        cl.push_uniforms(BRUME_UBO_PASS, surface_block);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHTS, buffer_of(res.buffer(d.lights)), 0, 0, rhi::StorageAccess::read_only);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHT_GRID, buffer_of(res.buffer(d.grid)), 0, 0, rhi::StorageAccess::write_only);
        cl.bind_texture(BRUME_TEX_GBUFFER_DEPTH, texture_of(res.texture(d.depth)), nearest);
        cl.dispatch(surface_block.grid.x, surface_block.grid.y);
      });
  return SceneLights{light_buffer, cull.grid, surfaces.grid};
}

}  // namespace brume::render

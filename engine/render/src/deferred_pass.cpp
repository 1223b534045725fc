// DeferredPass: pipeline ownership and the per-frame pass (G-buffer reads, imported inputs, output, blocks).
#include "brume/render/deferred_pass.hpp"

#include <tuple>
#include <utility>

#include "brume/render/blackboard_entries.hpp"
#include "brume/render/render_module.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_lights.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/texture_upload.hpp"
#include "brume/render/render_error.hpp"

namespace brume::render {
namespace {

// Slots from BRUME_TEX_MODULE_FIRST up to the last sampled-texture slot the RHI binds.
constexpr std::size_t kMaxDeferredInputs =
    std::tuple_size_v<decltype(rhi::KernelBindings::textures)> - BRUME_TEX_MODULE_FIRST;

struct DeferredPassData {
  SceneGBuffer gbuffer;
  std::vector<graph::TextureHandle> inputs;
  graph::TextureHandle color;
  graph::TextureHandle scene_color;  // over_scene_color: the version read
  graph::BufferHandle lights, light_grid;  // SceneLights, when the frame has published it
  std::uint32_t framebuffer = 0;
};

}  // namespace

Result<DeferredPass> DeferredPass::create(rhi::Device& device, const DeferredPassDesc& desc) {
  if (desc.name.empty()) return make_error(RenderErrc::invalid_desc, "DeferredPassDesc.name: empty");
  if (desc.output_name.empty() && desc.compose != DeferredCompose::add_to_scene_color) return make_error(RenderErrc::invalid_desc, "DeferredPassDesc.output_name: empty (pass '{}')", desc.name);
  const rhi::BlendMode blend =
      desc.compose == DeferredCompose::add_to_scene_color ? rhi::BlendMode::additive : rhi::BlendMode::replace;
  auto p = create_fullscreen_pipeline(device, desc.name, desc.fragment, desc.cpu_fragment, blend);
  if (!p) return p.error().with_context(fmt::format("deferred pass '{}'", desc.name));
  DeferredPass pass;
  pass.device_ = &device;
  pass.pipeline_ = *p;
  pass.name_ = std::string(desc.name);
  pass.output_name_ = std::string(desc.output_name);
  pass.output_format_ = desc.output_format;
  pass.compose_ = desc.compose;
  return pass;
}

DeferredPass::DeferredPass(DeferredPass&& o) noexcept
    : device_(std::exchange(o.device_, nullptr)),
      pipeline_(std::exchange(o.pipeline_, {})),
      name_(std::move(o.name_)),
      output_name_(std::move(o.output_name_)),
      output_format_(o.output_format_),
      compose_(o.compose_) {}

DeferredPass& DeferredPass::operator=(DeferredPass&& o) noexcept {
  if (this != &o) {
    release();
    device_ = std::exchange(o.device_, nullptr);
    pipeline_ = std::exchange(o.pipeline_, {});
    name_ = std::move(o.name_);
    output_name_ = std::move(o.output_name_);
    output_format_ = o.output_format_;
    compose_ = o.compose_;
  }
  return *this;
}

DeferredPass::~DeferredPass() { release(); }

void DeferredPass::release() {
  if (device_ != nullptr) destroy_fullscreen_pipeline(*device_, pipeline_);
  device_ = nullptr;
}

Result<DeferredPassOutputs> DeferredPass::add_with_bytes(graph::FrameGraph& graph, const FrameView& view,
                                                         const ModuleContext& ctx,
                                                         std::span<const DeferredInput> inputs,
                                                         std::span<const std::byte> block) const {
  if (!valid()) return make_error(RenderErrc::invalid_desc, "deferred pass: add() on a pass that was never created");
  if (inputs.size() > kMaxDeferredInputs)
    return make_error(RenderErrc::invalid_desc, "deferred pass '{}': {} inputs, the texture slots after the G-buffer hold {}", name_,
                      inputs.size(), kMaxDeferredInputs);
  std::vector<graph::TextureDesc> input_descs;
  for (const DeferredInput& in : inputs) {
    const auto info = ctx.device.texture_info(in.texture);
    if (!info) return make_error(RenderErrc::missing_input, "deferred pass '{}': input '{}' is not a live texture", name_, in.name);
    auto d = graph_desc_of(*info);
    if (!d) return d.error().with_context(fmt::format("deferred pass '{}' input '{}'", name_, in.name));
    input_descs.push_back(*d);
  }
  const SceneGBuffer* gb = graph.blackboard().find<SceneGBuffer>();
  if (gb == nullptr) return make_error(RenderErrc::missing_input, "{} needs the core G-buffer (scene-gbuffer) on the blackboard", name_);

  const SceneColor* scene_color = graph.blackboard().find<SceneColor>();
  if (compose_ != DeferredCompose::new_output && scene_color == nullptr)
    return make_error(RenderErrc::missing_input, "{} composes onto SceneColor, but no stage before it wrote one", name_);
  const DeferredCompose compose = compose_;

  std::vector<rhi::SamplerHandle> samplers;
  for (const DeferredInput& in : inputs) samplers.push_back(in.sampler);
  const std::vector<std::byte> block_bytes(block.begin(), block.end());
  const rhi::PipelineHandle pipeline = pipeline_.pipeline;
  const rhi::SamplerHandle gbuffer_sampler = ctx.nearest_clamp;
  const FramebufferCache* framebuffers = &ctx.framebuffers;
  const CameraBlock camera = ctx.camera;
  // Every light of the frame, for module shaders that include lights.glsl (light_records.hpp).
  const SceneLights* scene_lights = graph.blackboard().find<SceneLights>();

  const auto& data = graph.add_pass<DeferredPassData>(
      name_,
      [&](graph::PassBuilder& b, DeferredPassData& d) {
        d.gbuffer = read_gbuffer(b, *gb);
        for (std::size_t i = 0; i < inputs.size(); ++i) {
          const graph::TextureHandle h = b.import_texture(inputs[i].name, input_descs[i], id_of(inputs[i].texture));
          d.inputs.push_back(b.read(h, graph::TextureUsage::sampled));
        }
        if (compose == DeferredCompose::add_to_scene_color) {
          // Blending reads what the earlier stages wrote.
          d.color = b.write(b.read(scene_color->color, graph::TextureUsage::color_target), graph::TextureUsage::color_target);
        } else {
          if (compose == DeferredCompose::over_scene_color)
            d.scene_color = b.read(scene_color->color, graph::TextureUsage::sampled);
          graph::TextureDesc out;
          out.width = view.camera.width;
          out.height = view.camera.height;
          out.format = output_format_;
          d.color = b.write(b.create_texture(output_name_, out), graph::TextureUsage::color_target);
        }
        if (scene_lights != nullptr) {
          d.lights = b.read(scene_lights->lights, graph::BufferUsage::storage_read);
          d.light_grid = b.read(scene_lights->grid, graph::BufferUsage::storage_read);
        }
        d.framebuffer = ctx.framebuffers.request({d.color});
      },
      [pipeline, gbuffer_sampler, framebuffers, camera, samplers, block_bytes, compose](
          const DeferredPassData& d, const graph::PassResources& res, graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        begin_fullscreen(cl, framebuffers->get(d.framebuffer), pipeline,
                         compose == DeferredCompose::add_to_scene_color ? rhi::LoadOp::load : rhi::LoadOp::dont_care);
        cl.push_uniforms(BRUME_UBO_CAMERA, camera);
        cl.push_uniforms(BRUME_UBO_PASS, std::span<const std::byte>(block_bytes));
        bind_gbuffer(cl, res, d.gbuffer, gbuffer_sampler);
        if (d.lights.valid()) {
          cl.bind_storage_buffer(BRUME_SSBO_LIGHTS, buffer_of(res.buffer(d.lights)), 0, 0, rhi::StorageAccess::read_only);
          cl.bind_storage_buffer(BRUME_SSBO_LIGHT_GRID, buffer_of(res.buffer(d.light_grid)), 0, 0,
                                 rhi::StorageAccess::read_only);
        }
        if (d.scene_color.valid())
          cl.bind_texture(BRUME_TEX_SCENE_COLOR, texture_of(res.texture(d.scene_color)), gbuffer_sampler);
        for (std::size_t i = 0; i < d.inputs.size(); ++i)
          cl.bind_texture(static_cast<std::uint32_t>(BRUME_TEX_MODULE_FIRST + i), texture_of(res.texture(d.inputs[i])),
                          samplers[i]);
        draw_fullscreen(cl);
      });
  if (compose != DeferredCompose::new_output) BRUME_TRY(graph.blackboard().replace(SceneColor{data.color}));
  return DeferredPassOutputs{data.color, data.inputs};
}

}  // namespace brume::render

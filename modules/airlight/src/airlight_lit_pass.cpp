// AirlightLitPass: pipeline ownership and the per-frame pass (G-buffer, tables, SceneColor, light buffer).
#include "airlight_lit_pass.hpp"

#include <utility>

#include "brume/airlight/airlight_params.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_lights.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/texture_upload.hpp"

namespace brume::airlight {
namespace {

struct LitPassData {
  render::SceneGBuffer gbuffer;
  std::vector<graph::TextureHandle> inputs;
  graph::TextureHandle color;
  graph::TextureHandle scene_color;  // over_scene_color: the version read
  graph::BufferHandle lights;
  std::uint32_t framebuffer = 0;
};

}  // namespace

Result<AirlightLitPass> AirlightLitPass::create(rhi::Device& device, const AirlightLitPassDesc& desc) {
  const bool add = desc.compose == render::DeferredCompose::add_to_scene_color;
  if (!add && desc.compose != render::DeferredCompose::over_scene_color)
    return make_error(AirlightErrc::invalid_desc, "AirlightLitPassDesc.compose (pass '{}'): only the SceneColor modes", desc.name);
  if (!add && desc.output_name.empty())
    return make_error(AirlightErrc::invalid_desc, "AirlightLitPassDesc.output_name: empty (pass '{}')", desc.name);
  auto p = render::create_fullscreen_pipeline(device, desc.name, desc.fragment, desc.cpu_fragment,
                                              add ? rhi::BlendMode::additive : rhi::BlendMode::replace);
  if (!p) return p.error().with_context(fmt::format("airlight pass '{}'", desc.name));
  AirlightLitPass pass;
  pass.device_ = &device;
  pass.pipeline_ = *p;
  pass.name_ = std::string(desc.name);
  pass.output_name_ = std::string(desc.output_name);
  pass.output_format_ = desc.output_format;
  pass.compose_ = desc.compose;
  return pass;
}

AirlightLitPass::AirlightLitPass(AirlightLitPass&& o) noexcept
    : device_(std::exchange(o.device_, nullptr)),
      pipeline_(std::exchange(o.pipeline_, {})),
      name_(std::move(o.name_)),
      output_name_(std::move(o.output_name_)),
      output_format_(o.output_format_),
      compose_(o.compose_) {}

AirlightLitPass& AirlightLitPass::operator=(AirlightLitPass&& o) noexcept {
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

AirlightLitPass::~AirlightLitPass() { release(); }

void AirlightLitPass::release() {
  if (device_ != nullptr) render::destroy_fullscreen_pipeline(*device_, pipeline_);
  device_ = nullptr;
}

Result<render::DeferredPassOutputs> AirlightLitPass::add(graph::FrameGraph& graph, const render::FrameView& view,
                                                         const render::ModuleContext& ctx,
                                                         std::span<const render::DeferredInput> inputs,
                                                         std::span<const std::byte> block) const {
  if (!valid()) return make_error(AirlightErrc::invalid_desc, "airlight pass: add() on a pass that was never created");
  std::vector<graph::TextureDesc> input_descs;
  for (const render::DeferredInput& in : inputs) {
    const auto info = ctx.device.texture_info(in.texture);
    if (!info) return make_error(AirlightErrc::invalid_desc, "{}: input '{}' is not a live texture", name_, in.name);
    auto d = render::graph_desc_of(*info);
    if (!d) return d.error().with_context(fmt::format("{} input '{}'", name_, in.name));
    input_descs.push_back(*d);
  }
  const auto* gb = graph.blackboard().find<render::SceneGBuffer>();
  const auto* scene_color = graph.blackboard().find<render::SceneColor>();
  const auto* lights = graph.blackboard().find<render::SceneLights>();
  if (gb == nullptr || scene_color == nullptr || lights == nullptr)
    return make_error(AirlightErrc::invalid_desc, "{} needs {} on the blackboard (written by the core before the surfaces stage)",
                      name_, gb == nullptr ? "SceneGBuffer" : scene_color == nullptr ? "SceneColor" : "SceneLights");

  std::vector<rhi::SamplerHandle> samplers;
  for (const render::DeferredInput& in : inputs) samplers.push_back(in.sampler);
  const std::vector<std::byte> block_bytes(block.begin(), block.end());
  const rhi::PipelineHandle pipeline = pipeline_.pipeline;
  const rhi::SamplerHandle gbuffer_sampler = ctx.nearest_clamp;
  const render::FramebufferCache* framebuffers = &ctx.framebuffers;
  const render::CameraBlock camera = ctx.camera;
  const bool additive = compose_ == render::DeferredCompose::add_to_scene_color;

  const auto& data = graph.add_pass<LitPassData>(
      name_,
      [&](graph::PassBuilder& b, LitPassData& d) {
        d.gbuffer = render::read_gbuffer(b, *gb);
        for (std::size_t i = 0; i < inputs.size(); ++i) {
          const graph::TextureHandle h = b.import_texture(inputs[i].name, input_descs[i], render::id_of(inputs[i].texture));
          d.inputs.push_back(b.read(h, graph::TextureUsage::sampled));
        }
        d.lights = b.read(lights->lights, graph::BufferUsage::storage_read);
        if (additive) {
          d.color = b.write(b.read(scene_color->color, graph::TextureUsage::color_target), graph::TextureUsage::color_target);
        } else {
          d.scene_color = b.read(scene_color->color, graph::TextureUsage::sampled);
          graph::TextureDesc out;
          out.width = view.camera.width;
          out.height = view.camera.height;
          out.format = output_format_;
          d.color = b.write(b.create_texture(output_name_, out), graph::TextureUsage::color_target);
        }
        d.framebuffer = ctx.framebuffers.request({d.color});
      },
      [pipeline, gbuffer_sampler, framebuffers, camera, samplers, block_bytes, additive](
          const LitPassData& d, const graph::PassResources& res, graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        render::begin_fullscreen(cl, framebuffers->get(d.framebuffer), pipeline,
                                 additive ? rhi::LoadOp::load : rhi::LoadOp::dont_care);
        cl.push_uniforms(BRUME_UBO_CAMERA, camera);
        cl.push_uniforms(BRUME_UBO_PASS, std::span<const std::byte>(block_bytes));
        render::bind_gbuffer(cl, res, d.gbuffer, gbuffer_sampler);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHTS, render::buffer_of(res.buffer(d.lights)), 0, 0,
                               rhi::StorageAccess::read_only);
        if (d.scene_color.valid())
          cl.bind_texture(BRUME_TEX_SCENE_COLOR, render::texture_of(res.texture(d.scene_color)), gbuffer_sampler);
        for (std::size_t i = 0; i < d.inputs.size(); ++i)
          cl.bind_texture(static_cast<std::uint32_t>(BRUME_TEX_MODULE_FIRST + i), render::texture_of(res.texture(d.inputs[i])),
                          samplers[i]);
        render::draw_fullscreen(cl);
      });
  BRUME_TRY(graph.blackboard().replace(render::SceneColor{data.color}));
  return render::DeferredPassOutputs{data.color, data.inputs};
}

}  // namespace brume::airlight

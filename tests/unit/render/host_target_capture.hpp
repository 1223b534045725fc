// CaptureModule: a test module that copies the frame's SceneColor (into rgba32f, which holds every
// SceneColor format exactly) and the G-buffer depth at its stage into textures of its own, so a test can hand the whole frame's pre-media colour and depth
// to host-target mode as if a host had drawn them, and read the whole frame's composed colour.
#pragma once

#include <catch2/catch.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "brume/render/blackboard_entries.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/rhi/cpu_sampling.hpp"

namespace brume::test {

class CaptureModule final : public render::RenderModule {
 public:
  // Runs in `stage`: first among the media stage's modules when added first (the colour before any
  // medium), last in the clouds stage when added last (the composed colour).
  CaptureModule(std::string name, render::Stage stage, std::uint32_t w, std::uint32_t h)
      : name_(std::move(name)), stage_(stage), w_(w), h_(h) {}

  std::string_view name() const override { return name_; }
  render::StageMask stages() const override { return render::stage_bit(stage_); }

  Status init(render::ModuleContext& ctx) override {
    device_ = &ctx.device;
    source_ = "#version 450 core\nlayout(binding = " + std::to_string(BRUME_TEX_SCENE_COLOR) +
              ") uniform sampler2D t_color;\nlayout(location = 0) out vec4 o_color;\n"
              "void main() { o_color = texelFetch(t_color, ivec2(gl_FragCoord.xy), 0); }\n";
    auto p = render::create_fullscreen_pipeline(
        ctx.device, name_, {source_, {}},
        [](const rhi::KernelBindings& b, const rhi::FragmentInput& in, rhi::FragmentOutput& out) {
          out.colors[0] = rhi::texel_fetch(b.texture(BRUME_TEX_SCENE_COLOR), static_cast<std::int32_t>(in.x),
                                           static_cast<std::int32_t>(in.y));
        });
    BRUME_TRY(p);
    pipeline_ = *p;
    nearest_ = ctx.nearest_clamp;
    auto c = ctx.device.create_texture({.name = "capture-color", .format = rhi::Format::rgba32f, .width = w_, .height = h_,
                                        .usage = rhi::TextureUsage::sampled | rhi::TextureUsage::render_target});
    BRUME_TRY(c);
    color = *c;
    auto d = ctx.device.create_texture(
        {.name = "capture-depth", .format = rhi::Format::depth32f, .width = w_, .height = h_, .usage = rhi::TextureUsage::sampled});
    BRUME_TRY(d);
    depth = *d;
    return {};
  }
  ~CaptureModule() override {
    if (device_ == nullptr) return;
    (void)device_->destroy(color);
    (void)device_->destroy(depth);
    render::destroy_fullscreen_pipeline(*device_, pipeline_);
  }

  Status add_passes(graph::FrameGraph& graph, const render::FrameView&, render::ModuleContext& mc, render::Stage stage) override {
    if (stage != stage_) return {};
    render::FramebufferCache& fbs = mc.framebuffers;
    struct Data {
      graph::TextureHandle color_in, depth_in, color_out, depth_out;
      std::uint32_t framebuffer = 0;
    };
    const render::SceneColor sc = *graph.blackboard().find<render::SceneColor>();
    const render::SceneGBuffer gb = *graph.blackboard().find<render::SceneGBuffer>();
    graph::TextureDesc cd;
    cd.width = w_;
    cd.height = h_;
    cd.format = graph::TextureFormat::kRGBA32F;
    graph::TextureDesc dd = cd;
    dd.format = graph::TextureFormat::kDepth32F;
    const std::uint64_t cid = render::id_of(color), did = render::id_of(depth);
    graph.add_pass<Data>(
        name_,
        [&](graph::PassBuilder& b, Data& d) {
          d.color_in = b.read(sc.color, graph::TextureUsage::sampled);
          d.depth_in = b.read(gb.depth, graph::TextureUsage::copy_src);
          d.color_out = b.write(b.import_texture(name_ + "-color", cd, cid), graph::TextureUsage::color_target);
          d.depth_out = b.write(b.import_texture(name_ + "-depth", dd, did), graph::TextureUsage::copy_dst);
          d.framebuffer = fbs.request({d.color_out});
        },
        [pipeline = pipeline_.pipeline, nearest = nearest_, fb = &fbs](const Data& d, const graph::PassResources& res,
                                                                       graph::ExecuteContext& ctx) {
          auto& cl = ctx.commands<rhi::CommandList>();
          cl.copy_texture(render::texture_of(res.texture(d.depth_in)), {}, render::texture_of(res.texture(d.depth_out)));
          render::begin_fullscreen(cl, fb->get(d.framebuffer), pipeline);
          cl.bind_texture(BRUME_TEX_SCENE_COLOR, render::texture_of(res.texture(d.color_in)), nearest);
          render::draw_fullscreen(cl);
        });
    return {};
  }

  rhi::TextureHandle color, depth;

 private:
  std::string name_;
  render::Stage stage_;
  std::uint32_t w_, h_;
  rhi::Device* device_ = nullptr;
  std::string source_;
  render::FullscreenPipeline pipeline_{};
  rhi::SamplerHandle nearest_{};
};

inline std::vector<std::byte> read_all(rhi::Device& device, rhi::TextureHandle t) {
  auto r = device.read_texture(t);
  INFO((r.ok() ? std::string() : r.error().message));
  REQUIRE(r.ok());
  return *r;
}

}  // namespace brume::test

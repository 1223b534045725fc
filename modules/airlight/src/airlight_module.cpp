// AirlightModule: table upload, exact-mode rebuilds on g changes, and the per-frame resolve pass.
#include "brume/airlight/airlight_module.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>

#include "brume/airlight/airlight_passes_shaders.hpp"
#include "brume/airlight/h_table.hpp"
#include "brume/airlight/j_table.hpp"
#include "brume/base/log.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"

namespace brume::airlight {
namespace {

struct AirlightBlock {
  glm::vec4 kt;
  glm::vec4 w_lo;
  glm::vec4 w_hi;
  glm::vec4 params;  // g, exact, raymarch samples, 1 = airlight only (debug view)
  glm::vec4 albedo;  // sigma_s / kappa_t per channel
};
static_assert(sizeof(AirlightBlock) == 80, "AirlightBlock must match std140 in airlight_resolve.frag");

struct ResolveData {
  render::SceneGBuffer gbuffer;
  AirlightLuts luts;
  graph::TextureHandle color;
  std::uint32_t framebuffer = 0;
};

// RGBA32F texels from a table with `channels` channels, starting at channel `first` (missing ones 0).
std::vector<float> rgba_slice(const std::vector<float>& texels, int channels, int first, std::size_t count) {
  std::vector<float> out(count * 4, 0.0f);
  for (std::size_t i = 0; i < count; ++i)
    for (int c = 0; c < 4; ++c)
      if (first + c < channels)
        out[i * 4 + static_cast<std::size_t>(c)] = texels[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(first + c)];
  return out;
}

graph::TextureDesc graph_desc_of(const rhi::TextureInfo& info) {
  graph::TextureDesc d;
  d.dimension = info.type == rhi::TextureType::tex3d ? graph::TextureDimension::k3D : graph::TextureDimension::k2D;
  d.width = info.width;
  d.height = info.height;
  d.depth = info.type == rhi::TextureType::tex3d ? info.depth_or_layers : 1;
  d.format = graph::TextureFormat::kRGBA32F;
  return d;
}

}  // namespace

std::array<float, 8> legendre_weights(double g, int order) {
  std::array<float, 8> w{};
  double gk = 1.0;
  for (int k = 0; k <= std::min(order, 7); ++k) {
    w[static_cast<std::size_t>(k)] = static_cast<float>((2 * k + 1) * gk);
    gk *= g;
  }
  return w;
}

struct AirlightModule::Gpu {
  rhi::Device* device = nullptr;
  rhi::TextureHandle h_lo, h_hi, j_lo, j_hi;        // Legendre tables
  rhi::TextureHandle hx, jx;                        // exact-mode tables (for exact_g)
  std::optional<double> exact_g;
  render::FullscreenPipeline pass;
  AirlightMethod pipeline_method = AirlightMethod::analytic;

  ~Gpu() {
    if (device == nullptr) return;
    for (auto t : {h_lo, h_hi, j_lo, j_hi, hx, jx}) (void)device->destroy(t);
    render::destroy_fullscreen_pipeline(*device, pass);
  }
};

AirlightModule::AirlightModule(const AirlightModuleDesc& desc) : desc_(desc) {}
AirlightModule::~AirlightModule() = default;

namespace {

ParallelFor parallel_for_of(jobs::JobSystem& jobs) {
  return [&jobs](std::uint32_t count, std::uint32_t grain, const std::function<void(std::uint32_t, std::uint32_t)>& fn) {
    jobs.parallel_for(count, grain, fn);
  };
}

// Creates a sampled texture and fills mip 0 (the RHI's textures start zeroed).
Result<rhi::TextureHandle> create_filled(rhi::Device& device, const rhi::TextureDesc& desc,
                                         std::span<const std::byte> data) {
  auto t = device.create_texture(desc);
  BRUME_TRY(t);
  if (Status s = device.update_texture(*t, {}, data); !s) {
    (void)device.destroy(*t);
    return s.error();
  }
  return t;
}

Result<rhi::TextureHandle> upload_2d(rhi::Device& device, std::string_view name, int w, int h, const std::vector<float>& rgba) {
  return create_filled(device, 
      {.name = name, .format = rhi::Format::rgba32f, .width = static_cast<std::uint32_t>(w),
       .height = static_cast<std::uint32_t>(h), .usage = rhi::TextureUsage::sampled},
      std::as_bytes(std::span(rgba)));
}

}  // namespace

Status AirlightModule::init(render::ModuleContext& ctx) {
  if (desc_.h_size_a < 2 || desc_.h_size_b < 2 || desc_.j_size_a < 2 || desc_.j_size_b < 2 || desc_.j_layers < 1)
    return make_error("AirlightModuleDesc: table sizes must be >= 2 (layers >= 1)");
  gpu_ = std::make_unique<Gpu>();
  gpu_->device = &ctx.device;
  const auto t0 = std::chrono::steady_clock::now();
  const ParallelFor pf = parallel_for_of(ctx.jobs);
  const HTable h = build_h_table(desc_.h_size_a, desc_.h_size_b, false, 0.0, pf);
  const JTable j = build_j_table(desc_.j_size_a, desc_.j_size_b, desc_.j_layers, false, 0.0, pf);
  last_build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BRUME_LOG_INFO("airlight: Legendre tables built in {:.2f} s (H {}x{}, J {}x{}x{})", last_build_s_, h.size_a, h.size_b,
                 j.size_a, j.size_b, j.layers);
  const std::size_t hn = static_cast<std::size_t>(h.size_a) * static_cast<std::size_t>(h.size_b);
  const std::size_t jn = hn == 0 ? 0 : static_cast<std::size_t>(j.size_a) * static_cast<std::size_t>(j.size_b) * static_cast<std::size_t>(j.layers);
  auto hl = upload_2d(ctx.device, "airlight-h-lo", h.size_a, h.size_b, rgba_slice(h.texels, h.channels, 0, hn));
  BRUME_TRY(hl);
  gpu_->h_lo = *hl;
  auto hh = upload_2d(ctx.device, "airlight-h-hi", h.size_a, h.size_b, rgba_slice(h.texels, h.channels, 4, hn));
  BRUME_TRY(hh);
  gpu_->h_hi = *hh;
  for (int half = 0; half < 2; ++half) {
    const auto data = rgba_slice(j.texels, j.channels, half * 4, jn);
    auto t = create_filled(ctx.device, 
        {.name = half == 0 ? "airlight-j-lo" : "airlight-j-hi", .type = rhi::TextureType::tex3d,
         .format = rhi::Format::rgba32f, .width = static_cast<std::uint32_t>(j.size_a),
         .height = static_cast<std::uint32_t>(j.size_b), .depth_or_layers = static_cast<std::uint32_t>(j.layers),
         .usage = rhi::TextureUsage::sampled},
        std::as_bytes(std::span(data)));
    BRUME_TRY(t);
    (half == 0 ? gpu_->j_lo : gpu_->j_hi) = *t;
  }
  BRUME_TRY(create_pipeline(ctx));
  return {};
}

void AirlightModule::set_method(AirlightMethod method, int raymarch_samples) {
  desc_.method = method;
  desc_.raymarch_samples = std::clamp(raymarch_samples, 1, 4096);
}

Status AirlightModule::create_pipeline(render::ModuleContext& ctx) {
  render::destroy_fullscreen_pipeline(ctx.device, gpu_->pass);
  const bool march = desc_.method == AirlightMethod::raymarch;
  auto p = render::create_fullscreen_pipeline(
      ctx.device, march ? "airlight-raymarch" : "airlight-resolve",
      march ? rhi::StageSource{shaders::airlight_raymarch_frag, shaders::airlight_raymarch_frag_files}
            : rhi::StageSource{shaders::airlight_resolve_frag, shaders::airlight_resolve_frag_files});
  BRUME_TRY(p);
  gpu_->pass = *p;
  gpu_->pipeline_method = desc_.method;
  return {};
}

Status AirlightModule::ensure_exact_tables(render::ModuleContext& ctx, double g) {
  if (gpu_->exact_g && *gpu_->exact_g == g) return {};
  const auto t0 = std::chrono::steady_clock::now();
  const ParallelFor pf = parallel_for_of(ctx.jobs);
  const HTable h = build_h_table(desc_.h_size_a, desc_.h_size_b, true, g, pf);
  const JTable j = build_j_table(desc_.j_size_a, desc_.j_size_b, desc_.j_layers, true, g, pf);
  last_build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BRUME_LOG_INFO("airlight: exact-HG tables for g = {} built in {:.2f} s", g, last_build_s_);
  (void)ctx.device.destroy(gpu_->hx);
  (void)ctx.device.destroy(gpu_->jx);
  const std::size_t hn = static_cast<std::size_t>(h.size_a) * static_cast<std::size_t>(h.size_b);
  auto hx = upload_2d(ctx.device, "airlight-h-exact", h.size_a, h.size_b, rgba_slice(h.texels, h.channels, 0, hn));
  BRUME_TRY(hx);
  gpu_->hx = *hx;
  const std::size_t jn = static_cast<std::size_t>(j.size_a) * static_cast<std::size_t>(j.size_b) * static_cast<std::size_t>(j.layers);
  const auto jdata = rgba_slice(j.texels, j.channels, 0, jn);
  auto jx = create_filled(ctx.device, 
      {.name = "airlight-j-exact", .type = rhi::TextureType::tex3d, .format = rhi::Format::rgba32f,
       .width = static_cast<std::uint32_t>(j.size_a), .height = static_cast<std::uint32_t>(j.size_b),
       .depth_or_layers = static_cast<std::uint32_t>(j.layers), .usage = rhi::TextureUsage::sampled},
      std::as_bytes(std::span(jdata)));
  BRUME_TRY(jx);
  gpu_->jx = *jx;
  gpu_->exact_g = g;
  return {};
}

Status AirlightModule::add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx) {
  // Clear air (no medium, or κt = 0 everywhere): the core lighting is the same result, cheaper.
  if (!view.medium.present) return {};
  const scene::ParticipatingMedium& m = view.medium.medium;
  const glm::vec3 kt = m.extinction_per_m;
  if (kt.x <= 0.0f && kt.y <= 0.0f && kt.z <= 0.0f) return {};
  BRUME_TRY(validate_medium_params({kt.x, kt.y, kt.z}, m.g, 1.0, "ParticipatingMedium"));
  const bool exact = m.phase_mode == scene::PhaseMode::exact;
  if (!exact && (m.legendre_order < 0 || m.legendre_order > BRUME_AIRLIGHT_MAX_ORDER))
    return make_error("ParticipatingMedium.legendre_order: {} is outside 0..{} (the airlight tables' order)",
                      m.legendre_order, BRUME_AIRLIGHT_MAX_ORDER);
  if (exact) BRUME_TRY(ensure_exact_tables(ctx, m.g));
  if (gpu_->pipeline_method != desc_.method) BRUME_TRY(create_pipeline(ctx));

  AirlightBlock block;
  // Grey medium (equal kt and albedo in all channels): the shader evaluates one channel for all three.
  const glm::vec3 alb = m.albedo;
  const bool grey = kt.x == kt.y && kt.y == kt.z && alb.x == alb.y && alb.y == alb.z;
  block.kt = glm::vec4(kt, grey ? 1.0f : 0.0f);
  if (exact) {
    block.w_lo = glm::vec4(1, 0, 0, 0);
    block.w_hi = glm::vec4(0);
  } else {
    const auto w = legendre_weights(m.g, m.legendre_order);
    block.w_lo = glm::vec4(w[0], w[1], w[2], w[3]);
    block.w_hi = glm::vec4(w[4], w[5], w[6], w[7]);
  }
  block.params = glm::vec4(m.g, exact ? 1.0f : 0.0f, static_cast<float>(desc_.raymarch_samples),
                           airlight_only_ ? 1.0f : 0.0f);
  // In-scattering is proportional to sigma_s = albedo kappa_t, attenuation to kappa_t (the paper: albedo 1).
  block.albedo = glm::vec4(m.albedo, 1.0f);

  const render::SceneGBuffer* gb = graph.blackboard().find<render::SceneGBuffer>();
  if (gb == nullptr) return make_error("airlight-resolve needs the core G-buffer (scene-gbuffer) on the blackboard");
  const rhi::TextureHandle th_lo = exact ? gpu_->hx : gpu_->h_lo, th_hi = exact ? gpu_->hx : gpu_->h_hi;
  const rhi::TextureHandle tj_lo = exact ? gpu_->jx : gpu_->j_lo, tj_hi = exact ? gpu_->jx : gpu_->j_hi;
  const auto import = [&](graph::PassBuilder& b, std::string_view name, rhi::TextureHandle t) {
    return b.read(b.import_texture(name, graph_desc_of(*ctx.device.texture_info(t)), render::id_of(t)));
  };
  const auto pipeline = gpu_->pass.pipeline;
  const auto nearest = ctx.nearest_clamp, linear = ctx.linear_clamp;
  const render::FramebufferCache* fbs = &ctx.framebuffers;
  const render::CameraBlock camera = ctx.camera;
  const render::PointLightsBlock lights = ctx.lights;
  const std::uint32_t w = view.camera.width, h = view.camera.height;
  auto& data = graph.add_pass<ResolveData>(
      desc_.method == AirlightMethod::raymarch ? "airlight-raymarch" : "airlight-resolve",
      [&](graph::PassBuilder& b, ResolveData& d) {
        d.gbuffer = render::read_gbuffer(b, *gb);
        d.luts = {import(b, "airlight-h-lo", th_lo), import(b, "airlight-h-hi", th_hi),
                  import(b, "airlight-j-lo", tj_lo), import(b, "airlight-j-hi", tj_hi), exact};
        graph::TextureDesc cd;
        cd.width = w;
        cd.height = h;
        cd.format = graph::TextureFormat::kRGBA16F;
        d.color = b.write(b.create_texture("airlight-scene-color", cd));
        d.framebuffer = ctx.framebuffers.request({d.color});
      },
      [pipeline, nearest, linear, fbs, camera, lights, block](const ResolveData& d, const graph::PassResources& res,
                                                               graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        render::begin_fullscreen(cl, fbs->get(d.framebuffer), pipeline);
        cl.push_uniforms(BRUME_UBO_CAMERA, camera);
        cl.push_uniforms(BRUME_UBO_LIGHTS, lights);
        cl.push_uniforms(BRUME_UBO_PASS, block);
        render::bind_gbuffer(cl, res, d.gbuffer, nearest);
        // The tables are sampled bilinearly, as the CPU float path (sample_h_table) models it.
        cl.bind_texture(BRUME_TEX_MODULE_FIRST + 0, render::texture_of(res.texture(d.luts.h_lo)), linear);
        cl.bind_texture(BRUME_TEX_MODULE_FIRST + 1, render::texture_of(res.texture(d.luts.h_hi)), linear);
        cl.bind_texture(BRUME_TEX_MODULE_FIRST + 2, render::texture_of(res.texture(d.luts.j_lo)), linear);
        cl.bind_texture(BRUME_TEX_MODULE_FIRST + 3, render::texture_of(res.texture(d.luts.j_hi)), linear);
        render::draw_fullscreen(cl);
      });
  BRUME_TRY(graph.blackboard().add(render::SceneColor{data.color}));
  BRUME_TRY(graph.blackboard().add(data.luts));
  return {};
}

}  // namespace brume::airlight

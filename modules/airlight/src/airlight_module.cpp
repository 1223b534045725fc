// AirlightModule: table upload, exact-mode rebuilds on g changes, the per-frame deferred pass and its parameters.
#include "brume/airlight/airlight_module.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <span>
#include <type_traits>

#include "airlight_resolve_kernel.hpp"
#include "brume/airlight/airlight_passes_shaders.hpp"
#include "brume/base/log.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/deferred_pass.hpp"
#include "brume/render/texture_upload.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/airlight/airlight_params.hpp"
#include "brume/airlight/inscatter_cull.hpp"

namespace brume::airlight {
namespace {

constexpr std::string_view kMethod = "airlight.method";
constexpr std::string_view kSamples = "airlight.raymarch_samples";
constexpr std::string_view kDebugView = "airlight.debug_view";
constexpr std::string_view kCutoff = "airlight.inscatter_cutoff";

Status validate_cutoff(float c) {
  if (!std::isfinite(c) || c < 0.0f || c > kMaxInscatterCutoff)
    return make_error(AirlightErrc::invalid_desc, "AirlightModuleDesc.inscatter_cutoff_w_per_m2_sr = {}: must be in [0, {}]", c,
                      kMaxInscatterCutoff);
  return {};
}

// The four textures one phase mode samples (exact mode: one H and one J texture serve both halves).
struct TableTextures {
  rhi::TextureHandle h_lo, h_hi, j_lo, j_hi;
};

// H (2-D) and J (3-D) tables as RGBA32F, four channels per texture from `first`.
Result<rhi::TextureHandle> upload_h(rhi::Device& device, std::string_view name, const HTable& h, int first) {
  return render::create_float_table(device,
                                    {.name = name,
                                     .width = static_cast<std::uint32_t>(h.size_a),
                                     .height = static_cast<std::uint32_t>(h.size_b),
                                     .channels = h.channels,
                                     .first_channel = first},
                                    h.texels);
}
Result<rhi::TextureHandle> upload_j(rhi::Device& device, std::string_view name, const JTable& j, int first) {
  return render::create_float_table(device,
                                    {.name = name,
                                     .type = rhi::TextureType::tex3d,
                                     .width = static_cast<std::uint32_t>(j.size_a),
                                     .height = static_cast<std::uint32_t>(j.size_b),
                                     .depth = static_cast<std::uint32_t>(j.layers),
                                     .channels = j.channels,
                                     .first_channel = first},
                                    j.texels);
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
  TableTextures legendre;
  rhi::TextureHandle h_exact, j_exact;  // for exact_g
  std::optional<double> exact_g;
  // What the null device's CPU twin evaluates: the arrays behind the textures above.
  std::shared_ptr<AirlightKernelTables> cpu_tables = std::make_shared<AirlightKernelTables>();
  render::DeferredPass surface_pass;  // airlight-surface (surfaces stage)
  render::DeferredPass pass;          // airlight-resolve or airlight-raymarch (media stage)
  AirlightMethod pass_method = AirlightMethod::analytic;

  ~Gpu() {
    if (device == nullptr) return;
    for (auto t : {legendre.h_lo, legendre.h_hi, legendre.j_lo, legendre.j_hi, h_exact, j_exact})
      (void)device->destroy(t);
  }
};

AirlightModule::AirlightModule(const AirlightModuleDesc& desc) : desc_(desc) {}
AirlightModule::~AirlightModule() = default;

Status AirlightModule::init(render::ModuleContext& ctx) {
  if (desc_.h_size_a < 2 || desc_.h_size_b < 2 || desc_.j_size_a < 2 || desc_.j_size_b < 2 || desc_.j_layers < 1)
    return make_error(AirlightErrc::invalid_desc, "AirlightModuleDesc: table sizes must be >= 2 (layers >= 1), got H {}x{}, J {}x{}x{}",
                      desc_.h_size_a, desc_.h_size_b, desc_.j_size_a, desc_.j_size_b, desc_.j_layers);
  if (desc_.raymarch_samples < kMinRaymarchSamples || desc_.raymarch_samples > kMaxRaymarchSamples)
    return make_error(AirlightErrc::invalid_desc, "AirlightModuleDesc.raymarch_samples: {} is outside [{}, {}]", desc_.raymarch_samples,
                      kMinRaymarchSamples, kMaxRaymarchSamples);
  BRUME_TRY(validate_cutoff(desc_.inscatter_cutoff_w_per_m2_sr));
  gpu_ = std::make_unique<Gpu>();
  gpu_->device = &ctx.device;
  const auto t0 = std::chrono::steady_clock::now();
  auto tables = std::make_shared<AirlightTables>();
  const jobs::ParallelFor pf(ctx.jobs);
  tables->h_legendre = build_h_table(desc_.h_size_a, desc_.h_size_b, false, 0.0, pf);
  tables->j_legendre = build_j_table(desc_.j_size_a, desc_.j_size_b, desc_.j_layers, false, 0.0, pf);
  last_build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const HTable& h = tables->h_legendre;
  const JTable& j = tables->j_legendre;
  BRUME_LOG_INFO("airlight: Legendre tables built in {:.2f} s (H {}x{}, J {}x{}x{})", last_build_s_, h.size_a,
                 h.size_b, j.size_a, j.size_b, j.layers);
  TableTextures& t = gpu_->legendre;
  auto h_lo = upload_h(ctx.device, "airlight-h-lo", h, 0);
  BRUME_TRY(h_lo);
  t.h_lo = *h_lo;
  auto h_hi = upload_h(ctx.device, "airlight-h-hi", h, 4);
  BRUME_TRY(h_hi);
  t.h_hi = *h_hi;
  auto j_lo = upload_j(ctx.device, "airlight-j-lo", j, 0);
  BRUME_TRY(j_lo);
  t.j_lo = *j_lo;
  auto j_hi = upload_j(ctx.device, "airlight-j-hi", j, 4);
  BRUME_TRY(j_hi);
  t.j_hi = *j_hi;
  gpu_->cpu_tables->legendre = std::move(tables);
  return create_pass(ctx);
}

void AirlightModule::set_method(AirlightMethod method, int raymarch_samples) {
  desc_.method = method;
  desc_.raymarch_samples = std::clamp(raymarch_samples, kMinRaymarchSamples, kMaxRaymarchSamples);
}

Status AirlightModule::create_pass(render::ModuleContext& ctx) {
  const bool march = desc_.method == AirlightMethod::raymarch;
  render::DeferredPassDesc d;
  d.name = march ? "airlight-raymarch" : "airlight-resolve";
  d.fragment = march ? rhi::StageSource{shaders::airlight_raymarch_frag, shaders::airlight_raymarch_frag_files}
                     : rhi::StageSource{shaders::airlight_resolve_frag, shaders::airlight_resolve_frag_files};
  // The ray march is the GL reference of the analytic pass; on the null device it is recorded only.
  if (!march) d.cpu_fragment = airlight_resolve_kernel(gpu_->cpu_tables);
  d.compose = render::DeferredCompose::over_scene_color;
  d.output_name = "airlight-scene-color";
  // rgba32f: the last store of the composed pixel rounds no further than the single pass did.
  d.output_format = graph::TextureFormat::kRGBA32F;
  auto pass = render::DeferredPass::create(ctx.device, d);
  BRUME_TRY(pass);
  if (!gpu_->surface_pass.valid()) {
    render::DeferredPassDesc sd;
    sd.name = "airlight-surface";
    sd.fragment = rhi::StageSource{shaders::airlight_surface_frag, shaders::airlight_surface_frag_files};
    sd.cpu_fragment = airlight_surface_kernel(gpu_->cpu_tables);
    sd.compose = render::DeferredCompose::add_to_scene_color;
    auto surface = render::DeferredPass::create(ctx.device, sd);
    BRUME_TRY(surface);
    gpu_->surface_pass = std::move(*surface);
  }
  gpu_->pass = std::move(*pass);
  gpu_->pass_method = desc_.method;
  return {};
}

Status AirlightModule::ensure_exact_tables(render::ModuleContext& ctx, double g) {
  if (gpu_->exact_g && *gpu_->exact_g == g) return {};
  const auto t0 = std::chrono::steady_clock::now();
  auto tables = std::make_shared<AirlightTables>();
  const jobs::ParallelFor pf(ctx.jobs);
  tables->h_exact = build_h_table(desc_.h_size_a, desc_.h_size_b, true, g, pf);
  tables->j_exact = build_j_table(desc_.j_size_a, desc_.j_size_b, desc_.j_layers, true, g, pf);
  last_build_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BRUME_LOG_INFO("airlight: exact-HG tables for g = {} built in {:.2f} s", g, last_build_s_);
  auto h_exact = upload_h(ctx.device, "airlight-h-exact", tables->h_exact, 0);
  BRUME_TRY(h_exact);
  auto j_exact = upload_j(ctx.device, "airlight-j-exact", tables->j_exact, 0);
  if (!j_exact) {
    (void)ctx.device.destroy(*h_exact);
    return j_exact.error();
  }
  (void)ctx.device.destroy(gpu_->h_exact);
  (void)ctx.device.destroy(gpu_->j_exact);
  gpu_->h_exact = *h_exact;
  gpu_->j_exact = *j_exact;
  gpu_->cpu_tables->exact = std::move(tables);
  gpu_->exact_g = g;
  return {};
}

Status AirlightModule::add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                                  render::Stage stage) {
  if (stage != render::Stage::surfaces && stage != render::Stage::media) return {};
  // Clear air (no medium, or κt = 0 everywhere): the core lighting alone is the same result.
  if (!view.medium.present) return {};
  const scene::ParticipatingMedium& m = view.medium.medium;
  BRUME_TRY(scene::validate(m));
  const glm::vec3 kt = m.extinction_per_m;
  if (kt.x <= 0.0f && kt.y <= 0.0f && kt.z <= 0.0f) return {};
  const bool exact = m.phase_mode == scene::PhaseMode::exact;
  // A valid component may ask for more terms than the tables hold.
  if (!exact && m.legendre_order > BRUME_AIRLIGHT_MAX_ORDER)
    return make_error(AirlightErrc::bad_order, "ParticipatingMedium.legendre_order = {}: the airlight tables hold orders 0..{}",
                      m.legendre_order, BRUME_AIRLIGHT_MAX_ORDER);
  if (exact) BRUME_TRY(ensure_exact_tables(ctx, m.g));
  if (gpu_->pass_method != desc_.method) BRUME_TRY(create_pass(ctx));

  AirlightPassBlock block;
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
  const float cutoff = desc_.inscatter_cutoff_w_per_m2_sr;
  block.cull = glm::vec4(cutoff > 0.0f ? inscatter_cull_scale(m.g, cutoff) : -1.0f, 0.0f, 0.0f, 0.0f);

  const TableTextures t = exact ? TableTextures{gpu_->h_exact, gpu_->h_exact, gpu_->j_exact, gpu_->j_exact}
                                : gpu_->legendre;
  // The tables are sampled bilinearly, as the CPU float path (sample_h_table) models it.
  const render::DeferredInput inputs[] = {{"airlight-h-lo", t.h_lo, ctx.linear_clamp},
                                          {"airlight-h-hi", t.h_hi, ctx.linear_clamp},
                                          {"airlight-j-lo", t.j_lo, ctx.linear_clamp},
                                          {"airlight-j-hi", t.j_hi, ctx.linear_clamp}};
  if (stage == render::Stage::surfaces) {
    // albedo Lp,a onto the core's SceneColor (which already holds Lp,d, attenuated light to surface).
    auto out = gpu_->surface_pass.add(graph, view, ctx, inputs, block);
    BRUME_TRY(out);
    return {};
  }
  // T SceneColor + albedo La; the pass republishes SceneColor. albedo.w = 0: shadowed point lights'
  // in-scatter is another module's (AirlightShadowedLightsExcluded).
  if (graph.blackboard().find<AirlightShadowedLightsExcluded>() != nullptr) block.albedo.w = 0.0f;
  auto out = gpu_->pass.add(graph, view, ctx, inputs, block);
  BRUME_TRY(out);
  BRUME_TRY(graph.blackboard().add(AirlightLuts{out->inputs[0], out->inputs[1], out->inputs[2], out->inputs[3], exact}));
  return {};
}

std::vector<render::ParameterInfo> AirlightModule::parameter_infos() const {
  using Kind = render::ParameterInfo::Kind;
  return {
      {std::string(kMethod), Kind::choice, 0, 0, {"analytic", "raymarch"},
       "analytic: Hong et al.'s tables; raymarch: the midpoint-rule reference with exact HG"},
      {std::string(kSamples), Kind::integer, kMinRaymarchSamples, kMaxRaymarchSamples, {},
       "samples per view ray of the raymarch method"},
      {std::string(kDebugView), Kind::choice, 0, 0, {"full", "airlight-only"},
       "airlight-only: La alone, without the surfaces seen through the fog"},
      {std::string(kCutoff), Kind::number, 0.0, kMaxInscatterCutoff, {},
       "W/(m^2 sr): a point light is left out of a view ray's in-scatter where it adds less (bound); 0 = every light"},
  };
}

std::string AirlightModule::parameter_value(std::string_view name) const {
  if (name == kMethod) return desc_.method == AirlightMethod::raymarch ? "raymarch" : "analytic";
  if (name == kSamples) return std::to_string(desc_.raymarch_samples);
  if (name == kDebugView) return airlight_only_ ? "airlight-only" : "full";
  if (name == kCutoff) return fmt::format("{}", desc_.inscatter_cutoff_w_per_m2_sr);
  return {};
}

Status AirlightModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr)
    return make_error(AirlightErrc::unknown_parameter, "{}: no such airlight parameter (known: {}, {}, {}, {})", name, kMethod,
                      kSamples, kDebugView, kCutoff);
  if (name == kMethod) {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    desc_.method = *i == 1 ? AirlightMethod::raymarch : AirlightMethod::analytic;
  } else if (name == kSamples) {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    desc_.raymarch_samples = *n;
  } else if (name == kCutoff) {
    auto c = render::parse_number_parameter(*info, value);
    BRUME_TRY(c);
    desc_.inscatter_cutoff_w_per_m2_sr = static_cast<float>(*c);
  } else {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    airlight_only_ = *i == 1;
  }
  return {};
}

}  // namespace brume::airlight

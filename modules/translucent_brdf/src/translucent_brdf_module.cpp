// TranslucentBrdfModule: pipelines, the per-frame block (materials, ownership boxes, weights), the four passes, parameters.
#include "brume/translucent_brdf/translucent_brdf_module.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/shadow_maps.hpp"
#include "brume/translucent_brdf/cube_light_box.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"
#include "brume/translucent_brdf/translucent_brdf_passes.hpp"
#include "brume/translucent_brdf/translucent_brdf_passes_shaders.hpp"
#include "brume/scene/translucent_presets.hpp"
#include "translucent_brdf_kernels.hpp"
#include "translucent_brdf_passes_graph.hpp"
#include "translucent_brdf_thickness_pass.hpp"

namespace brume::translucent_brdf {
namespace {

constexpr std::string_view kSamples = "translucent-brdf.samples";
constexpr std::string_view kLambda1 = "translucent-brdf.lambda1";
constexpr std::string_view kLambda2 = "translucent-brdf.lambda2";
constexpr std::string_view kLambda3 = "translucent-brdf.lambda3";
constexpr std::string_view kLambdaS = "translucent-brdf.lambda_s";
constexpr std::string_view kLambdaM = "translucent-brdf.lambda_m";
constexpr std::string_view kView = "translucent-brdf.debug_view";
constexpr std::string_view kGather = "translucent-brdf.gather";
constexpr std::string_view kNaiveRadius = "translucent-brdf.naive_radius_px";
constexpr std::string_view kPreset = "translucent-brdf.preset";
constexpr std::string_view kCubeLightBox = "translucent-brdf.cube-light-box";
constexpr std::string_view kScenePreset = "scene";

constexpr std::array<std::string_view, 7> kViewNames{"full",       "phong", "single",   "multiple",
                                                    "irradiance", "lcr",   "thickness"};
constexpr std::array<std::string_view, 2> kGatherNames{"importance", "naive"};
// The lambda weights' range on the panel: 0 switches a term off, 4 quadruples it.
constexpr double kMaxLambda = 4.0;

struct PassSource {
  std::string_view name;
  rhi::StageSource fragment;
  rhi::CpuFragmentKernel kernel;
};

}  // namespace

struct TranslucentBrdfModule::Gpu {
  rhi::Device* device = nullptr;
  render::FullscreenPipeline irradiance, single, multiple, transmission, compose;
  ThicknessPipeline thickness;
  rhi::SamplerHandle shadow_compare;

  ~Gpu() {
    if (device == nullptr) return;
    for (render::FullscreenPipeline* p : {&irradiance, &single, &multiple, &transmission, &compose})
      render::destroy_fullscreen_pipeline(*device, *p);
    destroy_thickness_pipeline(*device, thickness);
    (void)device->destroy(shadow_compare);
  }
};

TranslucentBrdfModule::TranslucentBrdfModule(const TranslucentBrdfSettings& settings) : settings_(settings) {}
TranslucentBrdfModule::~TranslucentBrdfModule() = default;

Status TranslucentBrdfModule::init(render::ModuleContext& ctx) {
  BRUME_TRY(set_settings(settings_));
  auto gpu = std::make_unique<Gpu>();
  gpu->device = &ctx.device;
  const PassSource sources[] = {
      {"translucent-brdf-irradiance",
       {shaders::translucent_brdf_irradiance_frag, shaders::translucent_brdf_irradiance_frag_files},
       irradiance_kernel()},
      {"translucent-brdf-single", {shaders::translucent_brdf_single_frag, shaders::translucent_brdf_single_frag_files},
       single_kernel()},
      {"translucent-brdf-multiple",
       {shaders::translucent_brdf_multiple_frag, shaders::translucent_brdf_multiple_frag_files}, multiple_kernel()},
      {"translucent-brdf-transmission",
       {shaders::translucent_brdf_transmission_frag, shaders::translucent_brdf_transmission_frag_files},
       transmission_kernel()},
      {"translucent-brdf-compose", {shaders::translucent_brdf_compose_frag, shaders::translucent_brdf_compose_frag_files},
       compose_kernel()},
  };
  render::FullscreenPipeline* targets[] = {&gpu->irradiance, &gpu->single, &gpu->multiple, &gpu->transmission,
                                           &gpu->compose};
  for (std::size_t i = 0; i < 5; ++i) {
    auto p = render::create_fullscreen_pipeline(ctx.device, sources[i].name, sources[i].fragment, sources[i].kernel);
    if (!p) return p.error().with_context(fmt::format("translucent-brdf pass '{}'", sources[i].name));
    *targets[i] = *p;
  }
  auto thickness = create_thickness_pipeline(ctx.device);
  if (!thickness) return thickness.error().with_context("translucent-brdf pass 'translucent-brdf-thickness'");
  gpu->thickness = *thickness;
  // The core's shadow lookup (shadow_common.glsl) wants the maps with a comparison sampler.
  auto compare = ctx.device.create_sampler(
      {.name = "translucent-brdf-shadow-compare", .compare = true, .compare_op = rhi::CompareOp::less_equal});
  BRUME_TRY(compare);
  gpu->shadow_compare = *compare;
  gpu_ = std::move(gpu);
  return {};
}

Status TranslucentBrdfModule::extract(const ecs::Registry& registry, const render::FrameView& view) {
  (void)view;
  lpv_volumes_.clear();
  registry.view<const scene::LpvVolume>().each(
      [&](ecs::Entity, const scene::LpvVolume& v) { lpv_volumes_.push_back(v); });
  if (lpv_volumes_.size() > BRUME_TBRDF_MAX_LPV_VOLUMES)
    return make_error(TranslucentBrdfErrc::bad_material,
                      "translucent-brdf: {} LpvVolume boxes, the ownership test holds {} (pixels inside one are SSLPV's)",
                      lpv_volumes_.size(), BRUME_TBRDF_MAX_LPV_VOLUMES);
  return {};
}

Status TranslucentBrdfModule::add_passes(graph::FrameGraph& graph, const render::FrameView& view,
                                         render::ModuleContext& ctx, render::Stage stage) {
  if (stage != render::Stage::surfaces || gpu_ == nullptr) return {};
  const auto& materials = ctx.scene.translucent_materials();
  if (materials.empty()) return {};
  // No pass unless a draw of this frame has a translucent primitive.
  const auto& meshes = ctx.scene.meshes();
  const bool drawn = std::any_of(view.draws.mesh.begin(), view.draws.mesh.end(), [&](std::uint32_t mesh) {
    return mesh < meshes.size() && std::any_of(meshes[mesh].primitives.begin(), meshes[mesh].primitives.end(),
                                               [](const render::GpuPrimitive& p) { return p.translucent >= 0; });
  });
  if (!drawn) return {};
  if (materials.size() > BRUME_TBRDF_MAX_MATERIALS)
    return make_error(TranslucentBrdfErrc::bad_material, "translucent-brdf: the scene has {} translucent materials, the passes hold {}",
                      materials.size(), BRUME_TBRDF_MAX_MATERIALS);

  auto block = std::make_shared<TranslucentBrdfBlock>();
  std::optional<scene::TranslucentMaterial> preset;
  if (!settings_.preset.empty()) {
    auto p = scene::find_translucent_preset(settings_.preset);
    BRUME_TRY(p);
    preset = *p;
  }
  for (std::size_t i = 0; i < materials.size(); ++i) {
    scene::TranslucentMaterial m = materials[i].params;
    if (preset) {
      m.sigma_a_per_m = preset->sigma_a_per_m;
      m.sigma_s_reduced_per_m = preset->sigma_s_reduced_per_m;
      m.ior = preset->ior;
      m.g = preset->g;
    }
    BRUME_TRY(set_block_material(*block, static_cast<int>(i), m, settings_.samples));
  }
  const bool shadows = graph.blackboard().find<render::ShadowMaps>() != nullptr;
  block->info = glm::ivec4(static_cast<int>(materials.size()), settings_.samples, static_cast<int>(settings_.view),
                           static_cast<int>(settings_.gather));
  block->flags = glm::ivec4(static_cast<int>(lpv_volumes_.size()), shadows ? 1 : 0, view.sky.present ? 1 : 0,
                            settings_.naive_radius_px);
  const BrdfSssWeights& w = settings_.weights;
  block->lambda = glm::vec4(static_cast<float>(w.lambda1), static_cast<float>(w.lambda2), static_cast<float>(w.lambda3), 0.0f);
  block->lambda_sm = glm::vec4(static_cast<float>(w.lambda_s), static_cast<float>(w.lambda_m), 0.0f, 0.0f);
  block->sky_zenith = glm::vec4(view.sky.zenith_radiance_w_per_m2_sr, 0.0f);
  block->sky_horizon = glm::vec4(view.sky.horizon_radiance_w_per_m2_sr, 0.0f);
  if (view.sky.present && settings_.cube_light_box) {
    block->box.x = 1;
    const auto faces = cube_box_sky_radiance(glm::dvec3(view.sky.zenith_radiance_w_per_m2_sr),
                                             glm::dvec3(view.sky.horizon_radiance_w_per_m2_sr));
    for (std::size_t f = 0; f < faces.size(); ++f) block->box_radiance[f] = glm::vec4(glm::vec3(faces[f]), 0.0f);
  }
  for (std::size_t i = 0; i < lpv_volumes_.size(); ++i) {
    block->lpv_min[i] = glm::vec4(lpv_volumes_[i].bounds_min_m, 0.0f);
    block->lpv_max[i] = glm::vec4(lpv_volumes_[i].bounds_max_m, 0.0f);
  }
  const std::shared_ptr<const TranslucentBrdfBlock> shared = block;
  const rhi::SamplerHandle compare = gpu_->shadow_compare;

  auto irradiance = add_graph_pass(graph, view, ctx,
                                   {.name = "translucent-brdf-irradiance", .pipeline = gpu_->irradiance.pipeline,
                                    .inputs = {}, .lights = true, .output_name = "translucent-brdf-irradiance"},
                                   shared, compare);
  BRUME_TRY(irradiance);
  auto single = add_graph_pass(graph, view, ctx,
                               {.name = "translucent-brdf-single", .pipeline = gpu_->single.pipeline, .inputs = {}, .lights = true,
                                .output_name = "translucent-brdf-lss"},
                               shared, compare);
  BRUME_TRY(single);
  auto multiple = add_graph_pass(graph, view, ctx,
                                 {.name = "translucent-brdf-multiple", .pipeline = gpu_->multiple.pipeline,
                                  .inputs = {*irradiance}, .output_name = "translucent-brdf-lsm"},
                                 shared, compare);
  BRUME_TRY(multiple);
  // Lcr's passes only when the frame uses it; compose then binds the irradiance in Lcr's slot, unread.
  graph::TextureHandle lcr = *irradiance;
  const bool wants_lcr = w.lambda3 > 0.0 || settings_.view == DebugView::transmission ||
                         settings_.view == DebugView::thickness;
  if (wants_lcr) {
    auto back = add_thickness_pass(graph, view, ctx, gpu_->thickness);
    BRUME_TRY(back);
    auto transmission = add_graph_pass(graph, view, ctx,
                                       {.name = "translucent-brdf-transmission", .pipeline = gpu_->transmission.pipeline,
                                        .inputs = {*back}, .lights = true, .output_name = "translucent-brdf-lcr"},
                                       shared, compare);
    BRUME_TRY(transmission);
    lcr = *transmission;
  }
  auto composed = add_graph_pass(graph, view, ctx,
                                 {.name = "translucent-brdf-compose", .pipeline = gpu_->compose.pipeline,
                                  .inputs = {*irradiance, *single, *multiple, lcr}, .scene_color = true,
                                  .output_name = "translucent-brdf-scene-color"},
                                 shared, compare);
  BRUME_TRY(composed);
  return {};
}

Status TranslucentBrdfModule::set_settings(const TranslucentBrdfSettings& s) {
  if (s.samples < 1 || s.samples > BRUME_TBRDF_MAX_SAMPLES)
    return make_error(TranslucentBrdfErrc::bad_sample, "{}: {} is outside [1, {}]", kSamples, s.samples, BRUME_TBRDF_MAX_SAMPLES);
  if (s.naive_radius_px < 1 || s.naive_radius_px > BRUME_TBRDF_MAX_NAIVE_RADIUS_PX)
    return make_error(TranslucentBrdfErrc::bad_sample, "{}: {} is outside [1, {}]", kNaiveRadius, s.naive_radius_px,
                      BRUME_TBRDF_MAX_NAIVE_RADIUS_PX);
  BRUME_TRY(validate(s.weights));
  if (!s.preset.empty()) BRUME_TRY(scene::find_translucent_preset(s.preset));
  settings_ = s;
  return {};
}

std::vector<render::ParameterInfo> TranslucentBrdfModule::parameter_infos() const {
  using Kind = render::ParameterInfo::Kind;
  std::vector<std::string> views(kViewNames.begin(), kViewNames.end());
  std::vector<std::string> gathers(kGatherNames.begin(), kGatherNames.end());
  std::vector<std::string> presets{std::string(kScenePreset)};
  for (const scene::TranslucentPresetRow& row : scene::translucent_preset_rows()) presets.emplace_back(row.name);
  return {
      {std::string(kSamples), Kind::integer, 1, BRUME_TBRDF_MAX_SAMPLES, {},
       "dipole gather samples per colour channel (importance gather; also Lss's neighbourhood)"},
      {std::string(kLambda1), Kind::number, 0, kMaxLambda, {}, "Eq. 4 weight of the Phong terms (the core's lighting)"},
      {std::string(kLambda2), Kind::number, 0, kMaxLambda, {}, "Eq. 4 weight of the subsurface terms"},
      {std::string(kLambda3), Kind::number, 0, kMaxLambda, {},
       "Eq. 4 weight of the compensational transmission Lcr (light from behind through the thickness); 0 drops its passes"},
      {std::string(kLambdaS), Kind::number, 0, kMaxLambda, {}, "weight of single scattering Lss within the subsurface term"},
      {std::string(kLambdaM), Kind::number, 0, kMaxLambda, {}, "weight of multiple scattering Lsm within the subsurface term"},
      {std::string(kView), Kind::choice, 0, 0, views,
       "full: Eq. 4; or one term alone on the module's pixels (lcr: Lcr; thickness: d, white at 1 cm)"},
      {std::string(kGather), Kind::choice, 0, 0, gathers,
       "importance: samples drawn by Rd(r); naive: every pixel of a square neighbourhood (reference, slow)"},
      {std::string(kNaiveRadius), Kind::integer, 1, BRUME_TBRDF_MAX_NAIVE_RADIUS_PX, {},
       "half-width (pixels) of the naive gather's square"},
      {std::string(kCubeLightBox), Kind::boolean, 0, 0, {},
       "the sky as the paper's cube light box (six area lights, each face's mean radiance) in the irradiance; off: the sky's closed form"},
      {std::string(kPreset), Kind::choice, 0, 0, presets,
       "scene: each material's own coefficients; else a measured material for every translucent surface"},
  };
}

std::string TranslucentBrdfModule::parameter_value(std::string_view name) const {
  const BrdfSssWeights& w = settings_.weights;
  if (name == kSamples) return std::to_string(settings_.samples);
  if (name == kLambda1) return render::format_number_parameter(w.lambda1);
  if (name == kLambda2) return render::format_number_parameter(w.lambda2);
  if (name == kLambda3) return render::format_number_parameter(w.lambda3);
  if (name == kLambdaS) return render::format_number_parameter(w.lambda_s);
  if (name == kLambdaM) return render::format_number_parameter(w.lambda_m);
  if (name == kView) return std::string(kViewNames[static_cast<std::size_t>(settings_.view)]);
  if (name == kGather) return std::string(kGatherNames[static_cast<std::size_t>(settings_.gather)]);
  if (name == kNaiveRadius) return std::to_string(settings_.naive_radius_px);
  if (name == kCubeLightBox) return render::format_boolean_parameter(settings_.cube_light_box);
  if (name == kPreset) {
    if (settings_.preset.empty()) return std::string(kScenePreset);
    auto row = scene::find_translucent_preset_row(settings_.preset);
    return row ? std::string(row->name) : settings_.preset;
  }
  return {};
}

Status TranslucentBrdfModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr)
    return make_error(TranslucentBrdfErrc::bad_term_input, "{}: no such translucent-brdf parameter", name);
  TranslucentBrdfSettings s = settings_;
  if (name == kSamples || name == kNaiveRadius) {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    (name == kSamples ? s.samples : s.naive_radius_px) = *n;
  } else if (name == kCubeLightBox) {
    auto b = render::parse_boolean_parameter(*info, value);
    BRUME_TRY(b);
    s.cube_light_box = *b;
  } else if (name == kView || name == kGather || name == kPreset) {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    if (name == kView) s.view = static_cast<DebugView>(*i);
    else if (name == kGather) s.gather = static_cast<GatherMode>(*i);
    else s.preset = *i == 0 ? std::string() : info->choices[static_cast<std::size_t>(*i)];
  } else {
    auto x = render::parse_number_parameter(*info, value);
    BRUME_TRY(x);
    if (name == kLambda1) s.weights.lambda1 = *x;
    else if (name == kLambda2) s.weights.lambda2 = *x;
    else if (name == kLambda3) s.weights.lambda3 = *x;
    else if (name == kLambdaS) s.weights.lambda_s = *x;
    else s.weights.lambda_m = *x;
  }
  return set_settings(s);
}

}  // namespace brume::translucent_brdf

// LightVolumesModule: the exact-HG table for g, one light-volume draw per shadow face into the in-scatter target, the compose.
#include "brume/light_volumes/light_volumes_module.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <tuple>
#include <memory>
#include <optional>
#include <span>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <string>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/airlight/h_table.hpp"
#include "brume/base/log.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/light_volumes/light_volume_draw.hpp"
#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/light_volumes_shaders.hpp"
#include "brume/light_volumes/shadow_face.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/shadow_maps.hpp"
#include "brume/render/texture_upload.hpp"
#include "brume/scene/participating_medium.hpp"
#include "light_volumes_kernels.hpp"

namespace brume::light_volumes {
namespace {

constexpr std::string_view kEnabled = "light-volumes.enabled";
constexpr std::string_view kMeshStep = "light-volumes.mesh_step";
constexpr std::string_view kMethod = "light-volumes.method";
constexpr std::string_view kMarchSamples = "light-volumes.march_samples";
constexpr std::string_view kDebug = "light-volumes.debug";
const std::vector<std::string> kDebugNames = {"none", "wireframe"};
// light-volumes.method.<type><i>: "default" (slot kMethodDefault), then kMethodNames' order.
const std::vector<std::string> kOverrideNames = {"default", "light_volumes", "raymarch", "analytic"};
constexpr const char* kOverrideTypes[] = {"point", "spot", "directional"};

std::string override_name(int type, int i) { return fmt::format("{}.{}{}", kMethod, kOverrideTypes[type], i); }

// The override slot a parameter name refers to, or nullptr.
template <class Desc>
auto* override_slot(Desc& d, std::string_view name) {
  for (int type = 0; type < 3; ++type) {
    auto& slots = type == 0 ? d.point_method : type == 1 ? d.spot_method : d.directional_method;
    for (int i = 0; i < kMethodOverrides; ++i)
      if (name == override_name(type, i)) return &slots[static_cast<std::size_t>(i)];
  }
  return static_cast<decltype(&d.point_method[0])>(nullptr);
}
const std::vector<std::string> kMethodNames = {"light_volumes", "raymarch", "analytic"};

// The farthest the ray from `eye` can go and still be inside the face's frustum: the frustum is
// convex, so its farthest point from the eye is one of its eight corners.
float face_reach(const glm::mat4& inv_view_proj, glm::vec3 eye) {
  float reach = 0.0f;
  for (int k = 0; k < 8; ++k) {
    const glm::vec4 w = inv_view_proj * glm::vec4(k & 1 ? 1.0f : -1.0f, k & 2 ? 1.0f : -1.0f, k & 4 ? 1.0f : -1.0f, 1.0f);
    reach = std::max(reach, glm::length(glm::vec3(w) / w.w - eye));
  }
  return reach;
}

// Whether the face's mesh, as build_light_volume_mesh winds it before its orientation check, has
// negative signed volume (so every triangle must be flipped): decided on the unoccluded 2x2 face,
// whose orientation every face of the same matrix shares (the window -> world map keeps its
// handedness over the frustum).
bool face_needs_flip(const glm::mat4& view_proj, bool orthographic, glm::vec3 light) {
  const float depth[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  auto face = make_shadow_face(view_proj, 2, depth, orthographic, glm::dvec3(light), "light-volumes face");
  if (!face) return false;
  ShadowFace f = *face;
  // build_light_volume_mesh orients the mesh itself; compare its first surface triangle with the unflipped order.
  const LightVolumeMesh m = build_light_volume_mesh(f);
  return m.triangles.front()[1] != 1;
}

// The method light `light` of shadow type `type` (BRUME_SHADOW_*) gets: its override, else the frame's.
LightVolumesMethod method_of(const LightVolumesModuleDesc& d, int type, std::size_t light) {
  const std::array<int, kMethodOverrides>& slots = type == BRUME_SHADOW_POINT  ? d.point_method
                                                   : type == BRUME_SHADOW_SPOT ? d.spot_method
                                                                               : d.directional_method;
  if (light < slots.size() && slots[light] != kMethodDefault) return static_cast<LightVolumesMethod>(slots[light]);
  return d.method;
}

struct DrawData {
  render::SceneGBuffer gbuffer;
  graph::TextureHandle h_exact, shadow_depth, color;
  // The depth-tested draw's depth attachment: a copy of the scene depth, so that no attachment
  // is also sampled (the fragment stage reads the G-buffer's depth).
  graph::TextureHandle depth_copy;
  std::uint32_t framebuffer = 0;
};

struct ComposeData {
  graph::TextureHandle inscatter, color;
  std::uint32_t framebuffer = 0;
};

}  // namespace

int mesh_step_for(int mesh_step, int resolution) {
  if (mesh_step > 0) return mesh_step;
  return std::max(1, (resolution - 1 + kAutoMeshCells - 1) / kAutoMeshCells);
}

struct LightVolumesModule::Gpu {
  rhi::Device* device = nullptr;
  rhi::ShaderHandle volume_shader;
  rhi::PipelineHandle volume_pipeline;
  render::FullscreenPipeline compose;
  render::FullscreenPipeline march;
  rhi::ShaderHandle wire_shader;
  rhi::PipelineHandle wire_pipeline;
  rhi::TextureHandle h_exact;
  std::optional<double> table_g;
  std::shared_ptr<LightVolumeKernelTable> cpu_table = std::make_shared<LightVolumeKernelTable>();
  // light_volume_indices(nodes, orthographic, flip), uploaded once per key.
  std::map<std::tuple<int, bool, bool>, rhi::BufferHandle> indices;

  Result<rhi::BufferHandle> index_buffer(int nodes, bool orthographic, bool flip) {
    const auto key = std::make_tuple(nodes, orthographic, flip);
    if (auto it = indices.find(key); it != indices.end()) return it->second;
    const std::vector<std::uint32_t> idx = light_volume_indices(nodes, orthographic, flip);
    const auto bytes = std::as_bytes(std::span(idx));
    auto b = device->create_buffer(
        {.name = "light-volumes-indices", .size = bytes.size(), .usage = rhi::BufferUsage::index, .initial_data = bytes});
    BRUME_TRY(b);
    indices.emplace(key, *b);
    return *b;
  }

  ~Gpu() {
    if (device == nullptr) return;
    for (const auto& [key, b] : indices) (void)device->destroy(b);
    (void)device->destroy(volume_pipeline);
    (void)device->destroy(volume_shader);
    render::destroy_fullscreen_pipeline(*device, compose);
    render::destroy_fullscreen_pipeline(*device, march);
    (void)device->destroy(wire_pipeline);
    (void)device->destroy(wire_shader);
    (void)device->destroy(h_exact);
  }
};

LightVolumesModule::LightVolumesModule(const LightVolumesModuleDesc& desc) : desc_(desc) {}
LightVolumesModule::~LightVolumesModule() = default;

Status LightVolumesModule::init(render::ModuleContext& ctx) {
  if (desc_.mesh_step < kMinMeshStep || desc_.mesh_step > kMaxMeshStep)
    return make_error(LightVolumesErrc::invalid_desc, "LightVolumesModuleDesc.mesh_step: {} is outside [{}, {}]",
                      desc_.mesh_step, kMinMeshStep, kMaxMeshStep);
  if (desc_.march_samples < kMinMarchSamples || desc_.march_samples > kMaxMarchSamples)
    return make_error(LightVolumesErrc::invalid_desc, "LightVolumesModuleDesc.march_samples: {} is outside [{}, {}]",
                      desc_.march_samples, kMinMarchSamples, kMaxMarchSamples);
  if (desc_.h_size_a < 2 || desc_.h_size_b < 2)
    return make_error(LightVolumesErrc::invalid_desc, "LightVolumesModuleDesc.h_size_a/h_size_b: {}x{}, both must be >= 2",
                      desc_.h_size_a, desc_.h_size_b);
  if (!ctx.device.capabilities().depth_clamp)
    return make_error(LightVolumesErrc::invalid_desc,
                      "light volumes need depth clamp (Capabilities::depth_clamp): volumes crossing the near plane");
  gpu_ = std::make_unique<Gpu>();
  gpu_->device = &ctx.device;
  rhi::ShaderDesc sd{.name = "light-volumes-accumulate",
                     .vertex = {shaders::light_volume_vert, shaders::light_volume_vert_files},
                     .fragment = {shaders::light_volume_frag, shaders::light_volume_frag_files}};
  sd.cpu_raster = {.vertex = light_volume_vertex_kernel(), .fragment = light_volume_fragment_kernel(gpu_->cpu_table),
                   .varyings = 1};
  auto shader = ctx.device.create_shader(sd);
  BRUME_TRY(shader);
  gpu_->volume_shader = *shader;
  rhi::GraphicsPipelineDesc pd{.name = "light-volumes-accumulate", .shader = *shader};
  pd.raster.cull = rhi::CullMode::none;  // front faces subtract, back faces add
  pd.depth.clamp = true;
  pd.depth.test = desc_.depth_test;  // read-only: faces behind the scene surface are culled
  pd.depth.compare = rhi::CompareOp::less_equal;  // clamped faces at window depth 1 stay over the sky
  pd.blend[0] = rhi::BlendMode::additive;
  auto pipeline = ctx.device.create_graphics_pipeline(pd);
  BRUME_TRY(pipeline);
  gpu_->volume_pipeline = *pipeline;
  auto compose = render::create_fullscreen_pipeline(
      ctx.device, "light-volumes-compose", {shaders::light_volumes_compose_frag, shaders::light_volumes_compose_frag_files},
      light_volumes_compose_kernel(), rhi::BlendMode::additive);
  BRUME_TRY(compose);
  gpu_->compose = *compose;
  auto march = render::create_fullscreen_pipeline(
      ctx.device, "light-volumes-raymarch", {shaders::light_volume_march_frag, shaders::light_volume_march_frag_files},
      light_volume_march_kernel(), rhi::BlendMode::additive);
  BRUME_TRY(march);
  gpu_->march = *march;
  // The debug wireframe: the same vertices as lines, no CPU twin (the null rasteriser draws no lines).
  if (ctx.device.capabilities().polygon_mode_line) {
    auto wire_shader = ctx.device.create_shader(
        {.name = "light-volumes-wireframe",
         .vertex = {shaders::light_volume_vert, shaders::light_volume_vert_files},
         .fragment = {shaders::light_volume_wireframe_frag, shaders::light_volume_wireframe_frag_files}});
    BRUME_TRY(wire_shader);
    gpu_->wire_shader = *wire_shader;
    rhi::GraphicsPipelineDesc wd{.name = "light-volumes-wireframe", .shader = *wire_shader};
    wd.raster.cull = rhi::CullMode::none;
    wd.raster.polygon = rhi::PolygonMode::line;
    wd.depth.clamp = true;
    wd.blend[0] = rhi::BlendMode::replace;
    auto wire = ctx.device.create_graphics_pipeline(wd);
    BRUME_TRY(wire);
    gpu_->wire_pipeline = *wire;
  }
  return {};
}

Status LightVolumesModule::ensure_table(render::ModuleContext& ctx, double g) {
  if (gpu_->table_g && *gpu_->table_g == g) return {};
  const auto t0 = std::chrono::steady_clock::now();
  auto table = std::make_shared<airlight::HTable>(
      airlight::build_h_table(desc_.h_size_a, desc_.h_size_b, true, g, jobs::ParallelFor(ctx.jobs)));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BRUME_LOG_INFO("light-volumes: exact-HG H table for g = {} built in {:.2f} s", g, s);
  auto tex = render::create_float_table(ctx.device,
                                        {.name = "light-volumes-h-exact",
                                         .width = static_cast<std::uint32_t>(table->size_a),
                                         .height = static_cast<std::uint32_t>(table->size_b),
                                         .channels = table->channels,
                                         .first_channel = 0},
                                        table->texels);
  BRUME_TRY(tex);
  (void)ctx.device.destroy(gpu_->h_exact);
  gpu_->h_exact = *tex;
  gpu_->cpu_table->h_exact = std::move(table);
  gpu_->table_g = g;
  return {};
}

Status LightVolumesModule::add_passes(graph::FrameGraph& graph, const render::FrameView& view,
                                      render::ModuleContext& ctx, render::Stage stage) {
  if (!desc_.enabled || !view.medium.present) return {};
  const scene::ParticipatingMedium& m = view.medium.medium;
  BRUME_TRY(scene::validate(m));
  const glm::vec3 kt = m.extinction_per_m;
  if (kt.x <= 0.0f && kt.y <= 0.0f && kt.z <= 0.0f) return {};
  const render::ShadowMaps* found = graph.blackboard().find<render::ShadowMaps>();
  const bool shadowed = found != nullptr && !found->records_host.empty();
  const render::ShadowMaps* maps = shadowed ? found : nullptr;
  bool unshadowed_spot = false;
  for (const scene::LightShadow& s : view.spot_lights.shadow) unshadowed_spot = unshadowed_spot || !s.enabled;
  if (!shadowed && !unshadowed_spot) return {};
  constexpr LightVolumesMethod analytic = LightVolumesMethod::analytic;
  // Where any shadowed light is not analytic the module takes every shadowed point light from the
  // airlight (the exclusion is for all of them), drawing the analytic ones unshadowed itself; where
  // all are analytic the airlight keeps them (unshadowed).
  bool takes_points = false, any_march = false, any_volumes = false;
  const std::vector<render::ShadowRecord> no_records;
  for (const render::ShadowRecord& rec : maps != nullptr ? maps->records_host : no_records) {
    const LightVolumesMethod lm = method_of(desc_, rec.info.y, static_cast<std::size_t>(rec.info.x));
    takes_points = takes_points || lm != analytic;
    any_march = any_march || lm == LightVolumesMethod::raymarch;
    any_volumes = any_volumes || lm == LightVolumesMethod::light_volumes;
  }
  if (stage == render::Stage::surfaces) {
    // Published before the media stage, where airlight-resolve reads it.
    return takes_points ? graph.blackboard().add(airlight::AirlightShadowedLightsExcluded{}) : Status{};
  }
  if (stage != render::Stage::media) return {};
  BRUME_TRY(ensure_table(ctx, static_cast<double>(m.g)));

  const glm::vec3 alb = m.albedo;
  const bool grey = kt.x == kt.y && kt.y == kt.z && alb.x == alb.y && alb.y == alb.z;
  std::vector<LightVolumeDrawBlock> blocks;
  std::vector<rhi::BufferHandle> block_indices;  // per block: its index buffer, or none (a 3-vertex full-screen draw)
  std::vector<LightVolumeDrawBlock> wire_blocks;  // light-volumes.debug = wireframe: every face's mesh
  std::vector<rhi::BufferHandle> wire_indices;
  std::vector<char> block_marched;  // per block: drawn by the ray march's pipeline
  const glm::mat4& cam_view = view.camera.view;
  const glm::vec3 forward = glm::normalize(glm::vec3(-cam_view[0][2], -cam_view[1][2], -cam_view[2][2]));
  // Spot lights without a shadow map: one full-screen draw each, the ray's interval in the cone.
  for (std::size_t li = 0; li < view.spot_lights.size(); ++li) {
    if (view.spot_lights.shadow[li].enabled && method_of(desc_, BRUME_SHADOW_SPOT, li) != analytic) continue;
    LightVolumeDrawBlock blk;
    blk.kt = glm::vec4(kt, m.g);
    blk.albedo = glm::vec4(alb, grey ? 1.0f : 0.0f);
    blk.light = glm::vec4(view.spot_lights.position_m[li], 0.0f);
    blk.intensity = glm::vec4(view.spot_lights.intensity_w_per_sr[li], 0.0f);
    blk.cone = glm::vec4(glm::normalize(view.spot_lights.direction[li]), view.spot_lights.cos_outer[li]);
    blk.grid = glm::ivec4(0);
    blk.tile = glm::ivec4(0, 0, 0, 3);
    blocks.push_back(blk);
    block_indices.emplace_back();
    block_marched.push_back(0);
  }
  // Analytic shadowed point lights the airlight no longer draws: F over the whole ray to the scene
  // depth, a full-screen draw with no face and no cone (cone.w < -1).
  for (const render::ShadowRecord& rec : takes_points ? maps->records_host : no_records) {
    const auto li = static_cast<std::size_t>(rec.info.x);
    if (rec.info.y != BRUME_SHADOW_POINT || method_of(desc_, BRUME_SHADOW_POINT, li) != analytic) continue;
    LightVolumeDrawBlock blk;
    blk.kt = glm::vec4(kt, m.g);
    blk.albedo = glm::vec4(alb, grey ? 1.0f : 0.0f);
    blk.light = glm::vec4(view.point_lights.position_m[li], 0.0f);
    blk.intensity = glm::vec4(view.point_lights.intensity_w_per_sr[li], 0.0f);
    blk.grid = glm::ivec4(0);
    blk.tile = glm::ivec4(0, 0, 0, 3);
    blocks.push_back(blk);
    block_indices.emplace_back();
    block_marched.push_back(0);
  }
  for (const render::ShadowRecord& rec : maps != nullptr ? maps->records_host : no_records) {
    const int type = rec.info.y, light = rec.info.x;
    const auto li = static_cast<std::size_t>(light);
    const LightVolumesMethod lm = method_of(desc_, type, li);
    if (lm == analytic) continue;  // spot: its cone draw above; point: the airlight or above; directional: none
    const bool march = lm == LightVolumesMethod::raymarch;
    LightVolumeDrawBlock blk;
    blk.kt = glm::vec4(kt, m.g);
    blk.albedo = glm::vec4(alb, grey ? 1.0f : 0.0f);
    const bool ortho = type == BRUME_SHADOW_DIRECTIONAL;
    const int first = 0, count = rec.info.z;
    if (type == BRUME_SHADOW_POINT) {
      blk.light = glm::vec4(view.point_lights.position_m[li], 0.0f);
      blk.intensity = glm::vec4(view.point_lights.intensity_w_per_sr[li], 0.0f);
    } else if (type == BRUME_SHADOW_SPOT) {
      blk.light = glm::vec4(view.spot_lights.position_m[li], 0.0f);
      blk.intensity = glm::vec4(view.spot_lights.intensity_w_per_sr[li], 0.0f);
      blk.cone = glm::vec4(glm::normalize(view.spot_lights.direction[li]), view.spot_lights.cos_outer[li]);
    } else {
      const glm::vec3 travel = glm::normalize(view.directional_lights.direction[li]);
      blk.light = glm::vec4(travel, 1.0f);
      blk.intensity = glm::vec4(view.directional_lights.irradiance_w_per_m2[li], 0.0f);
    }
    const int r = static_cast<int>(rec.extent.x);
    const int step = mesh_step_for(desc_.mesh_step, r);
    const int nodes = grid_nodes(r, step);
    for (int f = first; f < first + count; ++f) {
      const glm::mat4& vp = rec.view_proj[f];
      if (ortho) {
        // Cascade f covers view depths [splits[f - 1], splits[f]]; the first from the eye itself, so
        // that F(lo) = 0 where the eye lies in it. Cascades overlap in space: each keeps its slab.
        blk.slab = glm::vec4(f == 0 ? 0.0f : rec.splits[f - 1], rec.splits[f], 0.0f, 0.0f);
        blk.forward = glm::vec4(forward, 0.0f);
      }
      const glm::vec4 clip = vp * glm::vec4(view.camera.position_m, 1.0f);
      const glm::vec3 ndc = glm::vec3(clip) / clip.w;
      const auto rf = static_cast<float>(rec.extent.x);
      blk.eye_face = glm::vec4((ndc.x * 0.5f + 0.5f) * rf, (ndc.y * 0.5f + 0.5f) * rf, ndc.z * 0.5f + 0.5f,
                               ortho || clip.w > 0.0f ? 1.0f : 0.0f);
      const glm::mat4 inv = glm::mat4(glm::inverse(glm::dmat4(vp)));
      // A face whose volume lies outside the view pyramid adds nothing (no fragment of its mesh, no
      // lit march sample): its draw and eye term are dropped.
      if (desc_.cull_faces && !face_volume_reaches_view(inv, ortho, view.camera.view_proj)) continue;
      blk.inv_view_proj = inv;
      blk.view_proj = vp;
      blk.march = glm::vec4(static_cast<float>(desc_.march_samples), face_reach(inv, view.camera.position_m),
                            desc_.indexed_draw ? 0.0f : 1.0f, 0.0f);
      if (ortho) {
        const glm::vec4 e = inv * glm::vec4(0.0f, 0.0f, -1.0f, 1.0f);
        blk.entry = glm::vec4(glm::vec3(e) / e.w, 1.0f);
      }
      blk.intensity.w = face_needs_flip(vp, ortho, glm::vec3(blk.light)) ? 1.0f : 0.0f;
      const render::ShadowTile tile = render::shadow_tile(rec, f);
      blk.grid = glm::ivec4(r, step, nodes, ortho ? 1 : 0);
      blk.tile = glm::ivec4(static_cast<int>(tile.origin_texel.x), static_cast<int>(tile.origin_texel.y),
                            static_cast<int>(tile.layer), march ? 3 : light_volume_vertex_count(nodes, ortho));
      blocks.push_back(blk);
      block_indices.emplace_back();
      block_marched.push_back(march ? 1 : 0);
      if (!march && desc_.indexed_draw) {
        auto ib = gpu_->index_buffer(nodes, ortho, blk.intensity.w > 0.5f);
        BRUME_TRY(ib);
        block_indices.back() = *ib;
      }
      if (desc_.debug == LightVolumesDebug::wireframe) {
        LightVolumeDrawBlock wire = blk;
        wire.tile.w = light_volume_vertex_count(nodes, ortho);
        wire.march.z = 0.0f;  // drawn indexed, whatever indexed_draw says
        auto ib = gpu_->index_buffer(nodes, ortho, blk.intensity.w > 0.5f);
        BRUME_TRY(ib);
        wire_blocks.push_back(wire);
        wire_indices.push_back(*ib);
      }
      if (march) continue;  // the march needs no eye term: it samples the ray from the eye
      if (desc_.depth_test) {
        // The face's crossings the depth test culls, G(d) where the point past the surface is inside.
        LightVolumeDrawBlock term = blk;
        term.grid.z = 0;
        term.tile.w = 3;
        term.march.w = 1.0f;
        blocks.push_back(term);
        block_indices.emplace_back();
        block_marched.push_back(0);
      }
      // The eye term of a face whose clamp may start beyond the eye, where the eye lies over its
      // texel square (which of its depths holds it, the shader's lv_eye_inside reads).
      const bool clamps = blk.cone.w >= -1.0f || (ortho && f > 0);
      const float lastc = rf - 0.5f;
      if (clamps && blk.eye_face.w > 0.5f && blk.eye_face.x >= 0.5f && blk.eye_face.y >= 0.5f &&
          blk.eye_face.x <= lastc && blk.eye_face.y <= lastc) {
        LightVolumeDrawBlock term = blk;
        term.grid.z = 0;
        term.tile.w = 3;
        blocks.push_back(term);
        block_indices.emplace_back();
        block_marched.push_back(0);
      }
    }
  }
  if (blocks.empty()) return {};
  // Named for what its faces are: light volumes wherever any face is one, else the march, else
  // (unshadowed draws only) the frame's method.
  const LightVolumesMethod named = any_volumes ? LightVolumesMethod::light_volumes
                                   : any_march ? LightVolumesMethod::raymarch
                                               : desc_.method;
  const char* pass_name = named == LightVolumesMethod::raymarch ? "light-volumes-raymarch"
                          : named == analytic                   ? "light-volumes-unshadowed"
                                                                : "light-volumes-accumulate";

  const render::SceneGBuffer* gb = graph.blackboard().find<render::SceneGBuffer>();
  const render::SceneColor* scene_color = graph.blackboard().find<render::SceneColor>();
  if (gb == nullptr || scene_color == nullptr)
    return make_error(LightVolumesErrc::missing_input, "{} needs scene-gbuffer and scene-color on the blackboard", pass_name);
  auto h_info = ctx.device.texture_info(gpu_->h_exact);
  if (!h_info) return make_error(LightVolumesErrc::missing_input, "light-volumes: the exact-HG table is not a live texture");
  auto h_desc = render::graph_desc_of(*h_info);
  BRUME_TRY(h_desc);
  const rhi::TextureHandle h_tex = gpu_->h_exact;
  // The march's pipeline draws the shadow faces; an unshadowed spot light's cone interval (grid.x
  // = 0, exact without a march) stays on the light-volume pipeline, drawn first.
  const rhi::PipelineHandle volume_pipeline = gpu_->volume_pipeline;
  const rhi::PipelineHandle march_pipeline = gpu_->march.pipeline;
  const rhi::PipelineHandle wire_pipeline = gpu_->wire_pipeline;
  const render::CameraBlock camera = ctx.camera;
  const rhi::SamplerHandle nearest = ctx.nearest_clamp, linear = ctx.linear_clamp;
  const render::FramebufferCache* framebuffers = &ctx.framebuffers;
  const graph::TextureDesc hd = *h_desc;
  const bool depth_tested = desc_.depth_test && any_volumes;

  const auto& acc = graph.add_pass<DrawData>(
      pass_name,
      [&](graph::PassBuilder& b, DrawData& d) {
        d.gbuffer = render::read_gbuffer(b, *gb);
        d.h_exact = b.read(b.import_texture("light-volumes-h-exact", hd, render::id_of(h_tex)), graph::TextureUsage::sampled);
        if (maps != nullptr) d.shadow_depth = b.read(maps->depth, graph::TextureUsage::sampled);
        graph::TextureDesc out;
        out.width = view.camera.width;
        out.height = view.camera.height;
        out.format = graph::TextureFormat::kRGBA32F;
        d.color = b.write(b.create_texture("light-volumes-inscatter", out), graph::TextureUsage::color_target);
        if (depth_tested) {
          (void)b.read(gb->depth, graph::TextureUsage::copy_src);
          graph::TextureDesc dd = out;
          dd.format = graph::TextureFormat::kDepth32F;
          d.depth_copy = b.write(b.create_texture("light-volumes-depth", dd),
                                 graph::TextureUsage::copy_dst | graph::TextureUsage::depth_target);
          d.framebuffer = ctx.framebuffers.request({d.color}, d.depth_copy);
        } else {
          d.framebuffer = ctx.framebuffers.request({d.color});
        }
      },
      [volume_pipeline, march_pipeline, wire_pipeline, camera, nearest, linear, framebuffers, blocks, block_indices,
       block_marched, wire_blocks, wire_indices](
          const DrawData& d, const graph::PassResources& res, graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        if (d.depth_copy.valid()) {
          const graph::TextureDesc& dd = res.desc(d.depth_copy);
          cl.copy_texture(render::texture_of(res.texture(d.gbuffer.depth)),
                          {.width = dd.width, .height = dd.height, .depth = 1},
                          render::texture_of(res.texture(d.depth_copy)));
        }
        rhi::RenderPassDesc rp;
        rp.framebuffer = framebuffers->get(d.framebuffer);
        rp.colors[0].op = rhi::LoadOp::clear;
        rp.depth_op = rhi::LoadOp::load;  // the copied scene depth
        cl.begin_render_pass(rp);
        rhi::PipelineHandle bound;
        rhi::BufferHandle bound_indices;
        for (std::size_t k = 0; k < blocks.size(); ++k) {
          const LightVolumeDrawBlock& blk = blocks[k];
          const rhi::PipelineHandle want = block_marched[k] != 0 ? march_pipeline : volume_pipeline;
          if (!(want == bound)) {
            bound = want;
            cl.bind_pipeline(want);
            cl.push_uniforms(BRUME_UBO_CAMERA, camera);
            render::bind_gbuffer(cl, res, d.gbuffer, nearest);
            cl.bind_texture(BRUME_TEX_MODULE_FIRST + 0, render::texture_of(res.texture(d.h_exact)), linear);
            if (d.shadow_depth.valid())
              cl.bind_texture(BRUME_TEX_MODULE_FIRST + 1, render::texture_of(res.texture(d.shadow_depth)), nearest);
          }
          cl.push_uniforms(BRUME_UBO_PASS, blk);
          if (block_indices[k].valid()) {
            if (!(block_indices[k] == bound_indices)) {
              bound_indices = block_indices[k];
              cl.bind_index_buffer(bound_indices, rhi::IndexType::uint32);
            }
            cl.draw_indexed(static_cast<std::uint32_t>(blk.tile.w));
          } else {
            cl.draw(static_cast<std::uint32_t>(blk.tile.w));
          }
        }
        // The debug edges over the in-scatter, after it: each line replaces what lies under it.
        if (!wire_blocks.empty() && wire_pipeline.valid()) {
          cl.bind_pipeline(wire_pipeline);
          cl.push_uniforms(BRUME_UBO_CAMERA, camera);
          cl.bind_texture(BRUME_TEX_MODULE_FIRST + 1, render::texture_of(res.texture(d.shadow_depth)), nearest);
          for (std::size_t k = 0; k < wire_blocks.size(); ++k) {
            cl.push_uniforms(BRUME_UBO_PASS, wire_blocks[k]);
            cl.bind_index_buffer(wire_indices[k], rhi::IndexType::uint32);
            cl.draw_indexed(static_cast<std::uint32_t>(wire_blocks[k].tile.w));
          }
        }
        cl.end_render_pass();
      });
  const graph::TextureHandle inscatter = acc.color;
  BRUME_TRY(graph.blackboard().add(LightVolumesInscatter{inscatter, static_cast<int>(blocks.size())}));

  const rhi::PipelineHandle compose = gpu_->compose.pipeline;
  const graph::TextureHandle scene = scene_color->color;
  const auto& comp = graph.add_pass<ComposeData>(
      "light-volumes-compose",
      [&](graph::PassBuilder& b, ComposeData& d) {
        d.inscatter = b.read(inscatter, graph::TextureUsage::sampled);
        d.color = b.write(b.read(scene, graph::TextureUsage::color_target), graph::TextureUsage::color_target);
        d.framebuffer = ctx.framebuffers.request({d.color});
      },
      [compose, nearest, framebuffers](const ComposeData& d, const graph::PassResources& res, graph::ExecuteContext& ectx) {
        auto& cl = ectx.commands<rhi::CommandList>();
        render::begin_fullscreen(cl, framebuffers->get(d.framebuffer), compose, rhi::LoadOp::load);
        cl.bind_texture(BRUME_TEX_MODULE_FIRST + 0, render::texture_of(res.texture(d.inscatter)), nearest);
        render::draw_fullscreen(cl);
      });
  return graph.blackboard().replace(render::SceneColor{comp.color});
}

std::vector<render::ParameterInfo> LightVolumesModule::parameter_infos() const {
  using Kind = render::ParameterInfo::Kind;
  std::vector<render::ParameterInfo> infos = {
      {std::string(kEnabled), Kind::boolean, 0, 0, {}, "in-scatter of shadowed lights through their light volumes"},
      {std::string(kMeshStep), Kind::integer, kMinMeshStep, kMaxMeshStep, {},
       "shadow-map texels per cell of the light-volume mesh (1: one vertex per texel; 0: auto, at most 128 cells per side)"},
      {std::string(kMethod), Kind::choice, 0, 0, kMethodNames,
       "shadowed lights' in-scatter: light volumes, a ray march of the shadow maps, or analytic without shadows"},
      {std::string(kMarchSamples), Kind::integer, kMinMarchSamples, kMaxMarchSamples, {},
       "ray march: midpoint samples per shadow face along each pixel's ray (not jittered)"},
      {std::string(kDebug), Kind::choice, 0, 0, kDebugNames,
       "debug view: wireframe draws every face's light-volume mesh as lines over the frame (GL only)"},
  };
  for (int type = 0; type < 3; ++type)
    for (int i = 0; i < kMethodOverrides; ++i)
      infos.push_back({override_name(type, i), Kind::choice, 0, 0, kOverrideNames,
                       fmt::format("method of the {} light {} of the frame (default: light-volumes.method)", kOverrideTypes[type], i)});
  return infos;
}

std::string LightVolumesModule::parameter_value(std::string_view name) const {
  if (name == kEnabled) return desc_.enabled ? "true" : "false";
  if (name == kMeshStep) return std::to_string(desc_.mesh_step);
  if (name == kMethod) return kMethodNames[static_cast<std::size_t>(desc_.method)];
  if (name == kMarchSamples) return std::to_string(desc_.march_samples);
  if (name == kDebug) return kDebugNames[static_cast<std::size_t>(desc_.debug)];
  if (const int* slot = override_slot(desc_, name)) return kOverrideNames[static_cast<std::size_t>(*slot + 1)];
  return {};
}

Status LightVolumesModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr)
    return make_error(LightVolumesErrc::unknown_parameter, "{}: no such light-volumes parameter (known: {}, {}, {}, {}, {}, "
                      "{}.point0..3 / spot0..3 / directional0..3)",
                      name, kEnabled, kMeshStep, kMethod, kMarchSamples, kDebug, kMethod);
  if (name == kEnabled) {
    auto on = render::parse_boolean_parameter(*info, value);
    BRUME_TRY(on);
    desc_.enabled = *on;
  } else if (int* slot = override_slot(desc_, name)) {
    auto m = render::parse_choice_parameter(*info, value);
    BRUME_TRY(m);
    *slot = *m - 1;  // "default" is kMethodDefault
  } else if (name == kDebug) {
    auto m = render::parse_choice_parameter(*info, value);
    BRUME_TRY(m);
    desc_.debug = static_cast<LightVolumesDebug>(*m);
  } else if (name == kMethod) {
    auto m = render::parse_choice_parameter(*info, value);
    BRUME_TRY(m);
    desc_.method = static_cast<LightVolumesMethod>(*m);
  } else {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    (name == kMeshStep ? desc_.mesh_step : desc_.march_samples) = *n;
  }
  return {};
}

}  // namespace brume::light_volumes

// Renderer: per-frame graph construction from the core passes and the enabled modules.
#include "brume/render/renderer.hpp"

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_inverse.hpp>

#include "brume/base/log.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/frame_view_validation.hpp"
#include "brume/render/fullscreen_pass.hpp"
#include "brume/render/gbuffer_surface.hpp"
#include "brume/render/render_shaders.hpp"
#include "brume/render/uniform_blocks.hpp"
#include "brume/render/shadow_maps.hpp"
#include "core_cpu_kernels.hpp"
#include "host_target_passes.hpp"
#include "light_passes.hpp"
#include "brume/render/render_error.hpp"

namespace brume::render {
namespace {

rhi::StageSource stage(std::string_view source, std::span<const std::string_view> files) { return {source, files}; }

graph::TextureDesc target_desc(std::uint32_t w, std::uint32_t h, graph::TextureFormat f) {
  graph::TextureDesc d;
  d.width = w;
  d.height = h;
  d.format = f;
  return d;
}

struct DrawItem {
  DrawBlock block;
  rhi::BufferHandle vertices, indices;
  std::uint32_t index_count = 0;
};

struct GBufferData {
  graph::TextureHandle depth, normal, albedo, specular, emission;
  std::uint32_t framebuffer = 0;
  std::vector<DrawItem> draws;
};

struct LightingData {
  SceneGBuffer gbuffer;
  graph::BufferHandle lights, grid;
  graph::TextureHandle shadow_depth;  // invalid when no light casts a shadow
  graph::BufferHandle shadow_records;
  graph::TextureHandle color;
  std::uint32_t framebuffer = 0;
};

struct TonemapData {
  graph::TextureHandle color, output;
  std::uint32_t framebuffer = 0;
};

}  // namespace

rhi::StageSource fullscreen_vertex_stage() { return stage(shaders::fullscreen_vert, shaders::fullscreen_vert_files); }

Renderer::Renderer(rhi::Device& device, jobs::JobSystem& jobs, const GpuScene& scene, const RendererDesc& desc)
    : device_(device), jobs_(jobs), scene_(scene), desc_(desc) {}

Renderer::~Renderer() {
  modules_.clear();
  graph_.reset();  // returns the pooled transients through the backend first
  framebuffers_.reset();
  shadows_.reset();
  host_passes_.reset();
  backend_.reset();
  (void)device_.destroy(gbuffer_pipeline_);
  (void)device_.destroy(gbuffer_wire_pipeline_);
  (void)device_.destroy(gbuffer_shader_);
  destroy_fullscreen_pipeline(device_, lighting_);
  destroy_light_cull_pipeline(device_, light_cull_);
  (void)device_.destroy(shadow_compare_);
  destroy_fullscreen_pipeline(device_, tonemap_);
  (void)device_.destroy(linear_clamp_);
  (void)device_.destroy(nearest_clamp_);
  (void)device_.destroy(output_);
}

Result<std::unique_ptr<Renderer>> Renderer::create(rhi::Device& device, jobs::JobSystem& jobs, const GpuScene& scene,
                                                   const RendererDesc& desc) {
  if (desc.width == 0 || desc.height == 0 || desc.width > 16384 || desc.height > 16384)
    return make_error(RenderErrc::invalid_desc, "RendererDesc: size {}x{} out of range [1, 16384]", desc.width, desc.height);
  if (!(desc.exposure > 0.0f) || !std::isfinite(desc.exposure))
    return make_error(RenderErrc::invalid_desc, "RendererDesc.exposure: must be finite and > 0, got {}", desc.exposure);
  if (Status s = validate(desc.light_cull); !s) return s.error().with_context("RendererDesc.light_cull");
  auto r = std::unique_ptr<Renderer>(new Renderer(device, jobs, scene, desc));
  BRUME_TRY(r->init_core());
  return r;
}

Status Renderer::init_core() {
  backend_ = std::make_unique<RhiFrameBackend>(device_);
  graph_ = std::make_unique<graph::FrameGraph>(*backend_);
  framebuffers_ = std::make_unique<FramebufferCache>(device_);
  auto shadows = ShadowPasses::create(device_, scene_);
  BRUME_TRY(shadows);
  shadows_ = std::move(*shadows);
  if (Status s = shadows_->set_max_resolution(desc_.max_shadow_resolution); !s)
    return s.error().with_context("RendererDesc.max_shadow_resolution");

  auto lin = device_.create_sampler({.name = "linear-clamp"});
  BRUME_TRY(lin);
  linear_clamp_ = *lin;
  auto near = device_.create_sampler(
      {.name = "nearest-clamp", .min_filter = rhi::Filter::nearest, .mag_filter = rhi::Filter::nearest});
  BRUME_TRY(near);
  nearest_clamp_ = *near;

  auto gs = device_.create_shader({.name = "scene-gbuffer",
                                   .vertex = stage(shaders::gbuffer_vert, shaders::gbuffer_vert_files),
                                   .fragment = stage(shaders::gbuffer_frag, shaders::gbuffer_frag_files),
                                   .cpu_raster = core_cpu::gbuffer_stages()});
  BRUME_TRY(gs);
  gbuffer_shader_ = *gs;
  rhi::GraphicsPipelineDesc gp;
  gp.name = "scene-gbuffer";
  gp.shader = gbuffer_shader_;
  gp.vertex_layout.attributes[0] = {rhi::VertexFormat::float3, 0, 0};
  gp.vertex_layout.attributes[1] = {rhi::VertexFormat::float3, 0, 12};
  gp.vertex_layout.buffers[0] = {GpuScene::kVertexStride, false};
  gp.depth = {.test = true, .write = true, .compare = rhi::CompareOp::less};
  gp.color_targets = 4;
  auto gpp = device_.create_graphics_pipeline(gp);
  BRUME_TRY(gpp);
  gbuffer_pipeline_ = *gpp;
  if (device_.capabilities().polygon_mode_line) {
    gp.name = "scene-gbuffer-wireframe";
    gp.raster.polygon = rhi::PolygonMode::line;
    auto wire = device_.create_graphics_pipeline(gp);
    BRUME_TRY(wire);
    gbuffer_wire_pipeline_ = *wire;
  }

  auto lighting = create_fullscreen_pipeline(device_, "scene-lighting",
                                             stage(shaders::lighting_frag, shaders::lighting_frag_files),
                                             core_cpu::lighting_fragment());
  BRUME_TRY(lighting);
  lighting_ = *lighting;
  auto cull = create_light_cull_pipeline(device_);
  BRUME_TRY(cull);
  light_cull_ = *cull;
  // shadow_common.glsl's comparison sampler: less_equal, linear (GL's 2x2 PCF), clamp to edge.
  auto compare = device_.create_sampler({.name = "shadow-compare", .compare = true, .compare_op = rhi::CompareOp::less_equal});
  BRUME_TRY(compare);
  shadow_compare_ = *compare;
  auto tonemap = create_fullscreen_pipeline(device_, "scene-tonemap",
                                            stage(shaders::tonemap_frag, shaders::tonemap_frag_files),
                                            core_cpu::tonemap_fragment());
  BRUME_TRY(tonemap);
  tonemap_ = *tonemap;

  auto out = device_.create_texture({.name = "render-output",
                                     .format = rhi::Format::rgba8,
                                     .width = desc_.width,
                                     .height = desc_.height,
                                     .usage = rhi::TextureUsage::sampled | rhi::TextureUsage::render_target});
  BRUME_TRY(out);
  output_ = *out;
  return {};
}

Status Renderer::add_module(std::unique_ptr<RenderModule> module) {
  for (const auto& m : modules_)
    if (m.module->name() == module->name())
      return make_error(RenderErrc::duplicate_module, "Renderer::add_module: a module named '{}' is already added", module->name());
  constexpr StageMask kKnownStages = stage_bit(Stage::surfaces) | stage_bit(Stage::media) | stage_bit(Stage::clouds);
  if ((module->stages() & ~kKnownStages) != 0)
    return make_error(RenderErrc::invalid_desc, "Renderer::add_module: module '{}' declares unknown stages (mask {:#x})",
                      module->name(), module->stages());
  ModuleContext ctx{device_, jobs_, scene_, *framebuffers_, {}, linear_clamp_, nearest_clamp_};
  if (Status s = module->init(ctx); !s) return s.error().with_context(fmt::format("module '{}'", module->name()));
  modules_.push_back({std::move(module), true});
  return {};
}

RenderModule* Renderer::module(std::string_view name) const {
  for (const auto& m : modules_)
    if (m.module->name() == name) return m.module.get();
  return nullptr;
}

void Renderer::set_module_enabled(std::string_view name, bool enabled) {
  for (auto& m : modules_)
    if (m.module->name() == name) m.enabled = enabled;
}

bool Renderer::module_enabled(std::string_view name) const {
  for (const auto& m : modules_)
    if (m.module->name() == name) return m.enabled;
  return false;
}

std::vector<std::string_view> Renderer::module_names() const {
  std::vector<std::string_view> names;
  for (const auto& m : modules_) names.push_back(m.module->name());
  return names;
}

void Renderer::add_gbuffer_pass(const FrameView& view, const CameraBlock& camera) {
  const auto pipeline = wireframe_ && gbuffer_wire_pipeline_.valid() ? gbuffer_wire_pipeline_ : gbuffer_pipeline_;
  const FramebufferCache* fbs = framebuffers_.get();
  auto& data = graph_->add_pass<GBufferData>(
      "scene-gbuffer",
      [&](graph::PassBuilder& b, GBufferData& d) {
        const auto w = desc_.width, h = desc_.height;
        d.depth = b.write(b.create_texture("scene-depth", target_desc(w, h, graph::TextureFormat::kDepth32F)),
                          graph::TextureUsage::depth_target);
        d.normal = b.write(b.create_texture("scene-normal", target_desc(w, h, graph::TextureFormat::kRGBA16F)),
                           graph::TextureUsage::color_target);
        d.albedo = b.write(b.create_texture("scene-albedo", target_desc(w, h, graph::TextureFormat::kRGBA8)),
                           graph::TextureUsage::color_target);
        d.specular = b.write(b.create_texture("scene-specular", target_desc(w, h, graph::TextureFormat::kRGBA16F)),
                             graph::TextureUsage::color_target);
        d.emission = b.write(b.create_texture("scene-emission", target_desc(w, h, graph::TextureFormat::kRGBA16F)),
                             graph::TextureUsage::color_target);
        d.framebuffer = framebuffers_->request({d.normal, d.albedo, d.specular, d.emission}, d.depth);
        const auto& meshes = scene_.meshes();
        for (std::size_t i = 0; i < view.draws.size(); ++i) {
          const std::uint32_t mi = view.draws.mesh[i];
          if (mi >= meshes.size()) continue;
          const glm::mat4& world = view.draws.world[i];
          const glm::mat4 normal = glm::inverseTranspose(world);
          for (const GpuPrimitive& p : meshes[mi].primitives) {
            DrawItem item;
            item.block.model = world;
            item.block.normal_matrix = normal;
            item.block.kd = glm::vec4(p.material.kd, 1.0f);
            item.block.ks_n = glm::vec4(p.material.ks, p.material.shininess);
            item.block.emission = glm::vec4(
                p.material.emission, p.translucent >= 0 ? translucent_surface_id(static_cast<std::uint32_t>(p.translucent))
                                                        : kSurfaceIdOpaque);
            item.vertices = p.vertices;
            item.indices = p.indices;
            item.index_count = p.index_count;
            d.draws.push_back(item);
          }
        }
      },
      [pipeline, fbs, camera](const GBufferData& d, const graph::PassResources&, graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        rhi::RenderPassDesc rp;
        rp.framebuffer = fbs->get(d.framebuffer);
        for (int i = 0; i < 4; ++i) rp.colors[static_cast<std::size_t>(i)].op = rhi::LoadOp::clear;
        rp.depth_op = rhi::LoadOp::clear;
        rp.clear_depth = 1.0f;
        cl.begin_render_pass(rp);
        cl.bind_pipeline(pipeline);
        cl.push_uniforms(BRUME_UBO_CAMERA, camera);
        for (const DrawItem& item : d.draws) {
          cl.push_uniforms(BRUME_UBO_DRAW, item.block);
          cl.bind_vertex_buffer(0, item.vertices);
          cl.bind_index_buffer(item.indices, rhi::IndexType::uint32);
          cl.draw_indexed(item.index_count);
        }
        cl.end_render_pass();
      });
  (void)graph_->blackboard().add(SceneGBuffer{data.depth, data.normal, data.albedo, data.specular, data.emission});
}

void Renderer::add_scene_lights(const FrameView& view, bool media_active) {
  const SceneGBuffer gb = *graph_->blackboard().find<SceneGBuffer>();
  const ShadowMaps* shadows = graph_->blackboard().find<ShadowMaps>();
  // Surfaces see the light attenuated between light and surface only when a media module draws
  // the medium (it then attenuates towards the eye); without one the frame stays clear air.
  const bool attenuate = view.medium.present && media_active;
  LightRecordsDesc rd;
  rd.cutoffs = desc_.light_cull;
  rd.eye_m = view.camera.position_m;
  rd.medium_glow = attenuate;
  rd.medium = view.medium.medium;
  std::vector<glm::ivec2> shadow_owners;
  if (shadows != nullptr)
    for (const ShadowRecord& r : shadows->records_host) shadow_owners.emplace_back(r.info.y, r.info.x);
  rd.shadow_owners = shadow_owners;
  const LightBufferData records = build_light_records(view, rd);
  const LightCullBlock cull_block =
      light_cull_block(view.camera, static_cast<std::uint32_t>(records.local_lights()), attenuate);
  const SceneLights lights = add_light_passes(*graph_, records, cull_block, gb.depth, light_cull_, nearest_clamp_);
  (void)graph_->blackboard().add(lights);
}

void Renderer::add_lighting_pass(const FrameView& view, const CameraBlock& camera, bool media_active) {
  const SceneGBuffer gb = *graph_->blackboard().find<SceneGBuffer>();
  const ShadowMaps* shadows = graph_->blackboard().find<ShadowMaps>();
  const SceneLights lights = *graph_->blackboard().find<SceneLights>();
  const bool attenuate = view.medium.present && media_active;
  LightingBlock block{};
  block.extinction = glm::vec4(view.medium.medium.extinction_per_m, attenuate ? 1.0f : 0.0f);
  block.sky_zenith = glm::vec4(view.sky.zenith_radiance_w_per_m2_sr, view.sky.present ? 1.0f : 0.0f);
  block.sky_horizon = glm::vec4(view.sky.horizon_radiance_w_per_m2_sr, 0.0f);
  block.flags = glm::ivec4(shadows != nullptr ? 1 : 0, 0, 0, 0);
  const auto pipeline = lighting_.pipeline;
  const auto sampler = nearest_clamp_;
  const auto compare = shadow_compare_;
  const FramebufferCache* fbs = framebuffers_.get();
  auto& data = graph_->add_pass<LightingData>(
      "scene-lighting",
      [&](graph::PassBuilder& b, LightingData& d) {
        d.gbuffer = read_gbuffer(b, gb);
        d.lights = b.read(lights.lights, graph::BufferUsage::storage_read);
        d.grid = b.read(lights.surface_grid, graph::BufferUsage::storage_read);
        if (shadows != nullptr) {
          d.shadow_depth = b.read(shadows->depth, graph::TextureUsage::sampled);
          d.shadow_records = b.read(shadows->records, graph::BufferUsage::storage_read);
        }
        d.color = b.write(b.create_texture(
            "scene-color", target_desc(desc_.width, desc_.height, graph::TextureFormat::kRGBA16F)),
            graph::TextureUsage::color_target);
        d.framebuffer = framebuffers_->request({d.color});
      },
      [pipeline, sampler, compare, fbs, camera, block](const LightingData& d, const graph::PassResources& res,
                                                        graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        begin_fullscreen(cl, fbs->get(d.framebuffer), pipeline);
        cl.push_uniforms(BRUME_UBO_CAMERA, camera);
        cl.push_uniforms(BRUME_UBO_PASS, block);
        bind_gbuffer(cl, res, d.gbuffer, sampler);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHTS, buffer_of(res.buffer(d.lights)), 0, 0, rhi::StorageAccess::read_only);
        cl.bind_storage_buffer(BRUME_SSBO_LIGHT_GRID, buffer_of(res.buffer(d.grid)), 0, 0, rhi::StorageAccess::read_only);
        if (d.shadow_depth.valid()) {
          cl.bind_texture(BRUME_TEX_SHADOW_MAPS, texture_of(res.texture(d.shadow_depth)), compare);
          cl.bind_storage_buffer(BRUME_SSBO_SHADOW_RECORDS, buffer_of(res.buffer(d.shadow_records)), 0, 0,
                                 rhi::StorageAccess::read_only);
        }
        draw_fullscreen(cl);
      });
  (void)graph_->blackboard().add(SceneColor{data.color});
}

void Renderer::add_tonemap_pass() {
  const auto pipeline = tonemap_.pipeline;
  const auto sampler = nearest_clamp_;
  const FramebufferCache* fbs = framebuffers_.get();
  const SceneColor color = *graph_->blackboard().find<SceneColor>();
  const TonemapBlock block{glm::vec4(desc_.exposure, desc_.aces ? 1.0f : 0.0f, 0.0f, 0.0f)};
  const std::uint64_t output_id = id_of(output_);
  graph_->add_pass<TonemapData>(
      "scene-tonemap",
      [&](graph::PassBuilder& b, TonemapData& d) {
        d.color = b.read(color.color, graph::TextureUsage::sampled);
        d.output = b.write(b.import_texture(
            "render-output", target_desc(desc_.width, desc_.height, graph::TextureFormat::kRGBA8), output_id),
            graph::TextureUsage::color_target);
        d.framebuffer = framebuffers_->request({d.output});
      },
      [pipeline, sampler, fbs, block](const TonemapData& d, const graph::PassResources& res,
                                      graph::ExecuteContext& ctx) {
        auto& cl = ctx.commands<rhi::CommandList>();
        begin_fullscreen(cl, fbs->get(d.framebuffer), pipeline);
        cl.push_uniforms(BRUME_UBO_PASS, block);
        cl.bind_texture(BRUME_TEX_SCENE_COLOR, texture_of(res.texture(d.color)), sampler);
        draw_fullscreen(cl);
      });
}

Status Renderer::render(const ecs::Registry& registry, const FrameView& view) { return render_frame(registry, view, nullptr); }

Status Renderer::render(const ecs::Registry& registry, const FrameView& view, const HostTargets& targets) {
  return render_frame(registry, view, &targets);
}

Status Renderer::render_frame(const ecs::Registry& registry, const FrameView& view, const HostTargets* host) {
  if (view.camera.width != desc_.width || view.camera.height != desc_.height)
    return make_error(RenderErrc::frame_view_mismatch, "Renderer::render: FrameView is {}x{} but the renderer is {}x{}", view.camera.width,
                      view.camera.height, desc_.width, desc_.height);
  // A host may fill the FrameView itself: its columns get the checks extract gives components.
  BRUME_TRY(validate_frame_view(view, scene_.meshes().size()));
  if (host != nullptr) {
    BRUME_TRY(validate_host_targets(device_, *host, desc_.width, desc_.height));
    if (!host_passes_) {
      auto passes = HostTargetPasses::create(device_);
      BRUME_TRY(passes);
      host_passes_ = std::make_unique<HostTargetPasses>(std::move(*passes));
    }
  }
  graph_->reset();
  framebuffers_->new_frame();

  CameraBlock camera{view.camera.view_proj, view.camera.inv_view_proj, glm::vec4(view.camera.position_m, 1.0f),
                     glm::vec4(static_cast<float>(desc_.width), static_cast<float>(desc_.height), view.camera.near_m,
                               view.camera.far_m)};

  // Host-target mode: the host's textures stand for the G-buffer's depth and the first SceneColor.
  graph::TextureHandle host_color;
  if (host != nullptr) {
    const auto w = desc_.width, h = desc_.height;
    const graph::TextureHandle depth =
        graph_->import_texture("host-depth", target_desc(w, h, graph::TextureFormat::kDepth32F), id_of(host->depth));
    const bool wide = device_.texture_info(host->color)->format == rhi::Format::rgba32f;
    host_color = graph_->import_texture(
        "host-color", target_desc(w, h, wide ? graph::TextureFormat::kRGBA32F : graph::TextureFormat::kRGBA16F),
        id_of(host->color));
    (void)graph_->blackboard().add(host_passes_->add_gbuffer(*graph_, *framebuffers_, depth, w, h, nearest_clamp_));
  } else {
    add_gbuffer_pass(view, camera);
  }
  BRUME_TRY(shadows_->add(*graph_, view, *framebuffers_));

  bool media_active = false;
  for (const auto& m : modules_)
    if (m.enabled && (m.module->stages() & stage_bit(Stage::media)) != 0) media_active = true;
  ModuleContext ctx{device_, jobs_, scene_, *framebuffers_, camera, linear_clamp_, nearest_clamp_, media_active};
  for (auto& m : modules_) {
    if (!m.enabled) continue;
    if (Status s = m.module->extract(registry, view); !s)
      return s.error().with_context(fmt::format("module '{}' extract", m.module->name()));
  }
  // The composition order (engine/render/README.md): the core's direct lighting opens the surfaces
  // stage; each stage's modules run in the order they were added, each composing onto SceneColor.
  add_scene_lights(view, media_active);
  if (host != nullptr) {
    (void)graph_->blackboard().add(SceneColor{host_color});
  } else {
    add_lighting_pass(view, camera, media_active);
  }
  constexpr StageMask kBeyondSurfaces = stage_bit(Stage::media) | stage_bit(Stage::clouds);
  for (const Stage stage : kStageOrder) {
    for (auto& m : modules_) {
      if (!m.enabled || (m.module->stages() & stage_bit(stage)) == 0) continue;
      // The host lit its surfaces: a module that only adds surface light needs a G-buffer it lacks.
      if (host != nullptr && stage == Stage::surfaces && (m.module->stages() & kBeyondSurfaces) == 0) continue;
      if (Status s = m.module->add_passes(*graph_, view, ctx, stage); !s)
        return s.error().with_context(fmt::format("module '{}' add_passes ({} stage)", m.module->name(), to_string(stage)));
    }
    // Surface passes add onto the host's colour in place; the later stages write new textures.
    if (host != nullptr && stage == Stage::surfaces) host_color = graph_->blackboard().find<SceneColor>()->color;
  }
  if (host != nullptr) {
    const graph::TextureHandle composed = graph_->blackboard().find<SceneColor>()->color;
    if (composed != host_color) {
      const graph::TextureHandle written =
          host_passes_->add_composite(*graph_, *framebuffers_, composed, host_color, nearest_clamp_);
      (void)graph_->blackboard().replace(SceneColor{written});
    }
    if (host->tonemap_output) add_tonemap_pass();
  } else {
    add_tonemap_pass();
  }

  BRUME_TRY(graph_->compile());
  BRUME_TRY(framebuffers_->realize(*graph_, graph_->frame()));
  backend_->begin_frame(graph_->frame(), static_cast<std::uint32_t>(graph_->execution_order().size()));
  graph_->execute({.jobs = desc_.parallel_recording ? &jobs_ : nullptr, .sink = backend_.get(), .gpu_timer = backend_.get()});
  ++frames_;
  return backend_->take_submit_status();
}

Result<std::vector<std::uint8_t>> Renderer::read_output_rgba8() const {
  auto bytes = device_.read_texture(output_);
  BRUME_TRY(bytes);
  // Texture rows start at the bottom (GL's convention, which the null device shares); images start at the top.
  const std::size_t row = std::size_t{desc_.width} * 4;
  std::vector<std::uint8_t> out(row * desc_.height);
  for (std::uint32_t y = 0; y < desc_.height; ++y)
    std::memcpy(&out[y * row], reinterpret_cast<const std::uint8_t*>(bytes->data()) + (desc_.height - 1 - y) * row, row);
  return out;
}

}  // namespace brume::render

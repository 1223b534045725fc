// ShadowPasses: the frame's shadow layout (records, layers) and the depth passes that draw it.
#include "brume/render/shadow_passes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

#include "brume/render/render_error.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/shadow_shaders.hpp"
#include "shadow_cpu_kernels.hpp"
#include "shadow_sampling.hpp"

namespace brume::render {
namespace {

struct ShadowDraw {
  ShadowDrawBlock block;
  rhi::BufferHandle vertices, indices;
  std::uint32_t index_count = 0;
};

struct ShadowFace {
  ShadowFaceBlock block;
  std::vector<std::uint32_t> draws;  // indices into the pass's draws whose bounds reach the face
  rhi::Viewport viewport;  // the face's tile
  bool clear = false;      // the first face drawn into its layer this frame clears the layer
  std::uint32_t framebuffer = 0;
};

struct ShadowPassData {
  graph::TextureHandle depth;
  graph::BufferHandle records;
  std::vector<ShadowFace> faces;
};

ShadowRecord perspective_record(const PerspectiveShadow& s, int type, int light, glm::vec3 position,
                                std::uint32_t resolution, const ShadowBias& bias) {
  ShadowRecord r{};
  for (std::size_t f = 0; f < BRUME_SHADOW_MAX_FACES; ++f) r.view_proj[f] = s.view_proj[f];
  r.light = glm::vec4(position, 0.0f);
  r.splits = glm::vec4(0.0f);
  r.texel_m = glm::vec4(s.texel_per_m, 0.0f, 0.0f, 0.0f);
  r.bias = glm::vec4(bias.normal_texels, bias.light_texels, s.near_m, s.far_m);
  r.extent = glm::vec4(static_cast<float>(resolution), 0.0f, 0.0f, 0.0f);
  r.info = glm::ivec4(light, type, static_cast<int>(s.faces), 0);
  return r;
}

// An emitter is a light's visible body (a lantern's glowing globe around its point light): it
// must not shadow the light it stands for, so emissive primitives cast no shadow.
bool casts_shadow(const PhongMaterial& m) { return !(m.emission.x > 0.0f || m.emission.y > 0.0f || m.emission.z > 0.0f); }

const char* type_name(int type) {
  return type == BRUME_SHADOW_POINT ? "point" : type == BRUME_SHADOW_SPOT ? "spot" : "directional";
}

}  // namespace

std::vector<int> shadow_indices(const FrameView& view) {
  std::vector<int> out;
  int next = 0;
  const auto column = [&](const std::vector<scene::LightShadow>& shadows) {
    for (const scene::LightShadow& s : shadows) out.push_back(s.enabled ? next++ : -1);
  };
  column(view.point_lights.shadow);
  column(view.spot_lights.shadow);
  column(view.directional_lights.shadow);
  return out;
}

ShadowLayout layout_shadows(const FrameView& view, const WorldBounds& scene, const ShadowBias& bias,
                            std::uint32_t max_resolution) {
  ShadowLayout out;
  const auto& pl = view.point_lights;
  for (std::size_t i = 0; i < pl.size(); ++i) {
    if (!pl.shadow[i].enabled) continue;
    const std::uint32_t res = std::min(pl.shadow[i].resolution, max_resolution);
    const float far = shadow_far_m(pl.position_m[i], pl.range_m[i], scene);
    out.records.push_back(perspective_record(cube_shadow(pl.position_m[i], shadow_near_m(far), far, res),
                                             BRUME_SHADOW_POINT, static_cast<int>(i), pl.position_m[i], res, bias));
  }
  const auto& sl = view.spot_lights;
  for (std::size_t i = 0; i < sl.size(); ++i) {
    if (!sl.shadow[i].enabled) continue;
    const std::uint32_t res = std::min(sl.shadow[i].resolution, max_resolution);
    const float far = shadow_far_m(sl.position_m[i], sl.range_m[i], scene);
    const float near = shadow_near_m(far);
    const PerspectiveShadow s = sl.cos_outer[i] < kSpotCubeCosOuter
                                    ? cube_shadow(sl.position_m[i], near, far, res)
                                    : spot_shadow(sl.position_m[i], sl.direction[i], sl.cos_outer[i], near, far, res);
    out.records.push_back(perspective_record(s, BRUME_SHADOW_SPOT, static_cast<int>(i), sl.position_m[i], res, bias));
  }
  const auto& dl = view.directional_lights;
  for (std::size_t i = 0; i < dl.size(); ++i) {
    if (!dl.shadow[i].enabled) continue;
    const std::uint32_t res = std::min(dl.shadow[i].resolution, max_resolution);
    const glm::vec3 dir = glm::normalize(dl.direction[i]);
    const CascadeShadow c = directional_cascades(view.camera, dir, scene, res, BRUME_SHADOW_CASCADES, kCascadeLambda);
    ShadowRecord r{};
    for (std::size_t f = 0; f < BRUME_SHADOW_MAX_FACES; ++f)
      r.view_proj[f] = f < BRUME_SHADOW_CASCADES ? c.view_proj[f] : glm::mat4(1.0f);
    r.light = glm::vec4(-dir, 1.0f);
    r.splits = glm::vec4(c.split_far_m[0], c.split_far_m[1], c.split_far_m[2], c.split_far_m[3]);
    r.texel_m = glm::vec4(c.texel_m[0], c.texel_m[1], c.texel_m[2], c.texel_m[3]);
    r.bias = glm::vec4(bias.normal_texels, bias.light_texels, 0.0f, 0.0f);
    r.extent = glm::vec4(static_cast<float>(res), 0.0f, 0.0f, 0.0f);
    r.info = glm::ivec4(static_cast<int>(i), BRUME_SHADOW_DIRECTIONAL, static_cast<int>(c.count), 0);
    out.records.push_back(r);
  }
  for (const ShadowRecord& r : out.records) out.size = std::max(out.size, static_cast<std::uint32_t>(r.extent.x));
  // Faces of resolution r tile (size / r)^2 to a layer; each resolution gets its own layers,
  // largest first, and its maps take consecutive tiles in FrameView order.
  for (std::uint32_t res = out.size; res > 0; res /= 2) {
    int tiles = 0;
    for (ShadowRecord& r : out.records) {
      if (static_cast<std::uint32_t>(r.extent.x) != res) continue;
      r.info.w = tiles;
      tiles += r.info.z;
      r.extent.y = r.extent.x / static_cast<float>(out.size);
      r.extent.z = 1.0f / static_cast<float>(out.size);
      r.extent.w = static_cast<float>(out.layers);
    }
    const std::uint32_t per_layer = (out.size / res) * (out.size / res);
    out.layers += (static_cast<std::uint32_t>(tiles) + per_layer - 1) / per_layer;
  }
  return out;
}

Result<std::unique_ptr<ShadowPasses>> ShadowPasses::create(rhi::Device& device, const GpuScene& scene) {
  auto p = std::unique_ptr<ShadowPasses>(new ShadowPasses(device));
  p->scene_ = &scene;
  auto sh = device.create_shader({.name = "scene-shadow-depth",
                                  .vertex = {shadow_shaders::shadow_depth_vert, shadow_shaders::shadow_depth_vert_files},
                                  .cpu_raster = shadow_depth_stages()});
  BRUME_TRY(sh);
  p->shader_ = *sh;
  rhi::GraphicsPipelineDesc gp;
  gp.name = "scene-shadow-depth";
  gp.shader = p->shader_;
  gp.vertex_layout.attributes[0] = {rhi::VertexFormat::float3, 0, 0};
  gp.vertex_layout.buffers[0] = {GpuScene::kVertexStride, false};
  // Both sides cast: the scenes hold open and single-sided meshes (planes, leaves).
  gp.raster.cull = rhi::CullMode::none;
  gp.depth = {.test = true, .write = true, .compare = rhi::CompareOp::less};
  gp.color_targets = 0;
  auto pipe = device.create_graphics_pipeline(gp);
  BRUME_TRY(pipe);
  p->pipeline_ = *pipe;
  auto samp = device.create_sampler({.name = "shadow-compare", .compare = true, .compare_op = rhi::CompareOp::less_equal});
  BRUME_TRY(samp);
  p->compare_sampler_ = *samp;

  auto fb_maps = device.create_texture({.name = "shadow-maps-fallback",
                                        .type = rhi::TextureType::tex2d_array,
                                        .format = rhi::Format::depth32f,
                                        .width = 1,
                                        .height = 1,
                                        .depth_or_layers = 1,
                                        .usage = rhi::TextureUsage::sampled});
  BRUME_TRY(fb_maps);
  p->fallback_maps_ = *fb_maps;
  const float one = 1.0f;
  BRUME_TRY(device.update_texture(p->fallback_maps_, {}, std::as_bytes(std::span(&one, 1))));
  const ShadowRecord none{};
  auto fb_rec = device.create_buffer({.name = "shadow-records-fallback",
                                      .size = sizeof(ShadowRecord),
                                      .usage = rhi::BufferUsage::storage,
                                      .initial_data = std::as_bytes(std::span(&none, 1))});
  BRUME_TRY(fb_rec);
  p->fallback_records_ = *fb_rec;

  return p;
}

Status ShadowPasses::set_max_resolution(std::uint32_t texels) {
  BRUME_TRY(scene::validate(scene::LightShadow{true, texels}, "ShadowPasses::set_max_resolution"));
  max_resolution_ = texels;
  return {};
}

ShadowPasses::~ShadowPasses() {
  (void)device_.destroy(pipeline_);
  (void)device_.destroy(shader_);
  (void)device_.destroy(compare_sampler_);
  (void)device_.destroy(fallback_maps_);
  (void)device_.destroy(fallback_records_);
}

// Read from the GpuScene each frame, not cached: an animated mesh (GpuScene::replace_mesh) moves
// its bounds, and a stale box would cull its shadow draws or clip its cascades.
WorldBounds ShadowPasses::mesh_bounds(std::uint32_t mesh_index) const {
  WorldBounds b;
  const auto& meshes = scene_->meshes();
  if (mesh_index < meshes.size()) {
    b.min = meshes[mesh_index].bounds_min_m;
    b.max = meshes[mesh_index].bounds_max_m;
  }
  return b;
}

WorldBounds ShadowPasses::scene_bounds(const FrameView& view) const {
  WorldBounds w;
  for (std::size_t i = 0; i < view.draws.size(); ++i) w.add_transformed(mesh_bounds(view.draws.mesh[i]), view.draws.world[i]);
  return w;
}

Status ShadowPasses::add(graph::FrameGraph& graph, const FrameView& view, FramebufferCache& framebuffers) const {
  // A host engine may fill the FrameView itself: the tiling needs validated resolutions.
  const auto check = [](const std::vector<scene::LightShadow>& column, const char* kind) -> Status {
    for (std::size_t i = 0; i < column.size(); ++i)
      if (column[i].enabled)
        if (Status s = scene::validate(column[i], kind); !s) return s.error().with_context(fmt::format("{} {}", kind, i));
    return {};
  };
  BRUME_TRY(check(view.point_lights.shadow, "PointLight"));
  BRUME_TRY(check(view.spot_lights.shadow, "SpotLight"));
  BRUME_TRY(check(view.directional_lights.shadow, "DirectionalLight"));
  const ShadowLayout layout = layout_shadows(view, scene_bounds(view), bias_, max_resolution_);
  if (layout.records.empty()) return {};
  if (layout.layers > device_.capabilities().max_array_layers)
    return make_error(RenderErrc::invalid_desc, "shadow maps: {} shadowed lights need {} array layers, the device allows {}",
                      layout.records.size(), layout.layers, device_.capabilities().max_array_layers);

  std::vector<ShadowDraw> draws;
  std::vector<WorldBounds> draw_bounds;  // world bounds of each draw's mesh
  const auto& meshes = scene_->meshes();
  for (std::size_t i = 0; i < view.draws.size(); ++i) {
    const std::uint32_t mi = view.draws.mesh[i];
    if (mi >= meshes.size()) continue;
    WorldBounds b;
    b.add_transformed(mesh_bounds(mi), view.draws.world[i]);
    for (const GpuPrimitive& p : meshes[mi].primitives)
      if (casts_shadow(p.material)) {
        draws.push_back({ShadowDrawBlock{view.draws.world[i]}, p.vertices, p.indices, p.index_count});
        draw_bounds.push_back(b);
      }
  }

  std::vector<std::byte> record_bytes(layout.records.size() * sizeof(ShadowRecord));
  std::memcpy(record_bytes.data(), layout.records.data(), record_bytes.size());
  const rhi::PipelineHandle pipeline = pipeline_;
  const FramebufferCache* fbs = &framebuffers;

  graph::TextureHandle depth;
  graph::BufferHandle records;
  std::vector<bool> layer_cleared(layout.layers, false);
  for (const int type : {BRUME_SHADOW_POINT, BRUME_SHADOW_SPOT, BRUME_SHADOW_DIRECTIONAL}) {
    const bool any = std::any_of(layout.records.begin(), layout.records.end(),
                                 [&](const ShadowRecord& r) { return r.info.y == type; });
    if (!any) continue;
    const bool first = !depth;
    const auto& data = graph.add_pass<ShadowPassData>(
        fmt::format("scene-shadow-{}", type_name(type)),
        [&](graph::PassBuilder& b, ShadowPassData& d) {
          if (first) {
            graph::TextureDesc td;
            td.dimension = graph::TextureDimension::k2DArray;
            td.width = td.height = layout.size;
            td.layers = layout.layers;
            td.format = graph::TextureFormat::kDepth32F;
            d.depth = b.write(b.create_texture("shadow-maps", td), graph::TextureUsage::depth_target);
            graph::BufferDesc bd;
            bd.size = record_bytes.size();
            d.records = b.write(b.create_buffer("shadow-records", bd), graph::BufferUsage::copy_dst);
          } else {
            // Loads the array: the earlier passes' layers stay.
            d.depth = b.write(b.read(depth, graph::TextureUsage::depth_target), graph::TextureUsage::depth_target);
          }
          for (const ShadowRecord& r : layout.records) {
            if (r.info.y != type) continue;
            for (int f = 0; f < r.info.z; ++f) {
              const ShadowTile tile = shadow_tile(r, f);
              const auto res = static_cast<std::uint32_t>(r.extent.x);
              ShadowFace face;
              face.block.view_proj = r.view_proj[f];
              face.viewport = {static_cast<std::int32_t>(tile.origin_texel.x), static_cast<std::int32_t>(tile.origin_texel.y),
                               res, res};
              face.clear = !layer_cleared[tile.layer];
              layer_cleared[tile.layer] = true;
              face.framebuffer = framebuffers.request_layers({}, {d.depth, tile.layer});
              // Each face draws only what can reach it (a cube's six faces share the draws).
              for (std::uint32_t k = 0; k < draws.size(); ++k)
                if (!outside_clip_volume(r.view_proj[f], draw_bounds[k])) face.draws.push_back(k);
              d.faces.push_back(face);
            }
          }
        },
        [pipeline, fbs, draws, bytes = first ? record_bytes : std::vector<std::byte>{}](
            const ShadowPassData& d, const graph::PassResources& res, graph::ExecuteContext& ctx) {
          auto& cl = ctx.commands<rhi::CommandList>();
          if (!bytes.empty()) cl.update_buffer(buffer_of(res.buffer(d.records)), 0, bytes);
          for (const ShadowFace& face : d.faces) {
            rhi::RenderPassDesc rp;
            rp.framebuffer = fbs->get(face.framebuffer);
            rp.depth_op = face.clear ? rhi::LoadOp::clear : rhi::LoadOp::load;
            rp.clear_depth = 1.0f;
            rp.viewport = face.viewport;
            cl.begin_render_pass(rp);
            cl.bind_pipeline(pipeline);
            cl.push_uniforms(BRUME_UBO_PASS, face.block);
            for (const std::uint32_t k : face.draws) {
              const ShadowDraw& dr = draws[k];
              cl.push_uniforms(BRUME_UBO_DRAW, dr.block);
              cl.bind_vertex_buffer(0, dr.vertices);
              cl.bind_index_buffer(dr.indices, rhi::IndexType::uint32);
              cl.draw_indexed(dr.index_count);
            }
            cl.end_render_pass();
          }
        });
    depth = data.depth;
    if (first) records = data.records;
  }
  ShadowMaps maps;
  maps.depth = depth;
  maps.records = records;
  maps.size = layout.size;
  maps.layers = layout.layers;
  maps.records_host = layout.records;
  return graph.blackboard().add(std::move(maps));
}

}  // namespace brume::render

// SslpvModule: the grid's placement and medium, the RSM faces of the lights, the four passes and the parameters.
#include "brume/sslpv/sslpv_module.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>
#include <glm/vector_relational.hpp>
#include <span>

#include "brume/base/log.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/deferred_pass.hpp"
#include "brume/render/gbuffer_surface.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/render/shadow_fit.hpp"
#include "brume/sslpv/lpv_medium.hpp"
#include "brume/sslpv/lpv_propagator.hpp"
#include "brume/sslpv/sslpv_error.hpp"
#include "brume/sslpv/sslpv_shaders.hpp"
#include "sslpv_debug_view.hpp"
#include "sslpv_density_medium.hpp"
#include "sslpv_kernels.hpp"

namespace brume::sslpv {
namespace {

constexpr std::string_view kEnabled = "sslpv.enabled";
constexpr std::string_view kSteps = "sslpv.steps";
constexpr std::string_view kSkip = "sslpv.skip";
constexpr std::string_view kResolution = "sslpv.resolution";
constexpr std::string_view kRsmResolution = "sslpv.rsm_resolution";
constexpr std::string_view kDebugView = "sslpv.debug_view";
// sslpv.debug_view's choices; debug_view_ indexes them (the pass reads debug_view_ - 1 as its view).
constexpr std::array<std::string_view, 5> kDebugViews = {"full", "grid", "cells", "flux", "sh_lobes"};
constexpr std::string_view kRemoveExiting = "sslpv.remove_exiting";
constexpr std::string_view kExitReadout = "sslpv.exit_readout";

// A single perspective face covers the target's bounding sphere up to this half-angle; a light
// nearer than that gets six 90-degree faces.
constexpr float kMaxFaceHalfAngle = 1.05f;  // 60 degrees

std::uint32_t groups_for(std::size_t cells) {
  return static_cast<std::uint32_t>((cells + SSLPV_LOCAL_SIZE - 1) / SSLPV_LOCAL_SIZE);
}

glm::vec3 up_for(glm::vec3 dir) { return std::fabs(dir.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0); }

// One perspective face from `eye` along `dir` with half-angle tangent t, depth range [near, far].
RsmFaceBlock perspective_face(glm::vec3 eye, glm::vec3 dir, float t, float near_m, float far_m) {
  RsmFaceBlock f{};
  const glm::mat4 view = glm::lookAt(eye, eye + dir, up_for(dir));
  const glm::mat4 proj = glm::perspective(2.0f * std::atan(t), 1.0f, near_m, far_m);
  f.view_proj = proj * view;
  f.frame.y = t;
  return f;
}

struct LitBox {
  render::WorldBounds box;
  int material = -1;  // GpuScene translucent material of the first translucent draw in the grid
  render::WorldBounds material_box;  // that draw's world box (a density grid's extent)
};

bool overlaps(const render::WorldBounds& a, const render::WorldBounds& b) {
  return a.min.x <= b.max.x && a.max.x >= b.min.x && a.min.y <= b.max.y && a.max.y >= b.min.y && a.min.z <= b.max.z &&
         a.max.z >= b.min.z;
}

render::WorldBounds mesh_world_bounds(const render::GpuMesh& m, const glm::mat4& world) {
  render::WorldBounds local, out;
  if (m.bounds_min_m.x > m.bounds_max_m.x) return out;
  local.add(m.bounds_min_m);
  local.add(m.bounds_max_m);
  out.add_transformed(local, world);
  return out;
}

// The faces of the lights that reach the target sphere (centre c, radius r), the brightest at the
// sphere first: with more lights than SSLPV_MAX_FACES faces (a village's lanterns), the ones left out
// are the dimmest there, not the last ones listed. Ties keep FrameView order (deterministic).
std::vector<RsmFaceBlock> light_faces(const render::FrameView& view, glm::vec3 c, float r, std::uint32_t texels) {
  struct Candidate {
    float irradiance;  // the largest channel's, at the sphere's nearest point (W/m^2)
    std::vector<RsmFaceBlock> faces;
  };
  std::vector<Candidate> candidates;
  const auto push = [&](std::vector<RsmFaceBlock> fs, float irradiance) {
    candidates.push_back({irradiance, std::move(fs)});
  };
  const auto point_like = [&](glm::vec3 pos, glm::vec3 intensity, float range, int type, glm::vec3 axis, float cos_outer,
                              float cos_inner) {
    const glm::vec3 to_c = c - pos;
    const float d = glm::length(to_c);
    if (range > 0.0f && d - r > range) return;
    std::vector<RsmFaceBlock> fs;
    const float far_m = (d + r) * 1.01f;
    if (d > r && std::asin(std::min(1.0f, r / d)) < kMaxFaceHalfAngle) {
      const glm::vec3 dir = to_c / d;
      if (type == SSLPV_LIGHT_SPOT) {
        const float cone = std::acos(std::clamp(cos_outer, -1.0f, 1.0f));
        const float to_axis = std::acos(std::clamp(glm::dot(dir, axis), -1.0f, 1.0f));
        if (to_axis - std::asin(r / d) > cone) return;
      }
      const float t = std::tan(std::asin(r / d)) * 1.02f;
      fs.push_back(perspective_face(pos, dir, t, std::max((d - r) * 0.5f, 1e-3f * d), far_m));
    } else {
      const glm::vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const glm::vec3& dir : dirs) fs.push_back(perspective_face(pos, dir, 1.0f, std::max(1e-3f, 1e-3f * far_m), far_m));
    }
    for (RsmFaceBlock& f : fs) {
      f.light = glm::vec4(pos, static_cast<float>(type));
      f.intensity = glm::vec4(intensity, range);
      f.spot = glm::vec4(axis, cos_outer);
      f.frame.x = cos_inner;
    }
    const float nearest = std::max(d - r, 0.1f * r);
    push(std::move(fs), std::max({intensity.x, intensity.y, intensity.z}) / (nearest * nearest));
  };
  const auto& pl = view.point_lights;
  for (std::size_t i = 0; i < pl.size(); ++i)
    point_like(pl.position_m[i], pl.intensity_w_per_sr[i], pl.range_m[i], SSLPV_LIGHT_POINT, glm::vec3(0, 0, 1), -1.0f, 1.0f);
  const auto& sl = view.spot_lights;
  for (std::size_t i = 0; i < sl.size(); ++i)
    point_like(sl.position_m[i], sl.intensity_w_per_sr[i], sl.range_m[i], SSLPV_LIGHT_SPOT, glm::normalize(sl.direction[i]),
               sl.cos_outer[i], sl.cos_inner[i]);
  const auto& dl = view.directional_lights;
  for (std::size_t i = 0; i < dl.size(); ++i) {
    const glm::vec3 dir = glm::normalize(dl.direction[i]);
    RsmFaceBlock f{};
    const glm::vec3 eye = c - dir * (2.0f * r);
    const glm::mat4 v = glm::lookAt(eye, c, up_for(dir));
    f.view_proj = glm::ortho(-r, r, -r, r, 0.5f * r, 3.5f * r) * v;
    f.light = glm::vec4(dir, static_cast<float>(SSLPV_LIGHT_DIRECTIONAL));
    f.intensity = glm::vec4(dl.irradiance_w_per_m2[i], 0.0f);
    const float side = 2.0f * r / static_cast<float>(texels);
    f.frame.y = side * side;
    const glm::vec3 e = dl.irradiance_w_per_m2[i];
    push({f}, std::max({e.x, e.y, e.z}));
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.irradiance > b.irradiance; });
  std::vector<RsmFaceBlock> faces;
  std::size_t dropped = 0;
  for (Candidate& cand : candidates) {
    if (faces.size() + cand.faces.size() > SSLPV_MAX_FACES) {
      ++dropped;
      continue;
    }
    for (RsmFaceBlock& f : cand.faces) {
      f.frame.z = static_cast<float>(texels);
      faces.push_back(f);
    }
  }
  if (dropped > 0) {
    BRUME_LOG_WARN("sslpv: {} lights reach the volume, {} left out for want of RSM faces (at most {}); the brightest there are kept",
                   candidates.size(), dropped, SSLPV_MAX_FACES);
  }
  return faces;
}

struct RsmDraw {
  RsmDrawBlock block;
  rhi::BufferHandle vertices, indices;
  std::uint32_t index_count = 0;
  render::WorldBounds bounds;
};

struct RsmPassData {
  graph::TextureHandle position, normal, flux, depth;
  std::vector<std::uint32_t> framebuffers;
};
struct InjectPassData {
  graph::TextureHandle position, normal, flux;
  graph::BufferHandle grid;
};
struct PropagatePassData {
  graph::BufferHandle grid;
};

}  // namespace

struct SslpvModule::Gpu {
  rhi::Device* device = nullptr;
  rhi::ShaderHandle rsm_shader, inject_shader, propagate_shader, resolve_shader;
  rhi::PipelineHandle rsm_pipeline, inject_pipeline, propagate_pipeline, resolve_pipeline;
  render::DeferredPass render_pass;
  render::DeferredPass debug_pass;  // sslpv.debug_view cells | flux | sh_lobes
  rhi::BufferHandle grid;
  std::array<rhi::TextureHandle, 3> accum{};
  GridDims dims{};
  std::array<SideTransfer, 6> sides{};

  void release_grid() {
    if (device == nullptr) return;
    (void)device->destroy(grid);
    for (auto& t : accum) (void)device->destroy(t);
    grid = {};
    accum = {};
    dims = {};
  }
  ~Gpu() {
    if (device == nullptr) return;
    release_grid();
    for (auto p : {rsm_pipeline, inject_pipeline, propagate_pipeline, resolve_pipeline}) (void)device->destroy(p);
    for (auto s : {rsm_shader, inject_shader, propagate_shader, resolve_shader}) (void)device->destroy(s);
  }
};

SslpvModule::SslpvModule() = default;
SslpvModule::~SslpvModule() = default;

rhi::BufferHandle SslpvModule::grid_buffer() const { return gpu_ ? gpu_->grid : rhi::BufferHandle{}; }

Status SslpvModule::init(render::ModuleContext& ctx) {
  gpu_ = std::make_unique<Gpu>();
  gpu_->device = &ctx.device;
  rhi::Device& dev = ctx.device;
  // The sparse transfers of the CPU core, checked there against the dense matrices.
  auto medium = LpvMedium::homogeneous({1, 1, 1}, {}, 1.0);
  BRUME_TRY(medium);
  auto prop = LpvPropagator::create(std::move(*medium));
  BRUME_TRY(prop);
  gpu_->sides = prop->transfers();

  auto rsm = dev.create_shader({.name = "sslpv-rsm",
                                .vertex = {shaders::sslpv_rsm_vert, shaders::sslpv_rsm_vert_files},
                                .fragment = {shaders::sslpv_rsm_frag, shaders::sslpv_rsm_frag_files},
                                .cpu_raster = rsm_stages()});
  BRUME_TRY(rsm);
  gpu_->rsm_shader = *rsm;
  rhi::GraphicsPipelineDesc gp;
  gp.name = "sslpv-rsm";
  gp.shader = gpu_->rsm_shader;
  gp.vertex_layout.attributes[0] = {rhi::VertexFormat::float3, 0, 0};
  gp.vertex_layout.attributes[1] = {rhi::VertexFormat::float3, 0, 12};
  gp.vertex_layout.buffers[0] = {render::GpuScene::kVertexStride, false};
  // Both sides: the scenes hold open meshes; the injection drops texels lit from behind.
  gp.raster.cull = rhi::CullMode::none;
  gp.depth = {.test = true, .write = true, .compare = rhi::CompareOp::less};
  gp.color_targets = 3;
  auto rp = dev.create_graphics_pipeline(gp);
  BRUME_TRY(rp);
  gpu_->rsm_pipeline = *rp;

  const auto compute = [&](std::string_view name, rhi::StageSource src, rhi::CpuKernel k, rhi::ShaderHandle& sh,
                           rhi::PipelineHandle& pipe) -> Status {
    auto s = dev.create_shader(
        {.name = name, .compute = src, .local_size = {SSLPV_LOCAL_SIZE, 1, 1}, .cpu_kernel = std::move(k)});
    BRUME_TRY(s);
    sh = *s;
    auto p = dev.create_compute_pipeline({.name = name, .shader = sh});
    BRUME_TRY(p);
    pipe = *p;
    return {};
  };
  BRUME_TRY(compute("sslpv-inject", {shaders::sslpv_inject_comp, shaders::sslpv_inject_comp_files}, inject_kernel(),
                    gpu_->inject_shader, gpu_->inject_pipeline));
  BRUME_TRY(compute("sslpv-propagate", {shaders::sslpv_propagate_comp, shaders::sslpv_propagate_comp_files},
                    propagate_kernel(), gpu_->propagate_shader, gpu_->propagate_pipeline));
  BRUME_TRY(compute("sslpv-resolve-grid", {shaders::sslpv_resolve_comp, shaders::sslpv_resolve_comp_files},
                    resolve_kernel(), gpu_->resolve_shader, gpu_->resolve_pipeline));

  render::DeferredPassDesc d;
  d.name = "sslpv-render";
  d.fragment = {shaders::sslpv_render_frag, shaders::sslpv_render_frag_files};
  d.cpu_fragment = render_kernel();
  d.compose = render::DeferredCompose::add_to_scene_color;
  auto pass = render::DeferredPass::create(dev, d);
  BRUME_TRY(pass);
  gpu_->render_pass = std::move(*pass);

  render::DeferredPassDesc dd;
  dd.name = "sslpv-debug";
  dd.fragment = {shaders::sslpv_debug_frag, shaders::sslpv_debug_frag_files};
  dd.cpu_fragment = debug_kernel();
  dd.output_name = "sslpv-debug-scene-color";
  dd.compose = render::DeferredCompose::over_scene_color;
  auto debug = render::DeferredPass::create(dev, dd);
  BRUME_TRY(debug);
  gpu_->debug_pass = std::move(*debug);
  return {};
}

Status SslpvModule::ensure_grid(render::ModuleContext& ctx, GridDims d) {
  if (gpu_->grid.valid() && gpu_->dims.nx == d.nx && gpu_->dims.ny == d.ny && gpu_->dims.nz == d.nz) return {};
  gpu_->release_grid();
  const std::size_t pc = std::size_t{d.nx + 2} * (d.ny + 2) * (d.nz + 2);
  // Zero-filled: the border cells stay zero (nothing flows back from outside the grid).
  auto buf = ctx.device.create_buffer(
      {.name = "sslpv-grids", .size = pc * SSLPV_ARRAYS * sizeof(float), .usage = rhi::BufferUsage::storage});
  BRUME_TRY(buf);
  gpu_->grid = *buf;
  const char* names[3] = {"sslpv-accum-r", "sslpv-accum-g", "sslpv-accum-b"};
  for (int c = 0; c < 3; ++c) {
    auto t = ctx.device.create_texture({.name = names[c],
                                        .type = rhi::TextureType::tex3d,
                                        .format = rhi::Format::rgba32f,
                                        .width = d.nx,
                                        .height = d.ny,
                                        .depth_or_layers = d.nz,
                                        .usage = rhi::TextureUsage::sampled | rhi::TextureUsage::storage});
    if (!t) {
      gpu_->release_grid();
      return t.error();
    }
    gpu_->accum[static_cast<std::size_t>(c)] = *t;
  }
  gpu_->dims = d;
  return {};
}

Status SslpvModule::extract(const ecs::Registry& registry, const render::FrameView& view) {
  (void)view;
  volume_.reset();
  Status st{};
  registry.view<const scene::LpvVolume>().each([&](ecs::Entity, const scene::LpvVolume& v) {
    if (volume_ || !st) return;
    if (Status s = scene::validate(v); !s) {
      st = s;
      return;
    }
    volume_ = v;
  });
  return st;
}

Status SslpvModule::add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                               render::Stage stage) {
  info_ = {};
  if (stage != render::Stage::surfaces || !enabled_ || !volume_) return {};
  const scene::LpvVolume& vol = *volume_;

  // Cubic cells of the largest per-axis width.
  std::uint32_t per_axis[3];
  float cell = 0.0f;
  for (int a = 0; a < 3; ++a) {
    per_axis[a] = resolution_ > 0 ? static_cast<std::uint32_t>(resolution_) : vol.resolution[a];
    cell = std::max(cell, (vol.bounds_max_m[a] - vol.bounds_min_m[a]) / static_cast<float>(per_axis[a]));
  }
  const GridDims dims{per_axis[0], per_axis[1], per_axis[2]};
  BRUME_TRY(validate_dims(dims, "SslpvModule"));
  glm::vec3 origin = vol.bounds_min_m;
  if (vol.bounds_mode == scene::LpvBoundsMode::follow) {
    // This frame's box of the translucent draws that meet the volume's region; the grid centred on
    // it with follow_margin_cells empty cells at least on each side.
    render::WorldBounds region, followed;
    region.add(vol.bounds_min_m);
    region.add(vol.bounds_max_m);
    const auto& fm = ctx.scene.meshes();
    const auto nmat = ctx.scene.translucent_materials().size();
    for (std::size_t i = 0; i < view.draws.size(); ++i) {
      const std::uint32_t mi = view.draws.mesh[i];
      if (mi >= fm.size()) continue;
      bool translucent = false;
      for (const render::GpuPrimitive& p : fm[mi].primitives)
        translucent = translucent || (p.translucent >= 0 && static_cast<std::size_t>(p.translucent) < nmat);
      if (!translucent) continue;
      const render::WorldBounds wb = mesh_world_bounds(fm[mi], view.draws.world[i]);
      if (overlaps(wb, region)) followed.add(wb);
    }
    if (followed.empty()) return {};
    const std::uint32_t m = vol.follow_margin_cells;
    cell = 0.0f;
    for (int a = 0; a < 3; ++a) {
      if (2 * m >= per_axis[a])
        return make_error(SslpvErrc::bad_grid, "sslpv.resolution = {} leaves no cells inside follow_margin_cells = {}",
                          per_axis[a], m);
      cell = std::max(cell, (followed.max[a] - followed.min[a]) / static_cast<float>(per_axis[a] - 2 * m));
    }
    // Cell widths on a lattice of powers of 2^(1/4), origins on multiples of the cell: an object
    // that moves shifts its grid by whole cells and one that deforms a little keeps its cells, so
    // the grid does not resample the light every frame (a flicker source).
    cell = std::exp2(std::ceil(4.0f * std::log2(std::max(cell, 1e-6f))) / 4.0f);
    const glm::vec3 centre = 0.5f * (followed.min + followed.max);
    origin = cell * glm::floor(centre / cell + 0.5f) - cell * glm::vec3(dims.nx / 2, dims.ny / 2, dims.nz / 2);
  }
  render::WorldBounds grid_box;
  grid_box.add(origin);
  grid_box.add(origin + cell * glm::vec3(dims.nx, dims.ny, dims.nz));

  // The draws (all occlude), the translucent ones inside the grid (the lit box), the medium.
  const auto& meshes = ctx.scene.meshes();
  const auto& materials = ctx.scene.translucent_materials();
  std::vector<RsmDraw> draws;
  LitBox lit;
  std::vector<render::WorldBounds> object_boxes;  // the translucent draws' world boxes, clipped to the grid
  for (std::size_t i = 0; i < view.draws.size(); ++i) {
    const std::uint32_t mi = view.draws.mesh[i];
    if (mi >= meshes.size()) continue;
    const glm::mat4& world = view.draws.world[i];
    const render::WorldBounds wb = mesh_world_bounds(meshes[mi], world);
    const glm::mat4 normal_matrix = glm::transpose(glm::inverse(world));
    for (const render::GpuPrimitive& p : meshes[mi].primitives) {
      const glm::vec3 e = p.material.emission;
      if (e.x > 0.0f || e.y > 0.0f || e.z > 0.0f) continue;  // a light's visible body does not block it
      const bool translucent = p.translucent >= 0 && static_cast<std::size_t>(p.translucent) < materials.size();
      RsmDraw d;
      d.block.model = world;
      d.block.normal_matrix = normal_matrix;
      d.block.params = glm::vec4(translucent ? 1.0f : 0.0f,
                                 translucent ? materials[static_cast<std::size_t>(p.translucent)].params.ior : 1.0f, 0, 0);
      d.vertices = p.vertices;
      d.indices = p.indices;
      d.index_count = p.index_count;
      d.bounds = wb;
      draws.push_back(d);
      if (translucent && overlaps(wb, grid_box)) {
        render::WorldBounds clipped;
        clipped.add(glm::max(wb.min, grid_box.min));
        clipped.add(glm::min(wb.max, grid_box.max));
        lit.box.add(clipped);
        object_boxes.push_back(clipped);
        if (lit.material < 0) {
          lit.material = p.translucent;
          lit.material_box = wb;
        }
      }
    }
  }
  if (lit.material < 0) return {};
  const glm::vec3 centre = 0.5f * (lit.box.min + lit.box.max);
  const float radius = std::max(0.5f * glm::length(lit.box.max - lit.box.min), 0.5f * cell);
  const auto texels = static_cast<std::uint32_t>(rsm_resolution_);
  const std::vector<RsmFaceBlock> faces = light_faces(view, centre, radius, texels);
  if (faces.empty()) return {};

  BRUME_TRY(ensure_grid(ctx, dims));
  const scene::TranslucentMaterial& mat = materials[static_cast<std::size_t>(lit.material)].params;
  const std::size_t pc = std::size_t{dims.nx + 2} * (dims.ny + 2) * (dims.nz + 2);
  std::vector<float> medium(6 * pc);
  // The object's occupancy for remove_exiting: cells that overlap a translucent draw's world box
  // (the meshes live on the device; their boxes are what the CPU has each frame). Overlap, not the
  // cell's centre: the injection puts a surface point's light into the cell holding it, which may
  // be mostly outside the object, and that light must still propagate.
  std::vector<std::uint8_t> occupancy;
  if (remove_exiting_) {
    occupancy.assign(dims.cells(), 0);
    std::size_t i = 0;
    for (std::uint32_t z = 0; z < dims.nz; ++z)
      for (std::uint32_t y = 0; y < dims.ny; ++y)
        for (std::uint32_t x = 0; x < dims.nx; ++x, ++i) {
          const glm::vec3 c0 = origin + cell * glm::vec3(x, y, z), c1 = c0 + cell;
          for (const render::WorldBounds& b : object_boxes)
            if (glm::all(glm::lessThan(c0, b.max)) && glm::all(glm::greaterThan(c1, b.min))) {
              occupancy[i] = 1;
              break;
            }
        }
  }
  // A material with a density grid scales sigma_a and sigma_s' per cell (the grid over its object's box).
  const scene::DensityGrid& density = materials[static_cast<std::size_t>(lit.material)].density;
  const std::vector<double> scale =
      density.values.empty() ? std::vector<double>{}
                             : density_scale_per_cell(density, lit.material_box.min, lit.material_box.max, origin, cell, dims);
  for (int c = 0; c < 3; ++c) {
    const double sa = mat.sigma_a_per_m[c], ss = mat.sigma_s_reduced_per_m[c];
    const double s = 1.0 - std::exp(-ss * static_cast<double>(cell));
    Result<LpvMedium> m = LpvMedium::homogeneous(dims, {.sigma_t = sa, .sigma_s_prime = s, .g = 0.0}, static_cast<double>(cell));
    if (!scale.empty()) {
      std::vector<double> sigma_t(scale.size()), s_prime(scale.size()), g(scale.size(), 0.0);
      for (std::size_t i = 0; i < scale.size(); ++i) {
        sigma_t[i] = sa * scale[i];
        s_prime[i] = 1.0 - std::exp(-ss * scale[i] * static_cast<double>(cell));
      }
      m = LpvMedium::heterogeneous(dims, sigma_t, s_prime, g, static_cast<double>(cell));
    }
    if (!m) return m.error().with_context(fmt::format("sslpv: the medium of translucent material {}", lit.material));
    if (remove_exiting_) BRUME_TRY(m->remove_outside(occupancy));
    std::memcpy(medium.data() + static_cast<std::size_t>(c) * pc, m->band0(), pc * sizeof(float));
    std::memcpy(medium.data() + static_cast<std::size_t>(3 + c) * pc, m->band1(), pc * sizeof(float));
  }
  BRUME_TRY(ctx.device.update_buffer(gpu_->grid, SSLPV_GRID_MEDIUM * pc * sizeof(float), std::as_bytes(std::span(medium))));

  const std::uint32_t steps = steps_ > 0 ? static_cast<std::uint32_t>(steps_) : vol.propagation_iterations;
  const auto skip = static_cast<std::uint32_t>(skip_);
  const auto nf = static_cast<std::uint32_t>(faces.size());

  // sslpv-rsm
  const rhi::PipelineHandle rsm_pipe = gpu_->rsm_pipeline;
  const render::FramebufferCache* fbs = &ctx.framebuffers;
  std::vector<std::vector<std::uint32_t>> face_draws(nf);
  for (std::uint32_t f = 0; f < nf; ++f)
    for (std::uint32_t k = 0; k < draws.size(); ++k)
      if (!render::outside_clip_volume(faces[f].view_proj, draws[k].bounds)) face_draws[f].push_back(k);
  const auto& rsm = graph.add_pass<RsmPassData>(
      "sslpv-rsm",
      [&](graph::PassBuilder& b, RsmPassData& d) {
        graph::TextureDesc td;
        td.dimension = graph::TextureDimension::k2DArray;
        td.width = td.height = texels;
        td.layers = nf;
        td.format = graph::TextureFormat::kRGBA32F;
        d.position = b.write(b.create_texture("sslpv-rsm-position", td), graph::TextureUsage::color_target);
        d.normal = b.write(b.create_texture("sslpv-rsm-normal", td), graph::TextureUsage::color_target);
        d.flux = b.write(b.create_texture("sslpv-rsm-flux", td), graph::TextureUsage::color_target);
        td.format = graph::TextureFormat::kDepth32F;
        d.depth = b.write(b.create_texture("sslpv-rsm-depth", td), graph::TextureUsage::depth_target);
        for (std::uint32_t f = 0; f < nf; ++f)
          d.framebuffers.push_back(
              ctx.framebuffers.request_layers({{d.position, f}, {d.normal, f}, {d.flux, f}}, {d.depth, f}));
      },
      [rsm_pipe, fbs, draws, faces, face_draws, texels](const RsmPassData& d, const graph::PassResources&,
                                                         graph::ExecuteContext& ec) {
        auto& cl = ec.commands<rhi::CommandList>();
        for (std::size_t f = 0; f < faces.size(); ++f) {
          rhi::RenderPassDesc rp;
          rp.framebuffer = fbs->get(d.framebuffers[f]);
          for (std::size_t c = 0; c < 3; ++c) rp.colors[c] = {rhi::LoadOp::clear, {0.0f, 0.0f, 0.0f, 0.0f}};
          rp.depth_op = rhi::LoadOp::clear;
          rp.clear_depth = 1.0f;
          rp.viewport = {0, 0, texels, texels};
          cl.begin_render_pass(rp);
          cl.bind_pipeline(rsm_pipe);
          cl.push_uniforms(BRUME_UBO_PASS, faces[f]);
          for (const std::uint32_t k : face_draws[f]) {
            const RsmDraw& dr = draws[k];
            cl.push_uniforms(BRUME_UBO_DRAW, dr.block);
            cl.bind_vertex_buffer(0, dr.vertices);
            cl.bind_index_buffer(dr.indices, rhi::IndexType::uint32);
            cl.draw_indexed(dr.index_count);
          }
          cl.end_render_pass();
        }
      });

  BRUME_TRY(graph.blackboard().add(SslpvRsmMaps{rsm.position, rsm.normal, rsm.flux}));

  // sslpv-inject
  InjectBlock ib{};
  ib.dims = glm::uvec4(dims.nx, dims.ny, dims.nz, nf);
  ib.origin = glm::vec4(origin, cell);
  ib.rsm = glm::uvec4(texels, skip == 0 ? 1u : 0u, 0u, 0u);
  for (int a = 0; a < 3; ++a) {
    const float lo = std::floor((lit.box.min[a] - origin[a]) / cell), hi = std::floor((lit.box.max[a] - origin[a]) / cell);
    const float n = static_cast<float>(a == 0 ? dims.nx : a == 1 ? dims.ny : dims.nz);
    // One cell of margin: an interpolated texel position may round past its mesh's bounds.
    ib.cell_lo[a] = static_cast<std::uint32_t>(std::clamp(lo - 1.0f, 0.0f, n));
    ib.cell_hi[a] = static_cast<std::uint32_t>(std::clamp(hi + 2.0f, 0.0f, n));
  }
  for (std::uint32_t f = 0; f < nf; ++f) {
    ib.view_proj[f] = faces[f].view_proj;
    ib.light[f] = faces[f].light;
  }
  const std::uint64_t grid_bytes = pc * SSLPV_ARRAYS * sizeof(float);
  const rhi::BufferHandle grid_buf = gpu_->grid;
  const rhi::PipelineHandle inject_pipe = gpu_->inject_pipeline;
  const rhi::SamplerHandle nearest = ctx.nearest_clamp;
  const std::uint32_t groups = groups_for(dims.cells());
  const auto& inj = graph.add_pass<InjectPassData>(
      "sslpv-inject",
      [&](graph::PassBuilder& b, InjectPassData& d) {
        d.position = b.read(rsm.position, graph::TextureUsage::sampled);
        d.normal = b.read(rsm.normal, graph::TextureUsage::sampled);
        d.flux = b.read(rsm.flux, graph::TextureUsage::sampled);
        graph::BufferDesc bd;
        bd.size = grid_bytes;
        d.grid = b.write(b.import_buffer("sslpv-grids", bd, render::id_of(grid_buf)),
                         graph::BufferUsage::storage_read | graph::BufferUsage::storage_write);
      },
      [ib, inject_pipe, nearest, groups](const InjectPassData& d, const graph::PassResources& res,
                                         graph::ExecuteContext& ec) {
        auto& cl = ec.commands<rhi::CommandList>();
        cl.bind_pipeline(inject_pipe);
        cl.push_uniforms(BRUME_UBO_PASS, ib);
        cl.bind_storage_buffer(SSLPV_SSBO_GRIDS, render::buffer_of(res.buffer(d.grid)));
        cl.bind_texture(SSLPV_TEX_RSM_POSITION, render::texture_of(res.texture(d.position)), nearest);
        cl.bind_texture(SSLPV_TEX_RSM_NORMAL, render::texture_of(res.texture(d.normal)), nearest);
        cl.bind_texture(SSLPV_TEX_RSM_FLUX, render::texture_of(res.texture(d.flux)), nearest);
        cl.dispatch(groups);
      });

  // sslpv-propagate (+ the accumulation into the 3-D textures)
  std::vector<PropagateBlock> step_blocks(steps);
  for (std::uint32_t s = 0; s < steps; ++s) {
    PropagateBlock& pb = step_blocks[s];
    pb.dims = glm::uvec4(dims.nx, dims.ny, dims.nz, s + 1 >= skip ? 1u : 0u);
    pb.bases = glm::uvec4(s % 2 == 0 ? SSLPV_GRID_A : SSLPV_GRID_B, s % 2 == 0 ? SSLPV_GRID_B : SSLPV_GRID_A,
                          SSLPV_GRID_ACCUM, SSLPV_GRID_MEDIUM);
    for (std::size_t k = 0; k < 6; ++k) {
      const SideTransfer& t = gpu_->sides[k];
      pb.sides[2 * k] = glm::vec4(t.m00, t.m0a, t.ma0, t.maa);
      pb.sides[2 * k + 1] = glm::vec4(t.mbb, static_cast<float>(t.axis_index), 0.0f, 0.0f);
    }
  }
  const CrossingScales cs = crossing_scales(gpu_->sides[0]);
  const ResolveBlock rb{glm::uvec4(dims.nx, dims.ny, dims.nz, crossing_readout_ ? 1u : 0u),
                        glm::vec4(cs.band0, cs.band1, 0.0f, 0.0f)};
  const rhi::PipelineHandle prop_pipe = gpu_->propagate_pipeline, resolve_pipe = gpu_->resolve_pipeline;
  const std::array<rhi::TextureHandle, 3> accum = gpu_->accum;
  graph.add_pass<PropagatePassData>(
      "sslpv-propagate",
      [&](graph::PassBuilder& b, PropagatePassData& d) {
        d.grid = b.write(b.read(inj.grid, graph::BufferUsage::storage_read),
                         graph::BufferUsage::storage_read | graph::BufferUsage::storage_write);
      },
      [step_blocks, rb, prop_pipe, resolve_pipe, accum, groups](const PropagatePassData& d, const graph::PassResources& res,
                                                               graph::ExecuteContext& ec) {
        auto& cl = ec.commands<rhi::CommandList>();
        const rhi::BufferHandle g = render::buffer_of(res.buffer(d.grid));
        cl.bind_pipeline(prop_pipe);
        cl.bind_storage_buffer(SSLPV_SSBO_GRIDS, g);
        for (const PropagateBlock& pb : step_blocks) {
          cl.push_uniforms(BRUME_UBO_PASS, pb);
          cl.dispatch(groups);
          cl.barrier(rhi::BarrierFlags::storage_buffer);
        }
        cl.bind_pipeline(resolve_pipe);
        cl.bind_storage_buffer(SSLPV_SSBO_GRIDS, g);
        cl.push_uniforms(BRUME_UBO_PASS, rb);
        for (std::uint32_t c = 0; c < 3; ++c)
          cl.bind_image(SSLPV_IMG_ACCUM_FIRST + c, accum[c], 0, rhi::StorageAccess::write_only);
        cl.dispatch(groups);
        // sslpv-render imports the textures itself: the graph does not see this store.
        cl.barrier(rhi::BarrierFlags::texture_fetch | rhi::BarrierFlags::image);
      });

  // sslpv-render
  RenderBlock block{};
  block.origin = glm::vec4(origin, cell);
  block.dims = glm::vec4(static_cast<float>(dims.nx), static_cast<float>(dims.ny), static_cast<float>(dims.nz),
                         debug_view_ == 1 ? 1.0f : 0.0f);
  for (std::size_t i = 0; i < SSLPV_MAX_ETAS; ++i)
    block.eta[i / 4][static_cast<int>(i % 4)] = i < materials.size() ? materials[i].params.ior : mat.ior;
  const render::DeferredInput inputs[] = {{"sslpv-accum-r", accum[0], ctx.linear_clamp},
                                          {"sslpv-accum-g", accum[1], ctx.linear_clamp},
                                          {"sslpv-accum-b", accum[2], ctx.linear_clamp}};
  auto out = gpu_->render_pass.add(graph, view, ctx, inputs, block);
  BRUME_TRY(out);
  if (debug_view_ >= 2) {
    // cells | flux | sh_lobes: the surfaces in the grid show the grid instead of their shading.
    const DebugBlock db{glm::vec4(origin, cell), glm::vec4(static_cast<float>(dims.nx), static_cast<float>(dims.ny),
                                                           static_cast<float>(dims.nz), static_cast<float>(debug_view_ - 1))};
    auto dbg = gpu_->debug_pass.add(graph, view, ctx, inputs, db);
    BRUME_TRY(dbg);
  }

  info_.active = true;
  info_.dims = dims;
  info_.origin_m = origin;
  info_.cell_m = cell;
  info_.faces = nf;
  info_.steps = steps;
  info_.skip = skip;
  info_.rsm_texels = texels;
  info_.face_blocks = faces;
  return {};
}

std::vector<render::ParameterInfo> SslpvModule::parameter_infos() const {
  using Kind = render::ParameterInfo::Kind;
  return {
      {std::string(kEnabled), Kind::boolean, 0, 0, {}, "subsurface light of translucent objects inside an LpvVolume"},
      {std::string(kSteps), Kind::integer, 0, 256, {}, "propagation steps; 0 = the LpvVolume's propagation_iterations"},
      {std::string(kSkip), Kind::integer, 0, 16, {}, "the first grids left out of the accumulation (the paper: 2)"},
      {std::string(kResolution), Kind::integer, 0, 128, {}, "cells per axis; 0 = the LpvVolume's resolution"},
      {std::string(kRsmResolution), Kind::integer, 16, 512, {}, "texels per side of each reflective shadow map face"},
      {std::string(kDebugView), Kind::choice, 0, 0, {kDebugViews.begin(), kDebugViews.end()},
       "on every surface in the grid: grid, the accumulated cell's exit factor without Fresnel (added); cells, a "
       "colour per cell, dim where it holds no light; flux, 2 sqrt(pi) c00 / dx^2; sh_lobes, the band-1 direction "
       "d as 0.5 + 0.5 d"},
      {std::string(kRemoveExiting), Kind::boolean, 0, 0, {},
       "light reaching a cell outside the translucent objects' boxes is not propagated further (the paper's Fig. 8 "
       "over-dissipation)"},
      {std::string(kExitReadout), Kind::choice, 0, 0, {"hemisphere", "crossing"},
       "hemisphere: the paper's accumulated intensity over the outward hemisphere; crossing: exit radiance from "
       "the light that crosses a cell face toward the normal (each leaving packet counted once; use with skip 0)"},
  };
}

std::string SslpvModule::parameter_value(std::string_view name) const {
  if (name == kEnabled) return render::format_boolean_parameter(enabled_);
  if (name == kSteps) return std::to_string(steps_);
  if (name == kSkip) return std::to_string(skip_);
  if (name == kResolution) return std::to_string(resolution_);
  if (name == kRsmResolution) return std::to_string(rsm_resolution_);
  if (name == kDebugView) return std::string(kDebugViews[static_cast<std::size_t>(debug_view_)]);
  if (name == kRemoveExiting) return render::format_boolean_parameter(remove_exiting_);
  if (name == kExitReadout) return crossing_readout_ ? "crossing" : "hemisphere";
  return {};
}

Status SslpvModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr)
    return make_error(SslpvErrc::unknown_parameter, "{}: no such sslpv parameter (known: {}, {}, {}, {}, {}, {}, {}, {})",
                      name, kEnabled, kSteps, kSkip, kResolution, kRsmResolution, kDebugView, kRemoveExiting,
                      kExitReadout);
  if (name == kEnabled || name == kRemoveExiting) {
    auto b = render::parse_boolean_parameter(*info, value);
    BRUME_TRY(b);
    (name == kEnabled ? enabled_ : remove_exiting_) = *b;
  } else if (name == kDebugView) {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    debug_view_ = *i;
  } else if (name == kExitReadout) {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    crossing_readout_ = *i == 1;
  } else {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    if (name == kSteps) steps_ = *n;
    if (name == kSkip) skip_ = *n;
    if (name == kResolution) resolution_ = *n;
    if (name == kRsmResolution) rsm_resolution_ = *n;
  }
  return {};
}

}  // namespace brume::sslpv

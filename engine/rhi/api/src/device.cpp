// The validation layer for resource creation, transfers and readback, in front of every backend.
#include "brume/rhi/device.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "local_size.hpp"
#include "region_check.hpp"

namespace brume::rhi {

namespace {

std::string_view or_unnamed(std::string_view name) { return name.empty() ? std::string_view("<unnamed>") : name; }

std::uint32_t full_mip_count(std::uint32_t w, std::uint32_t h, std::uint32_t d) {
  return static_cast<std::uint32_t>(std::bit_width(std::max({w, h, d, 1u})));
}

// Extent (w, h, slices-or-layers) of one mip level.
void level_extent(const TextureInfo& t, std::uint32_t mip, std::uint32_t& w, std::uint32_t& h, std::uint32_t& d) {
  w = mip_extent(t.width, mip);
  h = mip_extent(t.height, mip);
  d = t.type == TextureType::tex3d ? mip_extent(t.depth_or_layers, mip) : t.depth_or_layers;
}

}  // namespace

Device::~Device() = default;

std::uint64_t region_bytes(Format format, const TextureRegion& r) {
  return std::uint64_t{r.width} * r.height * r.depth * texel_size(format);
}

TextureRegion Device::resolve_region(TextureHandle h, const TextureRegion& region) const {
  const TextureInfo& t = *textures_.get(h);
  std::uint32_t w, hh, d;
  level_extent(t, region.mip, w, hh, d);
  TextureRegion r = region;
  if (r.width == 0) r.width = w > r.x ? w - r.x : 0;
  if (r.height == 0) r.height = hh > r.y ? hh - r.y : 0;
  if (r.depth == 0) r.depth = d > r.z ? d - r.z : 0;
  return r;
}

namespace detail {
// Checks a region against a texture; on success `out` is the resolved region.
Status check_region(const Device& dev, TextureHandle h, const TextureRegion& region, std::string_view where,
                    TextureRegion& out) {
  const TextureInfo& t = *dev.texture_info(h);
  if (region.mip >= t.mip_levels)
    return rhi_error(ErrorCode::texture_region, "{}: mip {} of texture '{}' which has {} level(s)", where, region.mip,
                     t.name, t.mip_levels);
  out = dev.resolve_region(h, region);
  std::uint32_t w = mip_extent(t.width, region.mip), hh = mip_extent(t.height, region.mip);
  std::uint32_t d = t.type == TextureType::tex3d ? mip_extent(t.depth_or_layers, region.mip) : t.depth_or_layers;
  if (out.width == 0 || out.height == 0 || out.depth == 0 || std::uint64_t{out.x} + out.width > w ||
      std::uint64_t{out.y} + out.height > hh || std::uint64_t{out.z} + out.depth > d)
    return rhi_error(ErrorCode::texture_region,
                     "{}: region ({},{},{}) size {}x{}x{} outside mip {} ({}x{}x{}) of texture '{}'", where, out.x,
                     out.y, out.z, out.width, out.height, out.depth, region.mip, w, hh, d, t.name);
  return {};
}
}  // namespace detail

// ---- buffers ----
Result<BufferHandle> Device::create_buffer(const BufferDesc& desc) {
  const auto name = or_unnamed(desc.name);
  if (desc.size == 0) return rhi_error(ErrorCode::buffer_size_zero, "BufferDesc '{}': size is 0", name);
  if (!any(desc.usage)) return rhi_error(ErrorCode::buffer_usage_none, "BufferDesc '{}': usage is none", name);
  if (!desc.initial_data.empty() && desc.initial_data.size() != desc.size)
    return rhi_error(ErrorCode::buffer_initial_data_size, "BufferDesc '{}': initial_data has {} bytes, size is {}",
                     name, desc.initial_data.size(), desc.size);
  const BufferHandle h = buffers_.insert(BufferInfo{std::string(name), desc.size, desc.usage});
  if (Status s = backend_create(h, desc); !s) {
    buffers_.erase(h);
    return s.error();
  }
  return h;
}

// ---- textures ----
Result<TextureHandle> Device::create_texture(const TextureDesc& desc) {
  const auto name = or_unnamed(desc.name);
  if (desc.format == Format::undefined)
    return rhi_error(ErrorCode::texture_format_none, "TextureDesc '{}': format is undefined", name);
  if (!any(desc.usage)) return rhi_error(ErrorCode::texture_usage_none, "TextureDesc '{}': usage is none", name);
  if (desc.width == 0 || desc.height == 0 || desc.depth_or_layers == 0)
    return rhi_error(ErrorCode::texture_extent_zero, "TextureDesc '{}': extent {}x{}x{} has a 0", name, desc.width,
                     desc.height, desc.depth_or_layers);
  switch (desc.type) {
    case TextureType::tex2d:
      if (desc.depth_or_layers != 1)
        return rhi_error(ErrorCode::texture_layers, "TextureDesc '{}': a 2-D texture has depth_or_layers {} (must be 1)",
                         name, desc.depth_or_layers);
      break;
    case TextureType::tex2d_array:
      if (desc.depth_or_layers > caps_.max_array_layers)
        return rhi_error(ErrorCode::texture_layers, "TextureDesc '{}': {} layers, the device allows {}", name,
                         desc.depth_or_layers, caps_.max_array_layers);
      break;
    case TextureType::cube:
      if (desc.width != desc.height || desc.depth_or_layers != 6)
        return rhi_error(ErrorCode::texture_cube_shape, "TextureDesc '{}': cube is {}x{} with {} layers (needs square, 6)",
                         name, desc.width, desc.height, desc.depth_or_layers);
      break;
    case TextureType::tex3d:
      break;
  }
  const std::uint32_t limit = desc.type == TextureType::tex3d ? caps_.max_texture_size_3d : caps_.max_texture_size_2d;
  const std::uint32_t largest =
      std::max({desc.width, desc.height, desc.type == TextureType::tex3d ? desc.depth_or_layers : 1u});
  if (largest > limit)
    return rhi_error(ErrorCode::texture_too_large, "TextureDesc '{}': extent {}x{}x{} exceeds the device limit {}", name,
                     desc.width, desc.height, desc.depth_or_layers, limit);
  const std::uint32_t full = full_mip_count(desc.width, desc.height,
                                            desc.type == TextureType::tex3d ? desc.depth_or_layers : 1u);
  if (desc.mip_levels == 0 || desc.mip_levels > full)
    return rhi_error(ErrorCode::texture_mip_levels, "TextureDesc '{}': mip_levels {} (the full chain has {})", name,
                     desc.mip_levels, full);
  if (is_depth(desc.format) && (desc.type == TextureType::tex3d || has(desc.usage, TextureUsage::storage)))
    return rhi_error(ErrorCode::texture_depth_format_usage, "TextureDesc '{}': depth format {} on a {}", name,
                     to_string(desc.format), desc.type == TextureType::tex3d ? "3-D texture" : "storage image");
  const TextureHandle h = textures_.insert(TextureInfo{std::string(name), desc.type, desc.format, desc.width,
                                                       desc.height, desc.depth_or_layers, desc.mip_levels, desc.usage});
  if (Status s = backend_create(h, desc); !s) {
    textures_.erase(h);
    return s.error();
  }
  return h;
}

// ---- samplers ----
Result<SamplerHandle> Device::create_sampler(const SamplerDesc& desc) {
  const auto name = or_unnamed(desc.name);
  if (!std::isfinite(desc.min_lod) || !std::isfinite(desc.max_lod) || desc.min_lod > desc.max_lod)
    return rhi_error(ErrorCode::sampler_lod_range, "SamplerDesc '{}': min_lod {} max_lod {}", name, desc.min_lod,
                     desc.max_lod);
  if (!std::isfinite(desc.max_anisotropy) || desc.max_anisotropy < 1.0f || desc.max_anisotropy > 16.0f)
    return rhi_error(ErrorCode::sampler_anisotropy, "SamplerDesc '{}': max_anisotropy {} (needs 1..16)", name,
                     desc.max_anisotropy);
  SamplerDesc kept = desc;
  kept.name = {};
  const SamplerHandle h = samplers_.insert(kept);
  if (Status s = backend_create(h, desc); !s) {
    samplers_.erase(h);
    return s.error();
  }
  return h;
}

// ---- shaders ----
namespace {
// The CPU twins must mirror the GLSL stages one to one, or the null device would rasterise
// something other than what GL draws.
Status check_cpu_raster_stages(const ShaderDesc& desc, std::string_view name) {
  const CpuRasterStages& r = desc.cpu_raster;
  if (r.empty()) return {};
  if (!desc.compute.empty())
    return rhi_error(ErrorCode::shader_mixed_stages, "ShaderDesc '{}': cpu_raster stages on a compute shader", name);
  if (!desc.geometry.empty())
    return rhi_error(ErrorCode::unsupported, "ShaderDesc '{}': cpu_raster with a geometry stage (not rasterised on the CPU)",
                     name);
  if (!r.vertex)
    return rhi_error(ErrorCode::shader_no_stage, "ShaderDesc '{}': cpu_raster.fragment without cpu_raster.vertex", name);
  if (desc.fragment.empty() != !r.fragment)
    return rhi_error(ErrorCode::shader_no_stage, "ShaderDesc '{}': cpu_raster.fragment {} but the GLSL fragment stage is {}",
                     name, r.fragment ? "given" : "missing", desc.fragment.empty() ? "empty" : "given");
  if (r.varyings > kMaxVaryings)
    return rhi_error(ErrorCode::unsupported, "ShaderDesc '{}': cpu_raster.varyings {} (at most {})", name, r.varyings,
                     kMaxVaryings);
  return {};
}
}  // namespace

Result<ShaderHandle> Device::create_shader(const ShaderDesc& desc) {
  const auto name = or_unnamed(desc.name);
  const bool compute = !desc.compute.empty();
  const bool graphics = !desc.vertex.empty() || !desc.geometry.empty() || !desc.fragment.empty();
  if (compute && graphics)
    return rhi_error(ErrorCode::shader_mixed_stages, "ShaderDesc '{}': compute stage together with graphics stages",
                     name);
  if (!compute && desc.vertex.empty())
    return rhi_error(ErrorCode::shader_no_stage, "ShaderDesc '{}': no vertex and no compute stage", name);
  if (desc.cpu_kernel && !compute)
    return rhi_error(ErrorCode::shader_kernel_without_compute, "ShaderDesc '{}': cpu_kernel on a graphics shader",
                     name);
  BRUME_TRY(check_cpu_raster_stages(desc, name));
  if (compute && !caps_.compute)
    return rhi_error(ErrorCode::unsupported, "ShaderDesc '{}': the device has no compute shaders", name);
  if (!desc.geometry.empty() && !caps_.geometry_shaders)
    return rhi_error(ErrorCode::unsupported, "ShaderDesc '{}': the device has no geometry shaders", name);
  Uint3 local{};
  if (compute) {
    local = desc.local_size;
    if (local == Uint3{0, 0, 0}) {
      const auto parsed = detail::parse_local_size(desc.compute.source);
      if (!parsed)
        return rhi_error(ErrorCode::shader_local_size,
                         "ShaderDesc '{}': local_size not given and no literal layout(local_size_x = N) in the source",
                         name);
      local = *parsed;
    }
    const std::uint64_t n = std::uint64_t{local.x} * local.y * local.z;
    if (n == 0 || n > caps_.max_compute_invocations)
      return rhi_error(ErrorCode::shader_local_size, "ShaderDesc '{}': local size {}x{}x{} (device allows {} per group)",
                       name, local.x, local.y, local.z, caps_.max_compute_invocations);
  }
  ShaderInfo info{std::string(name), compute, !desc.geometry.empty(), !desc.fragment.empty(), local,
                  desc.cpu_kernel, desc.cpu_raster};
  const ShaderHandle h = shaders_.insert(std::move(info));
  ShaderDesc resolved = desc;
  resolved.local_size = local;
  if (Status s = backend_create(h, resolved); !s) {
    shaders_.erase(h);
    return s.error();
  }
  return h;
}

// ---- pipelines ----
Result<PipelineHandle> Device::create_graphics_pipeline(const GraphicsPipelineDesc& desc) {
  const auto name = or_unnamed(desc.name);
  const ShaderInfo* sh = shaders_.get(desc.shader);
  if (sh == nullptr)
    return rhi_error(ErrorCode::stale_handle, "GraphicsPipelineDesc '{}'.shader: stale or invalid handle", name);
  if (sh->compute)
    return rhi_error(ErrorCode::pipeline_shader_kind, "GraphicsPipelineDesc '{}'.shader: '{}' is a compute shader",
                     name, sh->name);
  for (std::uint32_t i = 0; i < kMaxVertexAttributes; ++i) {
    const VertexAttribute& a = desc.vertex_layout.attributes[i];
    if (a.format == VertexFormat::none) continue;
    if (a.buffer_slot >= kMaxVertexBuffers)
      return rhi_error(ErrorCode::pipeline_vertex_layout,
                       "GraphicsPipelineDesc '{}'.vertex_layout.attributes[{}].buffer_slot {} (max {})", name, i,
                       a.buffer_slot, kMaxVertexBuffers - 1);
    const std::uint32_t stride = desc.vertex_layout.buffers[a.buffer_slot].stride;
    if (stride == 0 || a.offset + vertex_format_size(a.format) > stride)
      return rhi_error(ErrorCode::pipeline_vertex_layout,
                       "GraphicsPipelineDesc '{}'.vertex_layout.attributes[{}]: offset {} + {} bytes > stride {} of "
                       "buffer slot {}",
                       name, i, a.offset, vertex_format_size(a.format), stride, a.buffer_slot);
  }
  if (desc.color_targets > std::min(kMaxColorTargets, caps_.max_color_targets))
    return rhi_error(ErrorCode::pipeline_color_targets, "GraphicsPipelineDesc '{}'.color_targets {} (device allows {})",
                     name, desc.color_targets, std::min(kMaxColorTargets, caps_.max_color_targets));
  if (desc.depth.clamp && !caps_.depth_clamp)
    return rhi_error(ErrorCode::unsupported, "GraphicsPipelineDesc '{}'.depth.clamp: the device has no depth clamp",
                     name);
  if (desc.raster.polygon == PolygonMode::line && !caps_.polygon_mode_line)
    return rhi_error(ErrorCode::unsupported, "GraphicsPipelineDesc '{}'.raster.polygon: no line polygon mode", name);
  PipelineInfo info{std::string(name), false, desc.shader, desc};
  info.graphics.name = {};
  const PipelineHandle h = pipelines_.insert(std::move(info));
  if (Status s = backend_create(h, *pipelines_.get(h)); !s) {
    pipelines_.erase(h);
    return s.error();
  }
  return h;
}

Result<PipelineHandle> Device::create_compute_pipeline(const ComputePipelineDesc& desc) {
  const auto name = or_unnamed(desc.name);
  const ShaderInfo* sh = shaders_.get(desc.shader);
  if (sh == nullptr)
    return rhi_error(ErrorCode::stale_handle, "ComputePipelineDesc '{}'.shader: stale or invalid handle", name);
  if (!sh->compute)
    return rhi_error(ErrorCode::pipeline_shader_kind, "ComputePipelineDesc '{}'.shader: '{}' is a graphics shader",
                     name, sh->name);
  PipelineInfo info{std::string(name), true, desc.shader, {}};
  const PipelineHandle h = pipelines_.insert(std::move(info));
  if (Status s = backend_create(h, *pipelines_.get(h)); !s) {
    pipelines_.erase(h);
    return s.error();
  }
  return h;
}

// ---- framebuffers ----
Result<FramebufferHandle> Device::create_framebuffer(const FramebufferDesc& desc) {
  const auto name = or_unnamed(desc.name);
  FramebufferInfo info{std::string(name), desc, 0, 0, 0};
  info.desc.name = {};
  bool gap = false;
  bool any_attachment = false;
  const std::uint32_t max_colors = std::min(kMaxColorTargets, caps_.max_color_targets);
  auto check = [&](const Attachment& a, bool depth, std::string_view field) -> Status {
    const TextureInfo* t = textures_.get(a.texture);
    if (t == nullptr)
      return rhi_error(ErrorCode::stale_handle, "FramebufferDesc '{}'.{}.texture: stale or invalid handle", name, field);
    if (!has(t->usage, TextureUsage::render_target))
      return rhi_error(ErrorCode::framebuffer_attachment, "FramebufferDesc '{}'.{}: texture '{}' lacks render_target usage",
                       name, field, t->name);
    if (is_depth(t->format) != depth)
      return rhi_error(ErrorCode::framebuffer_attachment, "FramebufferDesc '{}'.{}: texture '{}' has format {}", name,
                       field, t->name, to_string(t->format));
    if (a.mip >= t->mip_levels)
      return rhi_error(ErrorCode::framebuffer_attachment, "FramebufferDesc '{}'.{}.mip {} (texture '{}' has {})", name,
                       field, a.mip, t->name, t->mip_levels);
    std::uint32_t w, h, d;
    level_extent(*t, a.mip, w, h, d);
    if (!a.layered && a.layer >= d)
      return rhi_error(ErrorCode::framebuffer_attachment, "FramebufferDesc '{}'.{}.layer {} (texture '{}' has {})", name,
                       field, a.layer, t->name, d);
    if (any_attachment && (w != info.width || h != info.height))
      return rhi_error(ErrorCode::framebuffer_size_mismatch, "FramebufferDesc '{}'.{}: {}x{}, earlier attachments {}x{}",
                       name, field, w, h, info.width, info.height);
    info.width = w;
    info.height = h;
    any_attachment = true;
    return {};
  };
  for (std::uint32_t i = 0; i < kMaxColorTargets; ++i) {
    const Attachment& a = desc.colors[i];
    if (!a.texture.valid()) {
      gap = true;
      continue;
    }
    if (gap || i >= max_colors)
      return rhi_error(ErrorCode::framebuffer_color_gap,
                       "FramebufferDesc '{}'.colors[{}]: follows an empty entry or exceeds the device's {} targets", name,
                       i, max_colors);
    BRUME_TRY(check(a, false, fmt::format("colors[{}]", i)));
    info.color_count = i + 1;
  }
  if (desc.depth.texture.valid()) BRUME_TRY(check(desc.depth, true, "depth"));
  if (!any_attachment) return rhi_error(ErrorCode::framebuffer_empty, "FramebufferDesc '{}': no attachment", name);
  const FramebufferHandle h = framebuffers_.insert(std::move(info));
  if (Status s = backend_create(h, *framebuffers_.get(h)); !s) {
    framebuffers_.erase(h);
    return s.error();
  }
  return h;
}

// ---- timers ----
Result<TimerHandle> Device::create_timer(std::string_view name) {
  if (!caps_.timer_queries)
    return rhi_error(ErrorCode::unsupported, "create_timer '{}': the device has no timer queries", or_unnamed(name));
  const TimerHandle h = timers_.insert(TimerInfo{std::string(or_unnamed(name))});
  if (timer_submitted_.size() <= h.index) timer_submitted_.resize(h.index + 1);
  if (timer_open_.size() <= h.index) timer_open_.resize(h.index + 1);
  timer_submitted_[h.index] = false;
  timer_open_[h.index] = false;
  if (Status s = backend_create(h, *timers_.get(h)); !s) {
    timers_.erase(h);
    return s.error();
  }
  return h;
}

// ---- destroy ----
namespace {
// A destroyed resource's pending stores die with it (its index may be reused).
void forget_writes(WriteTracker& w, BufferHandle h) { w.forget(WriteTracker::Kind::buffer, h.index); }
void forget_writes(WriteTracker& w, TextureHandle h) { w.forget(WriteTracker::Kind::texture, h.index); }
template <class H>
void forget_writes(WriteTracker&, H) {}
}  // namespace

#define BRUME_RHI_DESTROY(Type, pool, what)                                                           \
  Status Device::destroy(Type h) {                                                                     \
    if (!pool.contains(h))                                                                             \
      return rhi_error(ErrorCode::stale_handle, "destroy(" what "): stale or invalid handle {}:{}", h.index, \
                       h.generation);                                                                  \
    backend_destroy(h);                                                                                \
    forget_writes(writes_, h);                                                                         \
    pool.erase(h);                                                                                     \
    return {};                                                                                         \
  }
BRUME_RHI_DESTROY(BufferHandle, buffers_, "buffer")
BRUME_RHI_DESTROY(TextureHandle, textures_, "texture")
BRUME_RHI_DESTROY(SamplerHandle, samplers_, "sampler")
BRUME_RHI_DESTROY(ShaderHandle, shaders_, "shader")
BRUME_RHI_DESTROY(PipelineHandle, pipelines_, "pipeline")
BRUME_RHI_DESTROY(FramebufferHandle, framebuffers_, "framebuffer")
BRUME_RHI_DESTROY(TimerHandle, timers_, "timer")
#undef BRUME_RHI_DESTROY

void Device::destroy_all() {
  // Dependents first, so a backend never sees a framebuffer outlive its textures.
  framebuffers_.for_each([&](FramebufferHandle h, FramebufferInfo&) { backend_destroy(h); });
  pipelines_.for_each([&](PipelineHandle h, PipelineInfo&) { backend_destroy(h); });
  shaders_.for_each([&](ShaderHandle h, ShaderInfo&) { backend_destroy(h); });
  samplers_.for_each([&](SamplerHandle h, SamplerDesc&) { backend_destroy(h); });
  textures_.for_each([&](TextureHandle h, TextureInfo&) { backend_destroy(h); });
  buffers_.for_each([&](BufferHandle h, BufferInfo&) { backend_destroy(h); });
  timers_.for_each([&](TimerHandle h, TimerInfo&) { backend_destroy(h); });
  framebuffers_ = {};
  pipelines_ = {};
  shaders_ = {};
  samplers_ = {};
  textures_ = {};
  buffers_ = {};
  timers_ = {};
}

// ---- transfers ----
Status Device::update_buffer(BufferHandle h, std::uint64_t offset, std::span<const std::byte> data) {
  const BufferInfo* b = buffers_.get(h);
  if (b == nullptr) return rhi_error(ErrorCode::stale_handle, "update_buffer: stale or invalid buffer handle");
  if (offset > b->size || data.size() > b->size - offset)
    return rhi_error(ErrorCode::buffer_range, "update_buffer '{}': offset {} + {} bytes > size {}", b->name, offset,
                     data.size(), b->size);
  if (data.empty()) return {};
  return backend_update_buffer(h, offset, data);
}

Status Device::update_texture(TextureHandle h, const TextureRegion& region, std::span<const std::byte> data) {
  if (!textures_.contains(h)) return rhi_error(ErrorCode::stale_handle, "update_texture: stale or invalid texture handle");
  TextureRegion r;
  BRUME_TRY(detail::check_region(*this, h, region, "update_texture", r));
  const TextureInfo& t = *textures_.get(h);
  const std::uint64_t need = region_bytes(t.format, r);
  if (data.size() != need)
    return rhi_error(ErrorCode::data_size, "update_texture '{}': {} bytes for a region of {} bytes", t.name,
                     data.size(), need);
  return backend_update_texture(h, r, data);
}

Result<std::vector<std::byte>> Device::read_buffer(BufferHandle h, std::uint64_t offset, std::uint64_t size) {
  const BufferInfo* b = buffers_.get(h);
  if (b == nullptr) return rhi_error(ErrorCode::stale_handle, "read_buffer: stale or invalid buffer handle");
  if (offset >= b->size || (size != 0 && size > b->size - offset))
    return rhi_error(ErrorCode::buffer_range, "read_buffer '{}': offset {} + {} bytes > size {}", b->name, offset, size,
                     b->size);
  if (size == 0) size = b->size - offset;
  std::vector<std::byte> out(size);
  BRUME_TRY(backend_read_buffer(h, offset, out));
  return out;
}

Result<std::vector<std::byte>> Device::read_texture(TextureHandle h, const TextureRegion& region) {
  if (!textures_.contains(h)) return rhi_error(ErrorCode::stale_handle, "read_texture: stale or invalid texture handle");
  TextureRegion r;
  BRUME_TRY(detail::check_region(*this, h, region, "read_texture", r));
  std::vector<std::byte> out(region_bytes(textures_.get(h)->format, r));
  BRUME_TRY(backend_read_texture(h, r, out));
  return out;
}

Status Device::submit(const CommandList& list) {
  WriteTracker writes = writes_;  // committed only when the list executes
  BRUME_TRY(validate(list, writes));
  BRUME_TRY(backend_submit(list));
  for (const Command& c : list.commands())
    if (const auto* e = std::get_if<cmd::EndTimer>(&c)) timer_submitted_[e->timer.index] = true;
  writes_ = std::move(writes);
  return {};
}

Status Device::begin_timer(TimerHandle h) {
  const TimerInfo* t = timers_.get(h);
  if (t == nullptr) return rhi_error(ErrorCode::stale_handle, "begin_timer: stale or invalid timer handle");
  if (timer_open_[h.index])
    return rhi_error(ErrorCode::cmd_timer_state, "begin_timer '{}': already running", t->name);
  BRUME_TRY(backend_timer_mark(h, false));
  timer_open_[h.index] = true;
  timer_submitted_[h.index] = false;  // the previous use's result is no longer the one asked for
  return {};
}

Status Device::end_timer(TimerHandle h) {
  const TimerInfo* t = timers_.get(h);
  if (t == nullptr) return rhi_error(ErrorCode::stale_handle, "end_timer: stale or invalid timer handle");
  if (!timer_open_[h.index])
    return rhi_error(ErrorCode::cmd_timer_state, "end_timer '{}': not running", t->name);
  BRUME_TRY(backend_timer_mark(h, true));
  timer_open_[h.index] = false;
  timer_submitted_[h.index] = true;
  return {};
}

Result<std::optional<std::uint64_t>> Device::timer_result(TimerHandle h) {
  const TimerInfo* t = timers_.get(h);
  if (t == nullptr) return rhi_error(ErrorCode::stale_handle, "timer_result: stale or invalid timer handle");
  if (!timer_submitted_[h.index])
    return rhi_error(ErrorCode::cmd_timer_state, "timer_result '{}': never begun and ended in a submitted list",
                     t->name);
  return backend_timer_result(h);
}

std::uint32_t vertex_format_size(VertexFormat f) {
  switch (f) {
    case VertexFormat::none: return 0;
    case VertexFormat::float1: case VertexFormat::uint1: case VertexFormat::unorm8x4: return 4;
    case VertexFormat::float2: case VertexFormat::uint2: return 8;
    case VertexFormat::float3: case VertexFormat::uint3: return 12;
    case VertexFormat::float4: case VertexFormat::uint4: return 16;
  }
  return 0;
}

}  // namespace brume::rhi

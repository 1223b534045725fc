// The validation layer for command lists: replays a list's state machine against the device's records.
//
// Besides each command's own rules it replays the list's shader stores and barriers: a command
// that uses a resource holding a store no barrier has made visible to that kind of access fails
// with missing_barrier. The device has no shader reflection, so every binding in place at a draw
// or dispatch counts as used by it; a dispatch stores through every storage binding that is not
// read_only, a draw through those made inside its render pass (fragment-stage stores are set up
// by their pass; a compute binding left in place before the pass is not the draw's).
#include <algorithm>
#include <array>

#include "brume/rhi/device.hpp"
#include "region_check.hpp"

namespace brume::rhi {

namespace {

// Binding state of one list as validation replays it.
struct ListState {
  bool in_pass = false;
  const FramebufferInfo* fb = nullptr;  // nullptr inside a pass = default framebuffer
  const PipelineInfo* pipeline = nullptr;
  std::uint32_t vertex_bound = 0;  // bit per slot
  bool index_bound = false;
  std::array<TextureHandle, 16> textures{};
  bool feedback_dirty = false;  // bindings or pass changed since the last feedback check
  std::uint32_t debug_depth = 0;
  std::vector<std::uint32_t> open_timers;  // timer indices
  // What draws and dispatches use, for the barrier checks.
  std::array<BufferHandle, kMaxVertexBuffers> vertex_buffers{};
  BufferHandle index_buffer{};
  std::array<BufferHandle, 16> uniform_buffers{};
  std::array<BufferHandle, 16> storage_buffers{};
  std::array<TextureHandle, 8> images{};
  // Writable storage bindings (bit per slot), and those made inside the open render pass: what a
  // dispatch and a draw store through.
  std::uint32_t writable_images = 0;
  std::uint32_t writable_storage_buffers = 0;
  std::uint32_t pass_images = 0;
  std::uint32_t pass_storage_buffers = 0;
};

bool attaches(const FramebufferInfo& fb, TextureHandle t) {
  for (std::uint32_t i = 0; i < fb.color_count; ++i)
    if (fb.desc.colors[i].texture == t) return true;
  return fb.desc.depth.texture == t;
}

void set_bit(std::uint32_t& mask, std::uint32_t bit, bool on) {
  mask = on ? mask | (1u << bit) : mask & ~(1u << bit);
}

std::string_view access_name(BarrierFlags f) {
  switch (f) {
    case BarrierFlags::storage_buffer: return "storage-buffer access";
    case BarrierFlags::image: return "image load/store";
    case BarrierFlags::texture_fetch: return "texture sampling";
    case BarrierFlags::uniform: return "uniform-buffer read";
    case BarrierFlags::vertex_index: return "vertex/index fetch";
    case BarrierFlags::framebuffer: return "render-target use";
    case BarrierFlags::transfer: return "copy/update";
    default: return "access";
  }
}

std::string_view flag_name(BarrierFlags f) {
  switch (f) {
    case BarrierFlags::storage_buffer: return "storage_buffer";
    case BarrierFlags::image: return "image";
    case BarrierFlags::texture_fetch: return "texture_fetch";
    case BarrierFlags::uniform: return "uniform";
    case BarrierFlags::vertex_index: return "vertex_index";
    case BarrierFlags::framebuffer: return "framebuffer";
    case BarrierFlags::transfer: return "transfer";
    default: return "?";
  }
}

}  // namespace

// One handler per command (visit_command refuses a missing one); each returns the command's error.
struct Device::CommandValidator {
  const Device& dev;
  const CommandList& list;
  WriteTracker& writes;
  std::string_view list_name;
  ListState st{};
  std::size_t index = 0;
  const Command* current = nullptr;

  // Prefix of every message: which list, which command.
  [[nodiscard]] std::string where() const { return fmt::format("{}[{}] {}", list_name, index, command_name(*current)); }
  [[nodiscard]] Error stale(std::string_view field) const {
    return rhi_error(ErrorCode::stale_handle, "{}: {} is a stale or invalid handle", where(), field);
  }
  [[nodiscard]] Status not_in_pass() const {
    if (st.in_pass) return rhi_error(ErrorCode::cmd_inside_pass, "{}: inside a render pass", where());
    return {};
  }
  [[nodiscard]] Result<const BufferInfo*> buffer_binding(BufferHandle h, BufferUsage usage, std::string_view usage_name,
                                                         std::uint64_t offset, std::uint64_t size,
                                                         std::uint32_t alignment) const {
    const BufferInfo* b = dev.buffers_.get(h);
    if (b == nullptr) return stale("buffer");
    if (!has(b->usage, usage))
      return rhi_error(ErrorCode::cmd_buffer_usage, "{}: buffer '{}' lacks {} usage", where(), b->name, usage_name);
    if (offset >= b->size || size > b->size - offset)
      return rhi_error(ErrorCode::buffer_range, "{}: offset {} size {} outside buffer '{}' of {} bytes", where(), offset,
                       size, b->name, b->size);
    if (alignment > 1 && offset % alignment != 0)
      return rhi_error(ErrorCode::buffer_range, "{}: offset {} of buffer '{}' is not a multiple of {}", where(), offset,
                       b->name, alignment);
    return b;
  }

  // ---- barrier checks ----
  // `how` names the binding ("texture slot", "source", ...); slot < 0: not a numbered slot.
  [[nodiscard]] Status visible(BufferHandle h, BarrierFlags access, std::string_view how, int slot = -1) const {
    if (!h.valid() || writes.empty()) return {};
    if (const WriteTracker::Write* w = writes.unsynced(WriteTracker::Kind::buffer, h.index, access))
      return missing(access, "buffer", dev.buffers_.get(h)->name, how, slot, *w);
    return {};
  }
  [[nodiscard]] Status visible(TextureHandle h, BarrierFlags access, std::string_view how, int slot = -1) const {
    if (!h.valid() || writes.empty()) return {};
    if (const WriteTracker::Write* w = writes.unsynced(WriteTracker::Kind::texture, h.index, access))
      return missing(access, "texture", dev.textures_.get(h)->name, how, slot, *w);
    return {};
  }
  [[nodiscard]] Error missing(BarrierFlags access, std::string_view kind, std::string_view name, std::string_view how,
                              int slot, const WriteTracker::Write& w) const {
    const std::string binding = slot < 0 ? std::string(how) : fmt::format("{} {}", how, slot);
    return rhi_error(ErrorCode::missing_barrier,
                     "{}: {} of {} '{}' ({}) does not see the store by {}; needs barrier({}) in between", where(),
                     access_name(access), kind, name, binding, w.writer, flag_name(access));
  }
  // Every binding a draw or dispatch uses must see earlier stores; then its storage bindings store.
  [[nodiscard]] Status use_bindings(bool draw, bool indexed) {
    const std::uint32_t image_stores = st.writable_images & (draw ? st.pass_images : ~0u);
    const std::uint32_t buffer_stores = st.writable_storage_buffers & (draw ? st.pass_storage_buffers : ~0u);
    if (!writes.empty()) {
      for (int k = 0; k < static_cast<int>(st.textures.size()); ++k)
        BRUME_TRY(visible(st.textures[k], BarrierFlags::texture_fetch, "texture slot", k));
      for (int k = 0; k < static_cast<int>(st.images.size()); ++k)
        BRUME_TRY(visible(st.images[k], BarrierFlags::image, "image slot", k));
      for (int k = 0; k < static_cast<int>(st.storage_buffers.size()); ++k)
        BRUME_TRY(visible(st.storage_buffers[k], BarrierFlags::storage_buffer, "storage slot", k));
      for (int k = 0; k < static_cast<int>(st.uniform_buffers.size()); ++k)
        BRUME_TRY(visible(st.uniform_buffers[k], BarrierFlags::uniform, "uniform slot", k));
      if (draw) {
        for (int k = 0; k < static_cast<int>(st.vertex_buffers.size()); ++k)
          BRUME_TRY(visible(st.vertex_buffers[k], BarrierFlags::vertex_index, "vertex slot", k));
        if (indexed) BRUME_TRY(visible(st.index_buffer, BarrierFlags::vertex_index, "index buffer"));
      }
    }
    if ((image_stores | buffer_stores) == 0) return {};
    const std::string writer = fmt::format("'{}'[{}] {}", list_name, index, command_name(*current));
    for (std::size_t k = 0; k < st.images.size(); ++k)
      if ((image_stores >> k & 1u) != 0) writes.record(WriteTracker::Kind::texture, st.images[k].index, writer);
    for (std::size_t k = 0; k < st.storage_buffers.size(); ++k)
      if ((buffer_stores >> k & 1u) != 0) writes.record(WriteTracker::Kind::buffer, st.storage_buffers[k].index, writer);
    return {};
  }

  // ---- commands ----
  Status operator()(const cmd::BeginRenderPass& x) {
    if (st.in_pass) return rhi_error(ErrorCode::cmd_pass_state, "{}: a render pass is already open", where());
    const RenderPassDesc& d = list.render_pass(x);
    if (d.framebuffer.valid() || d.framebuffer.generation != 0) {
      const FramebufferInfo* fb = dev.framebuffers_.get(d.framebuffer);
      if (fb == nullptr) return stale("framebuffer");
      for (std::uint32_t k = 0; k < fb->color_count; ++k)
        if (!dev.textures_.contains(fb->desc.colors[k].texture))
          return rhi_error(ErrorCode::stale_handle, "{}: framebuffer '{}' colour {} was destroyed", where(), fb->name, k);
      if (fb->desc.depth.texture.valid() && !dev.textures_.contains(fb->desc.depth.texture))
        return rhi_error(ErrorCode::stale_handle, "{}: framebuffer '{}' depth was destroyed", where(), fb->name);
      for (std::uint32_t k = 0; k < fb->color_count; ++k)
        BRUME_TRY(visible(fb->desc.colors[k].texture, BarrierFlags::framebuffer, "colour attachment", static_cast<int>(k)));
      BRUME_TRY(visible(fb->desc.depth.texture, BarrierFlags::framebuffer, "depth attachment"));
      st.fb = fb;
    } else {
      if (!dev.caps_.default_framebuffer)
        return rhi_error(ErrorCode::unsupported, "{}: no framebuffer given and the device has no window", where());
      st.fb = nullptr;
    }
    st.in_pass = true;
    st.feedback_dirty = true;
    st.pass_images = 0;
    st.pass_storage_buffers = 0;
    return {};
  }
  Status operator()(const cmd::EndRenderPass&) {
    if (!st.in_pass) return rhi_error(ErrorCode::cmd_pass_state, "{}: no render pass is open", where());
    st.in_pass = false;
    st.fb = nullptr;
    return {};
  }
  Status operator()(const cmd::BindPipeline& x) {
    const PipelineInfo* p = dev.pipelines_.get(x.pipeline);
    if (p == nullptr) return stale("pipeline");
    if (!dev.shaders_.contains(p->shader))
      return rhi_error(ErrorCode::stale_handle, "{}: pipeline '{}' uses a destroyed shader", where(), p->name);
    st.pipeline = p;
    return {};
  }
  Status operator()(const cmd::BindVertexBuffer& x) {
    if (x.slot >= kMaxVertexBuffers)
      return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (max {})", where(), x.slot, kMaxVertexBuffers - 1);
    auto b = buffer_binding(x.buffer, BufferUsage::vertex, "vertex", x.offset, 0, 1);
    if (!b) return b.error();
    st.vertex_bound |= 1u << x.slot;
    st.vertex_buffers[x.slot] = x.buffer;
    return {};
  }
  Status operator()(const cmd::BindIndexBuffer& x) {
    auto b = buffer_binding(x.buffer, BufferUsage::index, "index", x.offset, 0, x.type == IndexType::uint16 ? 2u : 4u);
    if (!b) return b.error();
    st.index_bound = true;
    st.index_buffer = x.buffer;
    return {};
  }
  Status operator()(const cmd::BindUniformBuffer& x) {
    if (x.slot >= std::min<std::uint32_t>(dev.caps_.max_uniform_bindings, 16))
      return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                       dev.caps_.max_uniform_bindings);
    auto b = buffer_binding(x.buffer, BufferUsage::uniform, "uniform", x.offset, x.size,
                            dev.caps_.uniform_offset_alignment);
    if (!b) return b.error();
    const std::uint64_t bytes = x.size != 0 ? x.size : (*b)->size - x.offset;
    if (bytes > dev.caps_.max_uniform_block_size)
      return rhi_error(ErrorCode::cmd_uniform_size, "{}: {} bytes bound (device allows {})", where(), bytes,
                       dev.caps_.max_uniform_block_size);
    st.uniform_buffers[x.slot] = x.buffer;
    return {};
  }
  Status operator()(const cmd::BindStorageBuffer& x) {
    if (x.slot >= std::min<std::uint32_t>(dev.caps_.max_storage_bindings, 16))
      return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                       dev.caps_.max_storage_bindings);
    auto b = buffer_binding(x.buffer, BufferUsage::storage, "storage", x.offset, x.size,
                            dev.caps_.storage_offset_alignment);
    if (!b) return b.error();
    st.storage_buffers[x.slot] = x.buffer;
    set_bit(st.writable_storage_buffers, x.slot, x.access != StorageAccess::read_only);
    if (st.in_pass) st.pass_storage_buffers |= 1u << x.slot;
    return {};
  }
  Status operator()(const cmd::BindTexture& x) {
    if (x.slot >= std::min<std::uint32_t>(dev.caps_.max_texture_bindings, 16))
      return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                       dev.caps_.max_texture_bindings);
    const TextureInfo* t = dev.textures_.get(x.texture);
    if (t == nullptr) return stale("texture");
    const SamplerDesc* s = dev.samplers_.get(x.sampler);
    if (s == nullptr) return stale("sampler");
    if (!has(t->usage, TextureUsage::sampled))
      return rhi_error(ErrorCode::cmd_texture_usage, "{}: texture '{}' lacks sampled usage", where(), t->name);
    if (is_integer(t->format) &&
        (s->min_filter == Filter::linear || s->mag_filter == Filter::linear || s->mip_filter == MipFilter::linear))
      return rhi_error(ErrorCode::cmd_texture_usage,
                       "{}: integer texture '{}' with a linear-filtering sampler (GL would make it incomplete)", where(),
                       t->name);
    if (s->compare && !is_depth(t->format))
      return rhi_error(ErrorCode::cmd_texture_usage, "{}: comparison sampler on non-depth texture '{}'", where(),
                       t->name);
    st.textures[x.slot] = x.texture;
    st.feedback_dirty = true;
    return {};
  }
  Status operator()(const cmd::BindImage& x) {
    if (x.slot >= std::min<std::uint32_t>(dev.caps_.max_image_bindings, 8))
      return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                       dev.caps_.max_image_bindings);
    const TextureInfo* t = dev.textures_.get(x.texture);
    if (t == nullptr) return stale("texture");
    if (!has(t->usage, TextureUsage::storage))
      return rhi_error(ErrorCode::cmd_texture_usage, "{}: texture '{}' lacks storage usage", where(), t->name);
    if (x.mip >= t->mip_levels)
      return rhi_error(ErrorCode::texture_region, "{}: mip {} of texture '{}' which has {}", where(), x.mip, t->name,
                       t->mip_levels);
    st.images[x.slot] = x.texture;
    set_bit(st.writable_images, x.slot, x.access != StorageAccess::read_only);
    if (st.in_pass) st.pass_images |= 1u << x.slot;
    return {};
  }
  Status operator()(const cmd::PushUniforms& x) {
    if (x.slot >= std::min<std::uint32_t>(dev.caps_.max_uniform_bindings, 16))
      return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                       dev.caps_.max_uniform_bindings);
    if (x.data.size == 0 || x.data.size > dev.caps_.max_uniform_block_size)
      return rhi_error(ErrorCode::cmd_uniform_size, "{}: {} bytes (needs 1..{})", where(), x.data.size,
                       dev.caps_.max_uniform_block_size);
    st.uniform_buffers[x.slot] = {};  // pushed bytes come from the host, never from a shader store
    return {};
  }
  Status operator()(const cmd::SetViewport&) {
    if (!st.in_pass) return rhi_error(ErrorCode::cmd_outside_pass, "{}: outside a render pass", where());
    return {};
  }
  Status draw(bool indexed) {
    if (!st.in_pass) return rhi_error(ErrorCode::cmd_outside_pass, "{}: outside a render pass", where());
    if (st.pipeline == nullptr || st.pipeline->compute)
      return rhi_error(ErrorCode::cmd_no_pipeline, "{}: no graphics pipeline bound", where());
    const GraphicsPipelineDesc& g = st.pipeline->graphics;
    for (std::uint32_t a = 0; a < kMaxVertexAttributes; ++a) {
      const VertexAttribute& va = g.vertex_layout.attributes[a];
      if (va.format != VertexFormat::none && (st.vertex_bound & (1u << va.buffer_slot)) == 0)
        return rhi_error(ErrorCode::cmd_missing_binding, "{}: pipeline '{}' reads vertex buffer slot {}, unbound",
                         where(), st.pipeline->name, va.buffer_slot);
    }
    if (indexed && !st.index_bound)
      return rhi_error(ErrorCode::cmd_missing_binding, "{}: no index buffer bound", where());
    const std::uint32_t fb_colors = st.fb != nullptr ? st.fb->color_count : 1u;
    if (g.color_targets > fb_colors)
      return rhi_error(ErrorCode::cmd_framebuffer_mismatch,
                       "{}: pipeline '{}' writes {} colour targets, the framebuffer has {}", where(), st.pipeline->name,
                       g.color_targets, fb_colors);
    if (st.feedback_dirty && st.fb != nullptr) {
      for (std::uint32_t k = 0; k < st.textures.size(); ++k)
        if (st.textures[k].valid() && attaches(*st.fb, st.textures[k]))
          return rhi_error(ErrorCode::cmd_framebuffer_mismatch,
                           "{}: texture slot {} samples an attachment of framebuffer '{}' (feedback loop)", where(), k,
                           st.fb->name);
      st.feedback_dirty = false;
    }
    return use_bindings(/*draw=*/true, indexed);
  }
  Status operator()(const cmd::Draw&) { return draw(false); }
  Status operator()(const cmd::DrawIndexed&) { return draw(true); }
  Status operator()(const cmd::Dispatch& x) {
    BRUME_TRY(not_in_pass());
    if (st.pipeline == nullptr || !st.pipeline->compute)
      return rhi_error(ErrorCode::cmd_no_pipeline, "{}: no compute pipeline bound", where());
    const Uint3 g = x.groups;
    const std::uint32_t m = dev.caps_.max_compute_group_count;
    if (g.x == 0 || g.y == 0 || g.z == 0 || g.x > m || g.y > m || g.z > m)
      return rhi_error(ErrorCode::cmd_dispatch_size, "{}: {}x{}x{} groups (each needs 1..{})", where(), g.x, g.y, g.z,
                       m);
    const Uint3 l = dev.shaders_.get(st.pipeline->shader)->local_size;
    const std::uint64_t n = std::uint64_t{g.x} * l.x * std::uint64_t{g.y} * l.y * std::uint64_t{g.z} * l.z;
    if (n >= 0xffffffffull)
      return rhi_error(ErrorCode::cmd_dispatch_size, "{}: {} invocations (limit 2^32 - 1)", where(), n);
    return use_bindings(/*draw=*/false, false);
  }
  Status operator()(const cmd::Barrier& x) {
    if (!any(x.flags)) return rhi_error(ErrorCode::cmd_barrier_empty, "{}: no flag set", where());
    writes.barrier(x.flags);
    return {};
  }
  Status operator()(const cmd::UpdateBuffer& x) {
    BRUME_TRY(not_in_pass());
    const BufferInfo* b = dev.buffers_.get(x.buffer);
    if (b == nullptr) return stale("buffer");
    if (x.offset > b->size || x.data.size > b->size - x.offset)
      return rhi_error(ErrorCode::buffer_range, "{}: offset {} + {} bytes > size {} of buffer '{}'", where(), x.offset,
                       x.data.size, b->size, b->name);
    return visible(x.buffer, BarrierFlags::transfer, "destination");
  }
  Status operator()(const cmd::CopyBuffer& x) {
    BRUME_TRY(not_in_pass());
    const BufferInfo* s = dev.buffers_.get(x.src);
    if (s == nullptr) return stale("src");
    const BufferInfo* d = dev.buffers_.get(x.dst);
    if (d == nullptr) return stale("dst");
    if (x.src_offset > s->size || x.size > s->size - x.src_offset || x.dst_offset > d->size ||
        x.size > d->size - x.dst_offset)
      return rhi_error(ErrorCode::buffer_range, "{}: {} bytes from '{}'+{} to '{}'+{} leave a buffer", where(), x.size,
                       s->name, x.src_offset, d->name, x.dst_offset);
    if (x.src == x.dst && x.src_offset < x.dst_offset + x.size && x.dst_offset < x.src_offset + x.size)
      return rhi_error(ErrorCode::buffer_range, "{}: source and destination ranges of '{}' overlap", where(), s->name);
    BRUME_TRY(visible(x.src, BarrierFlags::transfer, "source"));
    return visible(x.dst, BarrierFlags::transfer, "destination");
  }
  Status operator()(const cmd::CopyTexture& x) {
    BRUME_TRY(not_in_pass());
    if (!dev.textures_.contains(x.src)) return stale("src");
    if (!dev.textures_.contains(x.dst)) return stale("dst");
    TextureRegion r;
    BRUME_TRY(detail::check_region(dev, x.src, x.src_region, where(), r));
    const TextureInfo& s = *dev.textures_.get(x.src);
    const TextureInfo& d = *dev.textures_.get(x.dst);
    if (s.format != d.format)
      return rhi_error(ErrorCode::cmd_copy_mismatch, "{}: formats {} -> {}", where(), to_string(s.format),
                       to_string(d.format));
    TextureRegion dr{x.dst_mip, x.dst_x, x.dst_y, x.dst_z, r.width, r.height, r.depth};
    TextureRegion ignored;
    if (Status ds = detail::check_region(dev, x.dst, dr, where(), ignored); !ds)
      return rhi_error(ErrorCode::cmd_copy_mismatch, "{}: the copy does not fit texture '{}': {}", where(), d.name,
                       ds.error().message);
    if (x.src == x.dst && x.src_region.mip == x.dst_mip)
      return rhi_error(ErrorCode::cmd_copy_mismatch, "{}: copy within one mip level of '{}'", where(), s.name);
    BRUME_TRY(visible(x.src, BarrierFlags::transfer, "source"));
    return visible(x.dst, BarrierFlags::transfer, "destination");
  }
  Status operator()(const cmd::PushDebugGroup&) {
    ++st.debug_depth;
    return {};
  }
  Status operator()(const cmd::PopDebugGroup&) {
    if (st.debug_depth == 0) return rhi_error(ErrorCode::cmd_debug_group, "{}: no debug group is open", where());
    --st.debug_depth;
    return {};
  }
  Status operator()(const cmd::DebugLabel&) { return {}; }
  Status operator()(const cmd::BeginTimer& x) {
    const TimerInfo* t = dev.timers_.get(x.timer);
    if (t == nullptr) return stale("timer");
    if (dev.timer_open_[x.timer.index] ||
        std::find(st.open_timers.begin(), st.open_timers.end(), x.timer.index) != st.open_timers.end())
      return rhi_error(ErrorCode::cmd_timer_state, "{}: timer '{}' is already running", where(), t->name);
    st.open_timers.push_back(x.timer.index);
    return {};
  }
  Status operator()(const cmd::EndTimer& x) {
    const TimerInfo* t = dev.timers_.get(x.timer);
    if (t == nullptr) return stale("timer");
    auto it = std::find(st.open_timers.begin(), st.open_timers.end(), x.timer.index);
    if (it == st.open_timers.end())
      return rhi_error(ErrorCode::cmd_timer_state, "{}: timer '{}' was not begun in this list", where(), t->name);
    st.open_timers.erase(it);
    return {};
  }
};

Status Device::validate(const CommandList& list, WriteTracker& writes) const {
  CommandValidator v{*this, list, writes,
                     list.name().empty() ? std::string_view("<unnamed list>") : list.name()};
  const auto cmds = list.commands();
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    v.index = i;
    v.current = &cmds[i];
    BRUME_TRY(visit_command(v, cmds[i]));
  }
  const ListState& st = v.st;
  if (st.in_pass) return rhi_error(ErrorCode::cmd_pass_state, "{}: ends with a render pass open", v.list_name);
  if (st.debug_depth != 0)
    return rhi_error(ErrorCode::cmd_debug_group, "{}: ends with {} debug group(s) open", v.list_name, st.debug_depth);
  if (!st.open_timers.empty())
    return rhi_error(ErrorCode::cmd_timer_state, "{}: ends with {} timer(s) running", v.list_name,
                     st.open_timers.size());
  return {};
}

}  // namespace brume::rhi

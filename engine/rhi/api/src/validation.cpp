// The validation layer for command lists: replays a list's state machine against the device's records.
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
};

bool attaches(const FramebufferInfo& fb, TextureHandle t) {
  for (std::uint32_t i = 0; i < fb.color_count; ++i)
    if (fb.desc.colors[i].texture == t) return true;
  return fb.desc.depth.texture == t;
}

}  // namespace

Status Device::validate(const CommandList& list) const {
  ListState st;
  const std::string_view list_name = list.name().empty() ? std::string_view("<unnamed list>") : list.name();
  const auto cmds = list.commands();
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    const Command& c = cmds[i];
    // Prefix of every message: which list, which command.
    const auto where = [&] { return fmt::format("{}[{}] {}", list_name, i, command_name(c)); };
    const auto stale = [&](std::string_view field) {
      return rhi_error(ErrorCode::stale_handle, "{}: {} is a stale or invalid handle", where(), field);
    };
    const auto not_in_pass = [&]() -> Status {
      if (st.in_pass) return rhi_error(ErrorCode::cmd_inside_pass, "{}: inside a render pass", where());
      return {};
    };
    const auto buffer_binding = [&](BufferHandle h, BufferUsage usage, std::string_view usage_name, std::uint64_t offset,
                                    std::uint64_t size, std::uint32_t alignment) -> Result<const BufferInfo*> {
      const BufferInfo* b = buffers_.get(h);
      if (b == nullptr) return stale("buffer");
      if (!has(b->usage, usage))
        return rhi_error(ErrorCode::cmd_buffer_usage, "{}: buffer '{}' lacks {} usage", where(), b->name, usage_name);
      if (offset >= b->size || size > b->size - offset)
        return rhi_error(ErrorCode::buffer_range, "{}: offset {} size {} outside buffer '{}' of {} bytes", where(),
                         offset, size, b->name, b->size);
      if (alignment > 1 && offset % alignment != 0)
        return rhi_error(ErrorCode::buffer_range, "{}: offset {} of buffer '{}' is not a multiple of {}", where(), offset,
                         b->name, alignment);
      return b;
    };

    Status result = std::visit(
        [&](const auto& x) -> Status {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, cmd::BeginRenderPass>) {
            if (st.in_pass) return rhi_error(ErrorCode::cmd_pass_state, "{}: a render pass is already open", where());
            if (list.render_pass(x).framebuffer.valid() || list.render_pass(x).framebuffer.generation != 0) {
              const FramebufferInfo* fb = framebuffers_.get(list.render_pass(x).framebuffer);
              if (fb == nullptr) return stale("framebuffer");
              for (std::uint32_t k = 0; k < fb->color_count; ++k)
                if (!textures_.contains(fb->desc.colors[k].texture))
                  return rhi_error(ErrorCode::stale_handle, "{}: framebuffer '{}' colour {} was destroyed", where(),
                                   fb->name, k);
              if (fb->desc.depth.texture.valid() && !textures_.contains(fb->desc.depth.texture))
                return rhi_error(ErrorCode::stale_handle, "{}: framebuffer '{}' depth was destroyed", where(), fb->name);
              st.fb = fb;
            } else {
              if (!caps_.default_framebuffer)
                return rhi_error(ErrorCode::unsupported, "{}: no framebuffer given and the device has no window",
                                 where());
              st.fb = nullptr;
            }
            st.in_pass = true;
            st.feedback_dirty = true;
          } else if constexpr (std::is_same_v<T, cmd::EndRenderPass>) {
            if (!st.in_pass) return rhi_error(ErrorCode::cmd_pass_state, "{}: no render pass is open", where());
            st.in_pass = false;
            st.fb = nullptr;
          } else if constexpr (std::is_same_v<T, cmd::BindPipeline>) {
            const PipelineInfo* p = pipelines_.get(x.pipeline);
            if (p == nullptr) return stale("pipeline");
            if (!shaders_.contains(p->shader))
              return rhi_error(ErrorCode::stale_handle, "{}: pipeline '{}' uses a destroyed shader", where(), p->name);
            st.pipeline = p;
          } else if constexpr (std::is_same_v<T, cmd::BindVertexBuffer>) {
            if (x.slot >= kMaxVertexBuffers)
              return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (max {})", where(), x.slot,
                               kMaxVertexBuffers - 1);
            auto b = buffer_binding(x.buffer, BufferUsage::vertex, "vertex", x.offset, 0, 1);
            if (!b) return b.error();
            st.vertex_bound |= 1u << x.slot;
          } else if constexpr (std::is_same_v<T, cmd::BindIndexBuffer>) {
            auto b = buffer_binding(x.buffer, BufferUsage::index, "index", x.offset, 0,
                                    x.type == IndexType::uint16 ? 2u : 4u);
            if (!b) return b.error();
            st.index_bound = true;
          } else if constexpr (std::is_same_v<T, cmd::BindUniformBuffer>) {
            if (x.slot >= std::min<std::uint32_t>(caps_.max_uniform_bindings, 16))
              return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                               caps_.max_uniform_bindings);
            auto b = buffer_binding(x.buffer, BufferUsage::uniform, "uniform", x.offset, x.size,
                                    caps_.uniform_offset_alignment);
            if (!b) return b.error();
            const std::uint64_t bytes = x.size != 0 ? x.size : (*b)->size - x.offset;
            if (bytes > caps_.max_uniform_block_size)
              return rhi_error(ErrorCode::cmd_uniform_size, "{}: {} bytes bound (device allows {})", where(), bytes,
                               caps_.max_uniform_block_size);
          } else if constexpr (std::is_same_v<T, cmd::BindStorageBuffer>) {
            if (x.slot >= std::min<std::uint32_t>(caps_.max_storage_bindings, 16))
              return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                               caps_.max_storage_bindings);
            auto b = buffer_binding(x.buffer, BufferUsage::storage, "storage", x.offset, x.size,
                                    caps_.storage_offset_alignment);
            if (!b) return b.error();
          } else if constexpr (std::is_same_v<T, cmd::BindTexture>) {
            if (x.slot >= std::min<std::uint32_t>(caps_.max_texture_bindings, 16))
              return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                               caps_.max_texture_bindings);
            const TextureInfo* t = textures_.get(x.texture);
            if (t == nullptr) return stale("texture");
            const SamplerDesc* s = samplers_.get(x.sampler);
            if (s == nullptr) return stale("sampler");
            if (!has(t->usage, TextureUsage::sampled))
              return rhi_error(ErrorCode::cmd_texture_usage, "{}: texture '{}' lacks sampled usage", where(), t->name);
            if (is_integer(t->format) && (s->min_filter == Filter::linear || s->mag_filter == Filter::linear ||
                                          s->mip_filter == MipFilter::linear))
              return rhi_error(ErrorCode::cmd_texture_usage,
                               "{}: integer texture '{}' with a linear-filtering sampler (GL would make it incomplete)",
                               where(), t->name);
            if (s->compare && !is_depth(t->format))
              return rhi_error(ErrorCode::cmd_texture_usage, "{}: comparison sampler on non-depth texture '{}'", where(),
                               t->name);
            st.textures[x.slot] = x.texture;
            st.feedback_dirty = true;
          } else if constexpr (std::is_same_v<T, cmd::BindImage>) {
            if (x.slot >= std::min<std::uint32_t>(caps_.max_image_bindings, 8))
              return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                               caps_.max_image_bindings);
            const TextureInfo* t = textures_.get(x.texture);
            if (t == nullptr) return stale("texture");
            if (!has(t->usage, TextureUsage::storage))
              return rhi_error(ErrorCode::cmd_texture_usage, "{}: texture '{}' lacks storage usage", where(), t->name);
            if (x.mip >= t->mip_levels)
              return rhi_error(ErrorCode::texture_region, "{}: mip {} of texture '{}' which has {}", where(), x.mip,
                               t->name, t->mip_levels);
          } else if constexpr (std::is_same_v<T, cmd::PushUniforms>) {
            if (x.slot >= std::min<std::uint32_t>(caps_.max_uniform_bindings, 16))
              return rhi_error(ErrorCode::cmd_binding_slot, "{}: slot {} (device allows {})", where(), x.slot,
                               caps_.max_uniform_bindings);
            if (x.data.size == 0 || x.data.size > caps_.max_uniform_block_size)
              return rhi_error(ErrorCode::cmd_uniform_size, "{}: {} bytes (needs 1..{})", where(), x.data.size,
                               caps_.max_uniform_block_size);
          } else if constexpr (std::is_same_v<T, cmd::SetViewport>) {
            if (!st.in_pass) return rhi_error(ErrorCode::cmd_outside_pass, "{}: outside a render pass", where());
          } else if constexpr (std::is_same_v<T, cmd::Draw> || std::is_same_v<T, cmd::DrawIndexed>) {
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
            if constexpr (std::is_same_v<T, cmd::DrawIndexed>) {
              if (!st.index_bound)
                return rhi_error(ErrorCode::cmd_missing_binding, "{}: no index buffer bound", where());
            }
            const std::uint32_t fb_colors = st.fb != nullptr ? st.fb->color_count : 1u;
            if (g.color_targets > fb_colors)
              return rhi_error(ErrorCode::cmd_framebuffer_mismatch,
                               "{}: pipeline '{}' writes {} colour targets, the framebuffer has {}", where(),
                               st.pipeline->name, g.color_targets, fb_colors);
            if (st.feedback_dirty && st.fb != nullptr) {
              for (std::uint32_t k = 0; k < st.textures.size(); ++k)
                if (st.textures[k].valid() && attaches(*st.fb, st.textures[k]))
                  return rhi_error(ErrorCode::cmd_framebuffer_mismatch,
                                   "{}: texture slot {} samples an attachment of framebuffer '{}' (feedback loop)",
                                   where(), k, st.fb->name);
              st.feedback_dirty = false;
            }
          } else if constexpr (std::is_same_v<T, cmd::Dispatch>) {
            BRUME_TRY(not_in_pass());
            if (st.pipeline == nullptr || !st.pipeline->compute)
              return rhi_error(ErrorCode::cmd_no_pipeline, "{}: no compute pipeline bound", where());
            const Uint3 g = x.groups;
            const std::uint32_t m = caps_.max_compute_group_count;
            if (g.x == 0 || g.y == 0 || g.z == 0 || g.x > m || g.y > m || g.z > m)
              return rhi_error(ErrorCode::cmd_dispatch_size, "{}: {}x{}x{} groups (each needs 1..{})", where(), g.x, g.y,
                               g.z, m);
            const Uint3 l = shaders_.get(st.pipeline->shader)->local_size;
            const std::uint64_t n =
                std::uint64_t{g.x} * l.x * std::uint64_t{g.y} * l.y * std::uint64_t{g.z} * l.z;
            if (n >= 0xffffffffull)
              return rhi_error(ErrorCode::cmd_dispatch_size, "{}: {} invocations (limit 2^32 - 1)", where(), n);
          } else if constexpr (std::is_same_v<T, cmd::Barrier>) {
            if (!any(x.flags)) return rhi_error(ErrorCode::cmd_barrier_empty, "{}: no flag set", where());
          } else if constexpr (std::is_same_v<T, cmd::UpdateBuffer>) {
            BRUME_TRY(not_in_pass());
            const BufferInfo* b = buffers_.get(x.buffer);
            if (b == nullptr) return stale("buffer");
            if (x.offset > b->size || x.data.size > b->size - x.offset)
              return rhi_error(ErrorCode::buffer_range, "{}: offset {} + {} bytes > size {} of buffer '{}'", where(),
                               x.offset, x.data.size, b->size, b->name);
          } else if constexpr (std::is_same_v<T, cmd::CopyBuffer>) {
            BRUME_TRY(not_in_pass());
            const BufferInfo* s = buffers_.get(x.src);
            if (s == nullptr) return stale("src");
            const BufferInfo* d = buffers_.get(x.dst);
            if (d == nullptr) return stale("dst");
            if (x.src_offset > s->size || x.size > s->size - x.src_offset || x.dst_offset > d->size ||
                x.size > d->size - x.dst_offset)
              return rhi_error(ErrorCode::buffer_range, "{}: {} bytes from '{}'+{} to '{}'+{} leave a buffer", where(),
                               x.size, s->name, x.src_offset, d->name, x.dst_offset);
            if (x.src == x.dst && x.src_offset < x.dst_offset + x.size && x.dst_offset < x.src_offset + x.size)
              return rhi_error(ErrorCode::buffer_range, "{}: source and destination ranges of '{}' overlap", where(),
                               s->name);
          } else if constexpr (std::is_same_v<T, cmd::CopyTexture>) {
            BRUME_TRY(not_in_pass());
            if (!textures_.contains(x.src)) return stale("src");
            if (!textures_.contains(x.dst)) return stale("dst");
            TextureRegion r;
            BRUME_TRY(detail::check_region(*this, x.src, x.src_region, where(), r));
            const TextureInfo& s = *textures_.get(x.src);
            const TextureInfo& d = *textures_.get(x.dst);
            if (s.format != d.format)
              return rhi_error(ErrorCode::cmd_copy_mismatch, "{}: formats {} -> {}", where(), to_string(s.format),
                               to_string(d.format));
            TextureRegion dr{x.dst_mip, x.dst_x, x.dst_y, x.dst_z, r.width, r.height, r.depth};
            TextureRegion ignored;
            if (Status ds = detail::check_region(*this, x.dst, dr, where(), ignored); !ds)
              return rhi_error(ErrorCode::cmd_copy_mismatch, "{}: the copy does not fit texture '{}': {}", where(),
                               d.name, ds.error().message);
            if (x.src == x.dst && x.src_region.mip == x.dst_mip)
              return rhi_error(ErrorCode::cmd_copy_mismatch, "{}: copy within one mip level of '{}'", where(), s.name);
          } else if constexpr (std::is_same_v<T, cmd::PushDebugGroup>) {
            ++st.debug_depth;
          } else if constexpr (std::is_same_v<T, cmd::PopDebugGroup>) {
            if (st.debug_depth == 0)
              return rhi_error(ErrorCode::cmd_debug_group, "{}: no debug group is open", where());
            --st.debug_depth;
          } else if constexpr (std::is_same_v<T, cmd::DebugLabel>) {
          } else if constexpr (std::is_same_v<T, cmd::BeginTimer>) {
            const TimerInfo* t = timers_.get(x.timer);
            if (t == nullptr) return stale("timer");
            if (timer_open_[x.timer.index] ||
                std::find(st.open_timers.begin(), st.open_timers.end(), x.timer.index) != st.open_timers.end())
              return rhi_error(ErrorCode::cmd_timer_state, "{}: timer '{}' is already running", where(), t->name);
            st.open_timers.push_back(x.timer.index);
          } else if constexpr (std::is_same_v<T, cmd::EndTimer>) {
            const TimerInfo* t = timers_.get(x.timer);
            if (t == nullptr) return stale("timer");
            auto it = std::find(st.open_timers.begin(), st.open_timers.end(), x.timer.index);
            if (it == st.open_timers.end())
              return rhi_error(ErrorCode::cmd_timer_state, "{}: timer '{}' was not begun in this list", where(), t->name);
            st.open_timers.erase(it);
          }
          return {};
        },
        c);
    if (!result) return result.error();
  }
  if (st.in_pass) return rhi_error(ErrorCode::cmd_pass_state, "{}: ends with a render pass open", list_name);
  if (st.debug_depth != 0)
    return rhi_error(ErrorCode::cmd_debug_group, "{}: ends with {} debug group(s) open", list_name, st.debug_depth);
  if (!st.open_timers.empty())
    return rhi_error(ErrorCode::cmd_timer_state, "{}: ends with {} timer(s) running", list_name, st.open_timers.size());
  return {};
}

}  // namespace brume::rhi

// NullDevice implementation: host-memory resources, the canonical trace and CPU-kernel dispatch.
#include "brume/rhi/null/null_device.hpp"

#include <algorithm>
#include <cstring>
#include <iterator>

#include "brume/jobs/job_system.hpp"
#include "null_raster.hpp"

namespace brume::rhi {

namespace {

std::string_view bytes_view(std::span<const std::byte> b) {
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

std::string usage_text(BufferUsage u) {
  std::string s;
  const auto add = [&](BufferUsage f, std::string_view n) {
    if (!has(u, f)) return;
    if (!s.empty()) s.push_back('|');
    s.append(n);
  };
  add(BufferUsage::vertex, "vertex");
  add(BufferUsage::index, "index");
  add(BufferUsage::uniform, "uniform");
  add(BufferUsage::storage, "storage");
  return s;
}

std::string_view type_text(TextureType t) {
  switch (t) {
    case TextureType::tex2d: return "2d";
    case TextureType::tex2d_array: return "2d_array";
    case TextureType::tex3d: return "3d";
    case TextureType::cube: return "cube";
  }
  return "?";
}

// Per-kind creation-order names ("buf3"): ordinal by handle index of the live occupant.
struct Names {
  std::vector<std::uint32_t> ordinal;
  std::uint32_t next = 0;
  std::uint32_t assign(std::uint32_t index) {
    if (ordinal.size() <= index) ordinal.resize(index + 1);
    return ordinal[index] = next++;
  }
  [[nodiscard]] std::uint32_t of(std::uint32_t index) const { return ordinal[index]; }
};

struct HostTexture {
  std::vector<std::vector<std::byte>> mips;
};

class NullDeviceImpl final : public NullDevice {
 public:
  explicit NullDeviceImpl(const NullDeviceDesc& desc) : NullDevice(desc.capabilities), desc_(desc) {}
  ~NullDeviceImpl() override { destroy_all(); }

  std::string_view backend_name() const override { return "null"; }
  std::string_view trace() const override { return trace_; }
  std::uint64_t trace_hash() const override { return fnv1a64(trace_); }
  void clear_trace() override { trace_.clear(); }
  std::uint64_t draw_count() const override { return draws_; }
  std::uint64_t dispatch_count() const override { return dispatches_; }

 protected:
  // Hot-path trace line (draws and binds): integers through fmt::format_int, no format parsing.
  template <class... Parts>
  void fast_line(const Parts&... parts) {
    if (!desc_.record_trace) return;
    (append_part(parts), ...);
    trace_.push_back('\n');
  }
  void append_part(std::string_view s) { trace_.append(s); }
  void append_part(const char* s) { trace_.append(s); }
  void append_part(char c) { trace_.push_back(c); }
  template <class I>
    requires std::is_integral_v<I>
  void append_part(I v) {
    const fmt::format_int f(v);
    trace_.append(f.data(), f.size());
  }

  template <class... Args>
  void line(fmt::format_string<Args...> f, Args&&... args) {
    if (!desc_.record_trace) return;
    fmt::format_to(std::back_inserter(trace_), f, std::forward<Args>(args)...);
    trace_.push_back('\n');
  }

  // ---- creation ----
  Status backend_create(BufferHandle h, const BufferDesc& d) override {
    if (buffers_.size() <= h.index) buffers_.resize(h.index + 1);
    buffers_[h.index].assign(d.size, std::byte{0});
    if (!d.initial_data.empty()) std::memcpy(buffers_[h.index].data(), d.initial_data.data(), d.size);
    const auto n = buffer_names_.assign(h.index);
    line("create_buffer buf{} '{}' size={} usage={} data={:016x}", n, buffer_info(h)->name, d.size,
         usage_text(d.usage), d.initial_data.empty() ? 0 : fnv1a64(bytes_view(d.initial_data)));
    return {};
  }
  Status backend_create(TextureHandle h, const TextureDesc& d) override {
    if (textures_.size() <= h.index) textures_.resize(h.index + 1);
    HostTexture& t = textures_[h.index];
    t.mips.clear();
    for (std::uint32_t m = 0; m < d.mip_levels; ++m) {
      const std::uint64_t depth =
          d.type == TextureType::tex3d ? mip_extent(d.depth_or_layers, m) : d.depth_or_layers;
      t.mips.emplace_back(std::uint64_t{mip_extent(d.width, m)} * mip_extent(d.height, m) * depth *
                              texel_size(d.format),
                          std::byte{0});
    }
    const auto n = texture_names_.assign(h.index);
    line("create_texture tex{} '{}' {} {} {}x{}x{} mips={} usage={}", n, texture_info(h)->name, type_text(d.type),
         to_string(d.format), d.width, d.height, d.depth_or_layers, d.mip_levels,
         static_cast<std::uint32_t>(d.usage));
    return {};
  }
  Status backend_create(SamplerHandle h, const SamplerDesc& d) override {
    const auto n = sampler_names_.assign(h.index);
    line("create_sampler smp{} filter={}{}{} wrap={}{}{} lod={}..{} aniso={} compare={}", n,
         static_cast<int>(d.min_filter), static_cast<int>(d.mag_filter), static_cast<int>(d.mip_filter),
         static_cast<int>(d.wrap_u), static_cast<int>(d.wrap_v), static_cast<int>(d.wrap_w), d.min_lod, d.max_lod,
         d.max_anisotropy, d.compare ? static_cast<int>(d.compare_op) : -1);
    return {};
  }
  Status backend_create(ShaderHandle h, const ShaderDesc& d) override {
    const auto n = shader_names_.assign(h.index);
    const ShaderInfo& s = *shader_info(h);
    line("create_shader shd{} '{}' vs={:016x} gs={:016x} fs={:016x} cs={:016x} local={}x{}x{} kernel={}", n, s.name,
         fnv1a64(d.vertex.source), fnv1a64(d.geometry.source), fnv1a64(d.fragment.source),
         fnv1a64(d.compute.source), s.local_size.x, s.local_size.y, s.local_size.z, s.cpu_kernel ? 1 : 0);
    return {};
  }
  Status backend_create(PipelineHandle h, const PipelineInfo& p) override {
    const auto n = pipeline_names_.assign(h.index);
    if (p.compute) {
      line("create_compute_pipeline pip{} '{}' shd{}", n, p.name, shader_names_.of(p.shader.index));
      return {};
    }
    const GraphicsPipelineDesc& g = p.graphics;
    std::string layout;
    for (std::uint32_t i = 0; i < kMaxVertexAttributes; ++i) {
      const VertexAttribute& a = g.vertex_layout.attributes[i];
      if (a.format == VertexFormat::none) continue;
      fmt::format_to(std::back_inserter(layout), " a{}={}@{}+{}/{}{}", i, static_cast<int>(a.format), a.buffer_slot,
                     a.offset, g.vertex_layout.buffers[a.buffer_slot].stride,
                     g.vertex_layout.buffers[a.buffer_slot].per_instance ? "i" : "");
    }
    std::string blend;
    for (std::uint32_t i = 0; i < g.color_targets; ++i) blend += static_cast<char>('0' + static_cast<int>(g.blend[i]));
    line("create_graphics_pipeline pip{} '{}' shd{} prim={} cull={} front={} poly={} depth={}{}{}{} targets={} "
         "blend={}{}",
         n, p.name, shader_names_.of(p.shader.index), static_cast<int>(g.primitive), static_cast<int>(g.raster.cull),
         static_cast<int>(g.raster.front_face), static_cast<int>(g.raster.polygon), g.depth.test ? 1 : 0,
         g.depth.write ? 1 : 0, static_cast<int>(g.depth.compare), g.depth.clamp ? 1 : 0, g.color_targets, blend,
         layout);
    return {};
  }
  Status backend_create(FramebufferHandle h, const FramebufferInfo& f) override {
    const auto n = framebuffer_names_.assign(h.index);
    std::string att;
    const auto add = [&](const Attachment& a, std::string_view what) {
      fmt::format_to(std::back_inserter(att), " {}=tex{}/m{}/l{}{}", what, texture_names_.of(a.texture.index), a.mip,
                     a.layer, a.layered ? "*" : "");
    };
    for (std::uint32_t i = 0; i < f.color_count; ++i) add(f.desc.colors[i], fmt::format("c{}", i));
    if (f.desc.depth.texture.valid()) add(f.desc.depth, "d");
    line("create_framebuffer fb{} '{}' {}x{}{}", n, f.name, f.width, f.height, att);
    return {};
  }
  Status backend_create(TimerHandle h, const TimerInfo& t) override {
    const auto n = timer_names_.assign(h.index);
    line("create_timer tmr{} '{}'", n, t.name);
    return {};
  }

  // ---- destruction ----
  void backend_destroy(BufferHandle h) override {
    line("destroy buf{}", buffer_names_.of(h.index));
    buffers_[h.index] = {};
  }
  void backend_destroy(TextureHandle h) override {
    line("destroy tex{}", texture_names_.of(h.index));
    textures_[h.index] = {};
  }
  void backend_destroy(SamplerHandle h) override { line("destroy smp{}", sampler_names_.of(h.index)); }
  void backend_destroy(ShaderHandle h) override { line("destroy shd{}", shader_names_.of(h.index)); }
  void backend_destroy(PipelineHandle h) override { line("destroy pip{}", pipeline_names_.of(h.index)); }
  void backend_destroy(FramebufferHandle h) override { line("destroy fb{}", framebuffer_names_.of(h.index)); }
  void backend_destroy(TimerHandle h) override { line("destroy tmr{}", timer_names_.of(h.index)); }

  // ---- transfers ----
  Status backend_update_buffer(BufferHandle h, std::uint64_t offset, std::span<const std::byte> data) override {
    std::memcpy(buffers_[h.index].data() + offset, data.data(), data.size());
    line("update_buffer buf{} +{} {}B #{:016x}", buffer_names_.of(h.index), offset, data.size(),
         fnv1a64(bytes_view(data)));
    return {};
  }
  Status backend_update_texture(TextureHandle h, const TextureRegion& r, std::span<const std::byte> data) override {
    copy_region(h, r, data, /*to_texture=*/true, {});
    line("update_texture tex{} m{} ({},{},{}) {}x{}x{} #{:016x}", texture_names_.of(h.index), r.mip, r.x, r.y, r.z,
         r.width, r.height, r.depth, fnv1a64(bytes_view(data)));
    return {};
  }
  Status backend_read_buffer(BufferHandle h, std::uint64_t offset, std::span<std::byte> out) override {
    std::memcpy(out.data(), buffers_[h.index].data() + offset, out.size());
    line("read_buffer buf{} +{} {}B", buffer_names_.of(h.index), offset, out.size());
    return {};
  }
  Status backend_read_texture(TextureHandle h, const TextureRegion& r, std::span<std::byte> out) override {
    copy_region(h, r, {}, /*to_texture=*/false, out);
    line("read_texture tex{} m{} ({},{},{}) {}x{}x{}", texture_names_.of(h.index), r.mip, r.x, r.y, r.z, r.width,
         r.height, r.depth);
    return {};
  }
  Result<std::optional<std::uint64_t>> backend_timer_result(TimerHandle) override {
    return std::optional<std::uint64_t>(0);  // no GPU, no GPU time
  }

  Status backend_timer_mark(TimerHandle h, bool end) override {
    line("{} tmr{}", end ? "end_timer" : "begin_timer", timer_names_.of(h.index));
    return {};
  }

  Status backend_submit(const CommandList& list) override;

 private:
  struct Executor;

  // Moves a tightly packed region between host data and a texture mip.
  void copy_region(TextureHandle h, const TextureRegion& r, std::span<const std::byte> in, bool to_texture,
                   std::span<std::byte> out) {
    const TextureInfo& t = *texture_info(h);
    std::vector<std::byte>& mip = textures_[h.index].mips[r.mip];
    const std::size_t ts = texel_size(t.format);
    const std::size_t w = mip_extent(t.width, r.mip), hh = mip_extent(t.height, r.mip);
    const std::size_t row = r.width * ts;
    for (std::uint32_t z = 0; z < r.depth; ++z)
      for (std::uint32_t y = 0; y < r.height; ++y) {
        const std::size_t tex_off = (((r.z + z) * hh + (r.y + y)) * w + r.x) * ts;
        const std::size_t host_off = (std::size_t{z} * r.height + y) * row;
        if (to_texture)
          std::memcpy(mip.data() + tex_off, in.data() + host_off, row);
        else
          std::memcpy(out.data() + host_off, mip.data() + tex_off, row);
      }
  }

  KernelImage image_of(TextureHandle h, std::uint32_t mip) {
    const TextureInfo& t = *texture_info(h);
    KernelImage img;
    img.format = t.format;
    img.width = mip_extent(t.width, mip);
    img.height = mip_extent(t.height, mip);
    img.depth = t.type == TextureType::tex3d ? mip_extent(t.depth_or_layers, mip) : t.depth_or_layers;
    img.bytes = textures_[h.index].mips[mip];
    return img;
  }

  // The pass's targets and viewport for the rasteriser (no host targets on the default framebuffer).
  void set_pass_targets(null_raster::DrawState& s, const RenderPassDesc& d) {
    s.color_count = 0;
    s.depth = {};
    s.target_width = s.target_height = 0;
    s.viewport = d.viewport;
    if (!d.framebuffer.valid()) return;
    const FramebufferInfo& fb = *framebuffer_info(d.framebuffer);
    const auto target = [&](const Attachment& a) {
      return null_raster::Target{image_of(a.texture, a.mip), a.layered ? 0 : a.layer};
    };
    for (std::uint32_t k = 0; k < fb.color_count; ++k) s.colors[k] = target(fb.desc.colors[k]);
    s.color_count = fb.color_count;
    if (fb.desc.depth.texture.valid()) s.depth = target(fb.desc.depth);
    s.target_width = fb.width;
    s.target_height = fb.height;
    if (s.viewport.width == 0) s.viewport.width = fb.width;
    if (s.viewport.height == 0) s.viewport.height = fb.height;
  }

  void clear_attachment(const Attachment& a, const std::array<float, 4>& value) {
    const KernelImage img = image_of(a.texture, a.mip);
    const std::uint32_t z0 = a.layered ? 0 : a.layer;
    const std::uint32_t z1 = a.layered ? img.depth : a.layer + 1;
    for (std::uint32_t z = z0; z < z1; ++z)
      for (std::uint32_t y = 0; y < img.height; ++y)
        for (std::uint32_t x = 0; x < img.width; ++x) {
          if (is_depth(img.format))
            img.write(x, y, z, value[0]);
          else
            img.store(x, y, z, value);
        }
  }

  NullDeviceDesc desc_;
  std::string trace_;
  std::vector<std::vector<std::byte>> buffers_;
  std::vector<HostTexture> textures_;
  Names buffer_names_, texture_names_, sampler_names_, shader_names_, pipeline_names_, framebuffer_names_,
      timer_names_;
  std::uint64_t draws_ = 0;
  std::uint64_t dispatches_ = 0;
  null_raster::Rasterizer rasterizer_{desc_.jobs};
};

// Executes one validated list: one handler per command (visit_command refuses a missing one).
struct NullDeviceImpl::Executor {
  NullDeviceImpl& dev;
  const CommandList& list;
  const PipelineInfo* pipeline = nullptr;
  KernelBindings bind{};
  null_raster::DrawState raster{};

  void operator()(const cmd::BeginRenderPass& x) {
    const RenderPassDesc& d = list.render_pass(x);
    dev.set_pass_targets(raster, d);
    if (!d.framebuffer.valid()) {
      dev.line("  begin_render_pass default vp=({},{},{}x{})", d.viewport.x, d.viewport.y, d.viewport.width,
               d.viewport.height);
      return;
    }
    std::string loads;
    const FramebufferInfo& fb = *dev.framebuffer_info(d.framebuffer);
    for (std::uint32_t k = 0; k < fb.color_count; ++k) {
      const ColorLoad& l = d.colors[k];
      fmt::format_to(std::back_inserter(loads), " c{}={}", k, static_cast<int>(l.op));
      if (l.op == LoadOp::clear) {
        fmt::format_to(std::back_inserter(loads), "({},{},{},{})", l.clear[0], l.clear[1], l.clear[2], l.clear[3]);
        dev.clear_attachment(fb.desc.colors[k], l.clear);
      }
    }
    if (fb.desc.depth.texture.valid()) {
      fmt::format_to(std::back_inserter(loads), " d={}", static_cast<int>(d.depth_op));
      if (d.depth_op == LoadOp::clear) {
        fmt::format_to(std::back_inserter(loads), "({})", d.clear_depth);
        dev.clear_attachment(fb.desc.depth, {d.clear_depth, 0.0f, 0.0f, 0.0f});
      }
    }
    dev.line("  begin_render_pass fb{} vp=({},{},{}x{}){}", dev.framebuffer_names_.of(d.framebuffer.index),
             d.viewport.x, d.viewport.y, d.viewport.width, d.viewport.height, loads);
  }
  void operator()(const cmd::EndRenderPass&) { dev.line("  end_render_pass"); }
  void operator()(const cmd::BindPipeline& x) {
    pipeline = dev.pipeline_info(x.pipeline);
    dev.fast_line("  bind_pipeline pip", dev.pipeline_names_.of(x.pipeline.index));
  }
  void operator()(const cmd::BindVertexBuffer& x) {
    raster.vertex_buffers[x.slot] = std::span<const std::byte>(dev.buffers_[x.buffer.index]).subspan(x.offset);
    dev.fast_line("  bind_vertex_buffer ", x.slot, " buf", dev.buffer_names_.of(x.buffer.index), " +", x.offset);
  }
  void operator()(const cmd::BindIndexBuffer& x) {
    raster.index_buffer = std::span<const std::byte>(dev.buffers_[x.buffer.index]).subspan(x.offset);
    raster.index_type = x.type;
    dev.fast_line("  bind_index_buffer buf", dev.buffer_names_.of(x.buffer.index), ' ',
                  x.type == IndexType::uint16 ? 16 : 32, " +", x.offset);
  }
  void operator()(const cmd::BindUniformBuffer& x) {
    auto& data = dev.buffers_[x.buffer.index];
    const std::size_t size = x.size != 0 ? x.size : data.size() - x.offset;
    bind.uniform_buffers[x.slot] = std::span<const std::byte>(data).subspan(x.offset, size);
    dev.line("  bind_uniform_buffer {} buf{} +{} {}B", x.slot, dev.buffer_names_.of(x.buffer.index), x.offset, size);
  }
  void operator()(const cmd::BindStorageBuffer& x) {
    auto& data = dev.buffers_[x.buffer.index];
    const std::size_t size = x.size != 0 ? x.size : data.size() - x.offset;
    bind.storage_buffers[x.slot] = std::span<std::byte>(data).subspan(x.offset, size);
    dev.line("  bind_storage_buffer {} buf{} +{} {}B", x.slot, dev.buffer_names_.of(x.buffer.index), x.offset, size);
  }
  void operator()(const cmd::BindTexture& x) {
    bind.textures[x.slot] = dev.image_of(x.texture, 0);
    bind.samplers[x.slot] = dev.sampler_desc(x.sampler);
    dev.line("  bind_texture {} tex{} smp{}", x.slot, dev.texture_names_.of(x.texture.index),
             dev.sampler_names_.of(x.sampler.index));
  }
  void operator()(const cmd::BindImage& x) {
    bind.images[x.slot] = dev.image_of(x.texture, x.mip);
    dev.line("  bind_image {} tex{} m{} {}", x.slot, dev.texture_names_.of(x.texture.index), x.mip,
             static_cast<int>(x.access));
  }
  void operator()(const cmd::PushUniforms& x) {
    bind.uniform_buffers[x.slot] = list.bytes(x.data);
    dev.line("  push_uniforms {} {}B #{:016x}", x.slot, x.data.size, fnv1a64(bytes_view(list.bytes(x.data))));
  }
  void operator()(const cmd::SetViewport& x) {
    raster.viewport = x.viewport;
    dev.line("  set_viewport {},{} {}x{}", x.viewport.x, x.viewport.y, x.viewport.width, x.viewport.height);
  }
  void operator()(const cmd::Draw& x) {
    ++dev.draws_;
    dev.fast_line("  draw ", x.vertex_count, ' ', x.instance_count, ' ', x.first_vertex, ' ', x.first_instance);
    if (!dev.desc_.execute_kernels) return;
    dev.rasterizer_.draw(raster, pipeline->graphics, dev.shader_info(pipeline->shader)->cpu_raster, bind,
                         {x.vertex_count, x.instance_count, x.first_vertex, 0, x.first_instance, false});
  }
  void operator()(const cmd::DrawIndexed& x) {
    ++dev.draws_;
    dev.fast_line("  draw_indexed ", x.index_count, ' ', x.instance_count, ' ', x.first_index, ' ', x.base_vertex, ' ',
                  x.first_instance);
    if (!dev.desc_.execute_kernels) return;
    dev.rasterizer_.draw(raster, pipeline->graphics, dev.shader_info(pipeline->shader)->cpu_raster, bind,
                         {x.index_count, x.instance_count, x.first_index, x.base_vertex, x.first_instance, true});
  }
  void operator()(const cmd::Dispatch& x) {
    ++dev.dispatches_;
    dev.line("  dispatch {}x{}x{}", x.groups.x, x.groups.y, x.groups.z);
    const ShaderInfo& sh = *dev.shader_info(pipeline->shader);
    KernelGrid grid;
    grid.group_count = x.groups;
    grid.local_size = sh.local_size;
    grid.global_size = {x.groups.x * sh.local_size.x, x.groups.y * sh.local_size.y, x.groups.z * sh.local_size.z};
    grid.invocation_count = grid.global_size.x * grid.global_size.y * grid.global_size.z;
    if (!dev.desc_.execute_kernels) return;
    const KernelContext ctx{bind, grid};
    const CpuKernel& kernel = sh.cpu_kernel;
    if (dev.desc_.jobs != nullptr)
      dev.desc_.jobs->parallel_for(grid.invocation_count, std::max(1u, dev.desc_.kernel_grain),
                                   [&](std::uint32_t b, std::uint32_t e) { kernel(ctx, b, e); });
    else
      kernel(ctx, 0, grid.invocation_count);
  }
  void operator()(const cmd::Barrier& x) { dev.line("  barrier {}", static_cast<std::uint32_t>(x.flags)); }
  void operator()(const cmd::UpdateBuffer& x) {
    std::memcpy(dev.buffers_[x.buffer.index].data() + x.offset, list.bytes(x.data).data(), x.data.size);
    dev.line("  update_buffer buf{} +{} {}B #{:016x}", dev.buffer_names_.of(x.buffer.index), x.offset, x.data.size,
             fnv1a64(bytes_view(list.bytes(x.data))));
  }
  void operator()(const cmd::CopyBuffer& x) {
    std::memmove(dev.buffers_[x.dst.index].data() + x.dst_offset, dev.buffers_[x.src.index].data() + x.src_offset,
                 x.size);
    dev.line("  copy_buffer buf{}+{} buf{}+{} {}B", dev.buffer_names_.of(x.src.index), x.src_offset,
             dev.buffer_names_.of(x.dst.index), x.dst_offset, x.size);
  }
  void operator()(const cmd::CopyTexture& x) {
    const TextureRegion r = dev.resolve_region(x.src, x.src_region);
    std::vector<std::byte> tmp(region_bytes(dev.texture_info(x.src)->format, r));
    dev.copy_region(x.src, r, {}, false, tmp);
    const TextureRegion dr{x.dst_mip, x.dst_x, x.dst_y, x.dst_z, r.width, r.height, r.depth};
    dev.copy_region(x.dst, dr, tmp, true, {});
    dev.line("  copy_texture tex{} m{} ({},{},{}) {}x{}x{} -> tex{} m{} ({},{},{})",
             dev.texture_names_.of(x.src.index), r.mip, r.x, r.y, r.z, r.width, r.height, r.depth,
             dev.texture_names_.of(x.dst.index), x.dst_mip, x.dst_x, x.dst_y, x.dst_z);
  }
  void operator()(const cmd::PushDebugGroup& x) { dev.line("  push_debug_group '{}'", list.text(x.name)); }
  void operator()(const cmd::PopDebugGroup&) { dev.line("  pop_debug_group"); }
  void operator()(const cmd::DebugLabel& x) { dev.line("  debug_label '{}'", list.text(x.name)); }
  void operator()(const cmd::BeginTimer& x) { dev.line("  begin_timer tmr{}", dev.timer_names_.of(x.timer.index)); }
  void operator()(const cmd::EndTimer& x) { dev.line("  end_timer tmr{}", dev.timer_names_.of(x.timer.index)); }
};

Status NullDeviceImpl::backend_submit(const CommandList& list) {
  // Pre-pass: every dispatch must have a CPU kernel, checked before anything executes.
  {
    const PipelineInfo* bound = nullptr;
    for (std::size_t i = 0; i < list.commands().size(); ++i) {
      const Command& c = list.commands()[i];
      if (const auto* b = std::get_if<cmd::BindPipeline>(&c)) bound = pipeline_info(b->pipeline);
      if (std::holds_alternative<cmd::Dispatch>(c) && !shader_info(bound->shader)->cpu_kernel)
        return rhi_error(ErrorCode::shader_no_kernel, "{}[{}] dispatch: shader '{}' has no CPU kernel",
                         list.name().empty() ? "<unnamed list>" : list.name(), i, shader_info(bound->shader)->name);
    }
  }

  line("submit '{}' {} commands", list.name(), list.size());
  Executor exec{*this, list};
  for (const Command& c : list.commands()) visit_command(exec, c);
  return {};
}

}  // namespace

std::unique_ptr<NullDevice> create_null_device(const NullDeviceDesc& desc) {
  return std::make_unique<NullDeviceImpl>(desc);
}

}  // namespace brume::rhi

// Frame-graph resources, command lists and timer queries over the RHI.
#include "brume/render/rhi_frame_backend.hpp"

#include "brume/base/log.hpp"
#include "brume/render/render_error.hpp"

namespace brume::render {

Result<rhi::Format> to_rhi_format(graph::TextureFormat f) {
  using G = graph::TextureFormat;
  switch (f) {
    case G::kRGBA8: return rhi::Format::rgba8;
    case G::kR8: return rhi::Format::r8;
    case G::kRG8: return rhi::Format::rg8;
    case G::kR16F: return rhi::Format::r16f;
    case G::kRG16F: return rhi::Format::rg16f;
    case G::kRGBA16F: return rhi::Format::rgba16f;
    case G::kR32F: return rhi::Format::r32f;
    case G::kRG32F: return rhi::Format::rg32f;
    case G::kRGBA32F: return rhi::Format::rgba32f;
    case G::kR32Uint: return rhi::Format::r32ui;
    case G::kDepth32F: return rhi::Format::depth32f;
    case G::kDepth24Stencil8: return rhi::Format::depth24;
    case G::kRGBA8Srgb:
    case G::kR11G11B10F: break;
  }
  return make_error(RenderErrc::unsupported_format, "graph texture format {} has no RHI equivalent", static_cast<int>(f));
}

rhi::TextureUsage to_rhi_usage(graph::TextureUsage u) {
  using G = graph::TextureUsage;
  rhi::TextureUsage r = rhi::TextureUsage::none;
  if (graph::has_any(u, G::sampled)) r = r | rhi::TextureUsage::sampled;
  if (graph::has_any(u, G::storage_read | G::storage_write)) r = r | rhi::TextureUsage::storage;
  if (graph::has_any(u, G::color_target | G::depth_target)) r = r | rhi::TextureUsage::render_target;
  return r;
}

rhi::BufferUsage to_rhi_usage(graph::BufferUsage u) {
  using G = graph::BufferUsage;
  rhi::BufferUsage r = rhi::BufferUsage::none;
  if (graph::has_any(u, G::uniform)) r = r | rhi::BufferUsage::uniform;
  if (graph::has_any(u, G::storage_read | G::storage_write)) r = r | rhi::BufferUsage::storage;
  if (graph::has_any(u, G::vertex)) r = r | rhi::BufferUsage::vertex;
  if (graph::has_any(u, G::index)) r = r | rhi::BufferUsage::index;
  return r;
}

rhi::BarrierFlags to_rhi_barriers(graph::BarrierFlags f) {
  using G = graph::BarrierFlags;
  rhi::BarrierFlags r = rhi::BarrierFlags::none;
  if (graph::has_any(f, G::storage_buffer)) r = r | rhi::BarrierFlags::storage_buffer;
  if (graph::has_any(f, G::image)) r = r | rhi::BarrierFlags::image;
  if (graph::has_any(f, G::texture_fetch)) r = r | rhi::BarrierFlags::texture_fetch;
  if (graph::has_any(f, G::uniform)) r = r | rhi::BarrierFlags::uniform;
  if (graph::has_any(f, G::vertex_index)) r = r | rhi::BarrierFlags::vertex_index;
  if (graph::has_any(f, G::framebuffer)) r = r | rhi::BarrierFlags::framebuffer;
  if (graph::has_any(f, G::transfer)) r = r | rhi::BarrierFlags::transfer;
  return r;
}

RhiFrameBackend::RhiFrameBackend(rhi::Device& device) : device_(device) {
  timers_.resize(kTimerFrames);
  timer_frame_.assign(kTimerFrames, ~std::uint64_t{0});
}

RhiFrameBackend::~RhiFrameBackend() {
  for (auto& frame : timers_)
    for (auto t : frame) (void)device_.destroy(t);
}

void RhiFrameBackend::begin_frame(std::uint64_t frame, std::uint32_t pass_count) {
  frame_ = frame;
  if (lists_.size() < pass_count) lists_.resize(pass_count);
  if (!device_.capabilities().timer_queries) return;
  const std::size_t slot = frame % kTimerFrames;
  auto& t = timers_[slot];
  while (t.size() < pass_count) {
    auto h = device_.create_timer(fmt::format("pass-timer-{}-{}", slot, t.size()));
    if (!h) {
      BRUME_LOG_WARN("timer query unavailable: {}", h.error().message);
      return;
    }
    t.push_back(*h);
  }
  timer_frame_[slot] = frame;
}

Status RhiFrameBackend::take_submit_status() { return std::exchange(submit_status_, Status{}); }

Result<std::uint64_t> RhiFrameBackend::create_texture(const graph::TextureDesc& desc, graph::TextureUsage usage,
                                                      std::string_view debug_name) {
  auto format = to_rhi_format(desc.format);
  if (!format) return format.error().with_context(debug_name);
  rhi::TextureDesc d;
  d.name = debug_name;
  d.type = desc.dimension == graph::TextureDimension::k3D       ? rhi::TextureType::tex3d
           : desc.dimension == graph::TextureDimension::k2DArray ? rhi::TextureType::tex2d_array
                                                                  : rhi::TextureType::tex2d;
  d.format = *format;
  d.width = desc.width;
  d.height = desc.height;
  d.depth_or_layers = desc.dimension == graph::TextureDimension::k3D ? desc.depth : desc.layers;
  d.mip_levels = desc.mip_levels;
  d.usage = to_rhi_usage(usage);
  if (!rhi::any(d.usage)) d.usage = rhi::TextureUsage::sampled;
  auto h = device_.create_texture(d);
  if (!h) return h.error();
  return id_of(*h);
}

Result<std::uint64_t> RhiFrameBackend::create_buffer(const graph::BufferDesc& desc, graph::BufferUsage usage,
                                                     std::string_view debug_name) {
  rhi::BufferUsage u = to_rhi_usage(usage);
  if (!rhi::any(u)) u = rhi::BufferUsage::storage;
  auto h = device_.create_buffer({.name = debug_name, .size = desc.size, .usage = u});
  if (!h) return h.error();
  return id_of(*h);
}

void RhiFrameBackend::destroy_texture(std::uint64_t id) { (void)device_.destroy(texture_of(id)); }
void RhiFrameBackend::destroy_buffer(std::uint64_t id) { (void)device_.destroy(buffer_of(id)); }

graph::CommandListRef RhiFrameBackend::open(std::uint32_t position, std::string_view pass_name,
                                            const graph::PassBarriers& barriers) {
  rhi::CommandList* list = nullptr;
  {
    // lists_ is sized in begin_frame; the lock only guards a late resize for graphs that grew.
    std::lock_guard lock(lists_mutex_);
    if (lists_.size() <= position) lists_.resize(position + 1);
    if (!lists_[position]) lists_[position] = std::make_unique<rhi::CommandList>();
    list = lists_[position].get();
  }
  list->reset(pass_name);
  const auto& t = timers_[frame_ % kTimerFrames];
  if (position < t.size()) list->begin_timer(t[position]);
  list->push_debug_group(pass_name);
  if (record_barriers_ && barriers.before != graph::BarrierFlags::none) list->barrier(to_rhi_barriers(barriers.before));
  return {list, &typeid(rhi::CommandList)};
}

void RhiFrameBackend::submit(std::uint32_t position, graph::CommandListRef ref, const graph::PassBarriers& barriers) {
  auto* list = static_cast<rhi::CommandList*>(ref.list);
  if (record_barriers_ && barriers.after != graph::BarrierFlags::none) list->barrier(to_rhi_barriers(barriers.after));
  list->pop_debug_group();
  const auto& t = timers_[frame_ % kTimerFrames];
  if (position < t.size()) list->end_timer(t[position]);
  Status s = device_.submit(*list);
  if (!s && submit_status_) submit_status_ = s.error().with_context(fmt::format("pass '{}'", list->name()));
}

bool RhiFrameBackend::read_results(std::uint64_t frame, std::span<double> gpu_ms) {
  const std::size_t slot = frame % kTimerFrames;
  if (timer_frame_[slot] != frame) return false;  // no timers, or the slot was reused since
  const auto& t = timers_[slot];
  if (t.size() < gpu_ms.size()) return false;
  std::vector<double> ms(gpu_ms.size());
  for (std::size_t i = 0; i < gpu_ms.size(); ++i) {
    auto r = device_.timer_result(t[i]);
    if (!r || !r->has_value()) return false;
    ms[i] = static_cast<double>(**r) * 1e-6;
  }
  std::copy(ms.begin(), ms.end(), gpu_ms.begin());
  return true;
}

}  // namespace brume::render

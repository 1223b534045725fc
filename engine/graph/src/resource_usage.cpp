// Usage → barrier bits, and the text forms of usages and barrier sets.
#include "brume/graph/resource_usage.hpp"

#include <array>
#include <string_view>

namespace brume::graph {

namespace {

template <class E, std::size_t N>
std::string join_bits(E set, const std::array<std::string_view, N>& names) {
  std::string out;
  const auto bits = static_cast<std::uint32_t>(set);
  for (std::size_t i = 0; i < N; ++i) {
    if ((bits & (1u << i)) == 0) continue;
    if (!out.empty()) out += '|';
    out += names[i];
  }
  if ((bits >> N) != 0) {
    if (!out.empty()) out += '|';
    out += "unknown";
  }
  return out.empty() ? std::string("none") : out;
}

constexpr std::array<std::string_view, 7> kTextureUsageNames = {
    "sampled", "storage_read", "storage_write", "color_target", "depth_target", "copy_src", "copy_dst"};
constexpr std::array<std::string_view, 7> kBufferUsageNames = {
    "uniform", "storage_read", "storage_write", "vertex", "index", "copy_src", "copy_dst"};
constexpr std::array<std::string_view, 7> kBarrierNames = {
    "storage_buffer", "image", "texture_fetch", "uniform", "vertex_index", "framebuffer", "transfer"};

}  // namespace

BarrierFlags barrier_flags_for(TextureUsage u) {
  BarrierFlags f = BarrierFlags::none;
  if (has_any(u, TextureUsage::sampled)) f |= BarrierFlags::texture_fetch;
  if (has_any(u, TextureUsage::storage_read | TextureUsage::storage_write)) f |= BarrierFlags::image;
  if (has_any(u, TextureUsage::color_target | TextureUsage::depth_target)) f |= BarrierFlags::framebuffer;
  if (has_any(u, TextureUsage::copy_src | TextureUsage::copy_dst)) f |= BarrierFlags::transfer;
  return f;
}

BarrierFlags barrier_flags_for(BufferUsage u) {
  BarrierFlags f = BarrierFlags::none;
  if (has_any(u, BufferUsage::uniform)) f |= BarrierFlags::uniform;
  if (has_any(u, BufferUsage::storage_read | BufferUsage::storage_write)) f |= BarrierFlags::storage_buffer;
  if (has_any(u, BufferUsage::vertex | BufferUsage::index)) f |= BarrierFlags::vertex_index;
  if (has_any(u, BufferUsage::copy_src | BufferUsage::copy_dst)) f |= BarrierFlags::transfer;
  return f;
}

std::string to_string(TextureUsage usage) { return join_bits(usage, kTextureUsageNames); }
std::string to_string(BufferUsage usage) { return join_bits(usage, kBufferUsageNames); }
std::string to_string(BarrierFlags flags) { return join_bits(flags, kBarrierNames); }

}  // namespace brume::graph

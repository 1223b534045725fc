// The CPU readers of the light buffer and tile grid, the twins of lights.glsl's walkers.
#include "brume/render/light_records.hpp"

#include <algorithm>
#include <cstring>

#include "brume/base/assert.hpp"

namespace brume::render {

LightBufferView::LightBufferView(const rhi::KernelBindings& b) {
  const std::span<const std::byte> bytes = b.storage_buffers[BRUME_SSBO_LIGHTS];
  BRUME_ASSERT(bytes.size() >= sizeof(LightBufferHeader), "light buffer not bound at BRUME_SSBO_LIGHTS");
  std::memcpy(&header_, bytes.data(), sizeof(header_));
  records_ = bytes.subspan(sizeof(LightBufferHeader));
  BRUME_ASSERT(header_.counts.x >= 0 && records_.size() >= std::size_t(header_.counts.x) * sizeof(LightRecord),
               "light buffer smaller than its count");
}

LightRecord LightBufferView::light(int i) const {
  BRUME_ASSERT(i >= 0 && i < header_.counts.x, "light index out of range");
  LightRecord r;
  std::memcpy(&r, records_.data() + std::size_t(i) * sizeof(LightRecord), sizeof(r));
  return r;
}

LightGridView::LightGridView(const rhi::KernelBindings& b) {
  const std::span<const std::byte> bytes = b.storage_buffers[BRUME_SSBO_LIGHT_GRID];
  BRUME_ASSERT(bytes.size() >= sizeof(LightGridHeader), "light grid not bound at BRUME_SSBO_LIGHT_GRID");
  std::memcpy(&header_, bytes.data(), sizeof(header_));
  const std::span<const std::byte> rest = bytes.subspan(sizeof(LightGridHeader));
  BRUME_ASSERT(reinterpret_cast<std::uintptr_t>(rest.data()) % alignof(std::uint32_t) == 0, "misaligned light grid");
  data_ = {reinterpret_cast<const std::uint32_t*>(rest.data()), rest.size() / sizeof(std::uint32_t)};
}

std::uint32_t LightGridView::tile(float x, float y) const {
  // uint(float) truncates like GLSL's conversion for the non-negative window coordinates.
  const std::uint32_t tx = std::min(static_cast<std::uint32_t>(x) / header_.dims.z, header_.dims.x - 1u);
  const std::uint32_t ty = std::min(static_cast<std::uint32_t>(y) / header_.dims.z, header_.dims.y - 1u);
  return ty * header_.dims.x + tx;
}

std::uint32_t LightGridView::count(std::uint32_t t) const {
  BRUME_ASSERT(2u * t + 1u < data_.size(), "light grid tile out of range");
  return data_[2u * t + 1u];
}

int LightGridView::light(std::uint32_t t, std::uint32_t k) const {
  const std::uint32_t at = data_[2u * t] + k;
  BRUME_ASSERT(k < count(t) && at < data_.size(), "light grid list index out of range");
  return static_cast<int>(data_[at]);
}

}  // namespace brume::render

// CpuKernel: the C++ twin of a compute shader, run by the null device over the dispatch grid on the job system.
//
// The kernel sees the same bindings the shader would (storage buffers, uniform buffers incl. pushed
// uniforms, storage images, sampled textures), as host memory. It is called with a range
// [begin, end) of flattened global invocation ids (x fastest, then y, then z); chunks run in
// parallel, so a kernel must write only what its own invocations own (no shared memory, no
// cross-invocation races) -- then results are bit-identical for every thread count.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <span>

#include "brume/base/assert.hpp"
#include "brume/rhi/format.hpp"

namespace brume::rhi {

struct SamplerDesc;  // types.hpp

struct Uint3 {
  std::uint32_t x = 0, y = 0, z = 0;
  friend constexpr bool operator==(Uint3, Uint3) = default;
};

// One mip level of a texture in host memory, tightly packed (x fastest, then y, then layer/slice).
struct KernelImage {
  Format format = Format::undefined;
  std::uint32_t width = 0, height = 0, depth = 0;  // depth: slices (3-D) or layers (array, cube)
  std::span<std::byte> bytes{};

  [[nodiscard]] bool bound() const { return format != Format::undefined; }
  [[nodiscard]] std::size_t offset(std::uint32_t x, std::uint32_t y, std::uint32_t z) const {
    BRUME_ASSERT(x < width && y < height && z < depth, "KernelImage texel out of range");
    return ((std::size_t{z} * height + y) * width + x) * texel_size(format);
  }
  // Raw access; T must be exactly one texel (e.g. std::uint32_t for r32ui, float[4] for rgba32f).
  template <class T>
  [[nodiscard]] T read(std::uint32_t x, std::uint32_t y, std::uint32_t z = 0) const {
    BRUME_ASSERT(sizeof(T) == texel_size(format), "KernelImage::read: T is not one texel");
    T v;
    std::memcpy(&v, bytes.data() + offset(x, y, z), sizeof(T));
    return v;
  }
  template <class T>
  void write(std::uint32_t x, std::uint32_t y, std::uint32_t z, const T& v) const {
    BRUME_ASSERT(sizeof(T) == texel_size(format), "KernelImage::write: T is not one texel");
    std::memcpy(bytes.data() + offset(x, y, z), &v, sizeof(T));
  }
  // Converting access as GLSL imageLoad/imageStore see it for float and unorm formats: missing
  // channels load as (0, 0, 0, 1). Stores round unorm to nearest and 16F to nearest-even; GL
  // leaves 16F rounding to the driver (llvmpipe rounds toward zero), so a GL twin of a kernel
  // may differ by one binary16 step per stored value.
  [[nodiscard]] std::array<float, 4> load(std::uint32_t x, std::uint32_t y, std::uint32_t z = 0) const;
  void store(std::uint32_t x, std::uint32_t y, std::uint32_t z, const std::array<float, 4>& v) const;
};

// What is bound when the dispatch is recorded. Unbound entries are empty.
struct KernelBindings {
  std::array<std::span<std::byte>, 16> storage_buffers{};
  std::array<std::span<const std::byte>, 16> uniform_buffers{};
  std::array<KernelImage, 8> images{};     // storage images at the bound mip level
  std::array<KernelImage, 16> textures{};  // sampled textures, mip 0
  // The sampler bound with textures[i] (cpu_sampling.hpp reads its filter and wrap); nullptr when unbound.
  std::array<const SamplerDesc*, 16> samplers{};

  // Typed views; a binding that is missing or too small is a programming error of the kernel.
  template <class T>
  [[nodiscard]] std::span<T> storage(std::uint32_t slot) const {
    BRUME_ASSERT(slot < storage_buffers.size() && !storage_buffers[slot].empty(), "kernel: storage buffer not bound");
    BRUME_ASSERT(reinterpret_cast<std::uintptr_t>(storage_buffers[slot].data()) % alignof(T) == 0,
                 "kernel: misaligned storage buffer");
    return {reinterpret_cast<T*>(storage_buffers[slot].data()), storage_buffers[slot].size() / sizeof(T)};
  }
  template <class T>
  [[nodiscard]] T uniform(std::uint32_t slot) const {
    BRUME_ASSERT(slot < uniform_buffers.size() && uniform_buffers[slot].size() >= sizeof(T),
                 "kernel: uniform buffer not bound or smaller than T");
    T v;
    std::memcpy(&v, uniform_buffers[slot].data(), sizeof(T));
    return v;
  }
  [[nodiscard]] const KernelImage& image(std::uint32_t slot) const {
    BRUME_ASSERT(slot < images.size() && images[slot].bound(), "kernel: image not bound");
    return images[slot];
  }
  [[nodiscard]] const KernelImage& texture(std::uint32_t slot) const {
    BRUME_ASSERT(slot < textures.size() && textures[slot].bound(), "kernel: texture not bound");
    return textures[slot];
  }
};

struct KernelGrid {
  Uint3 group_count{};
  Uint3 local_size{};
  Uint3 global_size{};  // group_count * local_size
  std::uint32_t invocation_count = 0;

  [[nodiscard]] Uint3 global_id(std::uint32_t flat) const {
    return {flat % global_size.x, (flat / global_size.x) % global_size.y, flat / (global_size.x * global_size.y)};
  }
  [[nodiscard]] Uint3 group_id(std::uint32_t flat) const {
    const Uint3 g = global_id(flat);
    return {g.x / local_size.x, g.y / local_size.y, g.z / local_size.z};
  }
  [[nodiscard]] Uint3 local_id(std::uint32_t flat) const {
    const Uint3 g = global_id(flat);
    return {g.x % local_size.x, g.y % local_size.y, g.z % local_size.z};
  }
};

struct KernelContext {
  const KernelBindings& bindings;
  const KernelGrid& grid;
};

// Called with [begin, end) of flattened global invocation ids.
using CpuKernel = std::function<void(const KernelContext& ctx, std::uint32_t begin, std::uint32_t end)>;

}  // namespace brume::rhi

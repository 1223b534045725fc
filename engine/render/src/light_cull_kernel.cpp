// light_cull.comp's CPU twin: per tile, the depth range and the list of point and spot lights that reach it.
#include <cstring>

#include "brume/render/light_cull.hpp"
#include "brume/render/shader_bindings.h"

namespace brume::render {

rhi::CpuKernel light_cull_kernel() {
  return [](const rhi::KernelContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const rhi::KernelBindings& b = ctx.bindings;
    const auto block = b.uniform<LightCullBlock>(BRUME_UBO_PASS);
    const std::span<std::byte> light_bytes = b.storage_buffers[BRUME_SSBO_LIGHTS];
    const std::span<std::byte> grid_bytes = b.storage_buffers[BRUME_SSBO_LIGHT_GRID];
    BRUME_ASSERT(light_bytes.size() >= sizeof(LightBufferHeader) && grid_bytes.size() >= sizeof(LightGridHeader),
                 "light_cull_kernel: light buffer or grid not bound");
    LightBufferHeader header;
    std::memcpy(&header, light_bytes.data(), sizeof(header));
    const std::size_t local = static_cast<std::size_t>(header.counts.y) + static_cast<std::size_t>(header.counts.z);
    BRUME_ASSERT(local == block.grid.w, "light_cull_kernel: max_per_tile must be the number of local lights");
    BRUME_ASSERT(reinterpret_cast<std::uintptr_t>(light_bytes.data() + sizeof(LightBufferHeader)) % alignof(LightRecord) == 0,
                 "light_cull_kernel: misaligned light records");
    const std::span<const LightRecord> lights{
        reinterpret_cast<const LightRecord*>(light_bytes.data() + sizeof(LightBufferHeader)), local};
    const std::span<std::uint32_t> data{reinterpret_cast<std::uint32_t*>(grid_bytes.data() + sizeof(LightGridHeader)),
                                        (grid_bytes.size() - sizeof(LightGridHeader)) / sizeof(std::uint32_t)};
    const rhi::KernelImage& depth = b.texture(BRUME_TEX_GBUFFER_DEPTH);
    const std::uint32_t tiles = block.grid.x * block.grid.y;
    for (std::uint32_t i = begin; i < end; ++i) {
      const rhi::Uint3 lid = ctx.grid.local_id(i);
      if (lid.x != 0 || lid.y != 0) continue;  // the group's first invocation owns the tile
      const rhi::Uint3 tile = ctx.grid.group_id(i);
      if (tile.x >= block.grid.x || tile.y >= block.grid.y) continue;
      const std::uint32_t t = tile.y * block.grid.x + tile.x;
      if (t == 0) {
        const LightGridHeader h{block.grid};
        std::memcpy(grid_bytes.data(), &h, sizeof(h));
      }
      const std::uint32_t offset = 2u * tiles + t * block.grid.w;
      const TileDepthRange range = tile_depth_range(block, depth, tile.x, tile.y);
      data[2u * t] = offset;
      data[2u * t + 1u] = cull_tile(block, lights, tile.x, tile.y, range, data.subspan(offset, block.grid.w));
    }
  };
}

}  // namespace brume::render

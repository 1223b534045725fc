// Creating filled textures: create-and-fill, float tables (2-D/3-D, sliced into RGBA), and the graph desc of an RHI texture.
//
// A technique's look-up tables are interleaved float arrays with any number of channels
// (texel-major: ((z * height + y) * width + x) * channels + c); the GPU wants them as r32f,
// rg32f or rgba32f textures of at most four channels. These helpers are the one place that
// slices, checks sizes and uploads, so a module's init is a list of tables.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/texture_desc.hpp"
#include "brume/rhi/device.hpp"

namespace brume::render {

// Creates `desc` and fills mip 0 with `data` (the whole level, tightly packed). Nothing is left
// behind on failure: a texture whose upload failed is destroyed before the error returns.
[[nodiscard]] Result<rhi::TextureHandle> create_filled_texture(rhi::Device& device, const rhi::TextureDesc& desc,
                                                               std::span<const std::byte> data);

// Channels [first, first + components) of an interleaved table with `channels` per texel,
// packed `components` per texel; channels past the table's end read 0.
[[nodiscard]] std::vector<float> slice_channels(std::span<const float> texels, int channels, int first,
                                                int components);

struct FloatTableDesc {
  std::string_view name{};
  rhi::TextureType type = rhi::TextureType::tex2d;  // tex2d or tex3d
  std::uint32_t width = 0, height = 0;
  std::uint32_t depth = 1;  // slices of a tex3d; 1 for tex2d
  int channels = 4;         // interleaved channels per texel in the source array
  int first_channel = 0;    // the first channel this texture holds
  int components = 4;       // 1 (r32f), 2 (rg32f) or 4 (rgba32f)
};

// Uploads the slice of `texels` that `desc` names as a sampled float texture. The source size
// must be width * height * depth * channels; errors name the table and the mismatch.
[[nodiscard]] Result<rhi::TextureHandle> create_float_table(rhi::Device& device, const FloatTableDesc& desc,
                                                            std::span<const float> texels);

// The graph format that denotes the same texel layout as an RHI format (undefined has none).
[[nodiscard]] Result<graph::TextureFormat> graph_format_of(rhi::Format format);
// The graph desc of an existing RHI texture (dimension, size, mips and its real format), for
// importing it into a frame graph.
[[nodiscard]] Result<graph::TextureDesc> graph_desc_of(const rhi::TextureInfo& info);

}  // namespace brume::render

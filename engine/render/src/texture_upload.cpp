// Filled textures and float tables over the RHI, and the RHI -> graph texture description.
#include "brume/base/assert.hpp"
#include "brume/render/texture_upload.hpp"
#include "brume/render/render_error.hpp"

namespace brume::render {

Result<rhi::TextureHandle> create_filled_texture(rhi::Device& device, const rhi::TextureDesc& desc,
                                                 std::span<const std::byte> data) {
  auto t = device.create_texture(desc);
  BRUME_TRY(t);
  if (Status s = device.update_texture(*t, {}, data); !s) {
    (void)device.destroy(*t);
    return s.error();
  }
  return t;
}

std::vector<float> slice_channels(std::span<const float> texels, int channels, int first, int components) {
  BRUME_ASSERT(channels > 0 && first >= 0 && components > 0, "slice_channels: bad channel layout");
  const auto ch = static_cast<std::size_t>(channels), n = static_cast<std::size_t>(components);
  const std::size_t count = texels.size() / ch;
  std::vector<float> out(count * n, 0.0f);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t src = static_cast<std::size_t>(first) + c;
      if (src < ch) out[i * n + c] = texels[i * ch + src];
    }
  return out;
}

Result<rhi::TextureHandle> create_float_table(rhi::Device& device, const FloatTableDesc& d,
                                              std::span<const float> texels) {
  if (d.type != rhi::TextureType::tex2d && d.type != rhi::TextureType::tex3d)
    return make_error(RenderErrc::invalid_desc, "float table '{}': only 2-D and 3-D tables are supported", d.name);
  if (d.type == rhi::TextureType::tex2d && d.depth != 1)
    return make_error(RenderErrc::invalid_desc, "float table '{}': a 2-D table has depth 1, got {}", d.name, d.depth);
  if (d.width == 0 || d.height == 0 || d.depth == 0)
    return make_error(RenderErrc::invalid_desc, "float table '{}': size {}x{}x{} has a zero extent", d.name, d.width, d.height, d.depth);
  if (d.channels < 1 || d.first_channel < 0 || d.first_channel >= d.channels)
    return make_error(RenderErrc::invalid_desc, "float table '{}': first channel {} outside the table's {} channels", d.name, d.first_channel,
                      d.channels);
  if (d.components != 1 && d.components != 2 && d.components != 4)
    return make_error(RenderErrc::invalid_desc, "float table '{}': components must be 1, 2 or 4, got {}", d.name, d.components);
  const std::size_t expected = std::size_t{d.width} * d.height * d.depth * static_cast<std::size_t>(d.channels);
  if (texels.size() != expected)
    return make_error(RenderErrc::invalid_desc, "float table '{}': {} floats given, {}x{}x{} texels of {} channels need {}", d.name,
                      texels.size(), d.width, d.height, d.depth, d.channels, expected);
  const rhi::Format format = d.components == 1   ? rhi::Format::r32f
                             : d.components == 2 ? rhi::Format::rg32f
                                                 : rhi::Format::rgba32f;
  const std::vector<float> packed = slice_channels(texels, d.channels, d.first_channel, d.components);
  return create_filled_texture(device,
                               {.name = d.name,
                                .type = d.type,
                                .format = format,
                                .width = d.width,
                                .height = d.height,
                                .depth_or_layers = d.depth,
                                .usage = rhi::TextureUsage::sampled},
                               std::as_bytes(std::span(packed)));
}

Result<graph::TextureFormat> graph_format_of(rhi::Format f) {
  using G = graph::TextureFormat;
  switch (f) {
    case rhi::Format::r8: return G::kR8;
    case rhi::Format::rg8: return G::kRG8;
    case rhi::Format::rgba8: return G::kRGBA8;
    case rhi::Format::r16f: return G::kR16F;
    case rhi::Format::rg16f: return G::kRG16F;
    case rhi::Format::rgba16f: return G::kRGBA16F;
    case rhi::Format::r32f: return G::kR32F;
    case rhi::Format::rg32f: return G::kRG32F;
    case rhi::Format::rgba32f: return G::kRGBA32F;
    case rhi::Format::r32ui: return G::kR32Uint;
    case rhi::Format::depth24: return G::kDepth24Stencil8;
    case rhi::Format::depth32f: return G::kDepth32F;
    case rhi::Format::undefined: break;
  }
  return make_error(RenderErrc::unsupported_format, "RHI format {} has no frame-graph equivalent", rhi::to_string(f));
}

Result<graph::TextureDesc> graph_desc_of(const rhi::TextureInfo& info) {
  auto format = graph_format_of(info.format);
  if (!format) return format.error().with_context(fmt::format("texture '{}'", info.name));
  graph::TextureDesc d;
  switch (info.type) {
    case rhi::TextureType::tex2d: d.dimension = graph::TextureDimension::k2D; break;
    case rhi::TextureType::tex3d:
      d.dimension = graph::TextureDimension::k3D;
      d.depth = info.depth_or_layers;
      break;
    case rhi::TextureType::tex2d_array:
      d.dimension = graph::TextureDimension::k2DArray;
      d.layers = info.depth_or_layers;
      break;
    case rhi::TextureType::cube:
      return make_error(RenderErrc::unsupported_format, "texture '{}': cube maps have no frame-graph dimension", info.name);
  }
  d.width = info.width;
  d.height = info.height;
  d.mip_levels = info.mip_levels;
  d.format = *format;
  return d;
}

}  // namespace brume::render

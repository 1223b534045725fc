// TextureDesc: what a frame-graph texture is (2-D, 2-D array or 3-D; size, mips, format), independent of any RHI.
#pragma once

#include <cstdint>

namespace brume::graph {

enum class TextureDimension : std::uint8_t { k2D, k2DArray, k3D };

// Mirrors the formats the RHI offers, by meaning rather than by any API's enum values;
// the render layer maps each to its backend's format.
enum class TextureFormat : std::uint8_t {
  kRGBA8,
  kRGBA8Srgb,
  kR8,
  kRG8,
  kR16F,
  kRG16F,
  kRGBA16F,
  kR32F,
  kRG32F,
  kRGBA32F,
  kR11G11B10F,
  kR32Uint,
  kDepth32F,
  kDepth24Stencil8,
};

[[nodiscard]] constexpr bool is_depth_format(TextureFormat f) {
  return f == TextureFormat::kDepth32F || f == TextureFormat::kDepth24Stencil8;
}

// Default values describe a valid 1x1 RGBA8 2-D texture. A transient is created with the union
// of the TextureUsage its passes declare.
struct TextureDesc {
  TextureDimension dimension = TextureDimension::k2D;
  std::uint32_t width = 1;   // texels
  std::uint32_t height = 1;  // texels
  std::uint32_t depth = 1;   // texels; must be 1 unless k3D
  std::uint32_t layers = 1;  // array layers; must be 1 unless k2DArray
  std::uint32_t mip_levels = 1;
  TextureFormat format = TextureFormat::kRGBA8;

  friend bool operator==(const TextureDesc&, const TextureDesc&) = default;
};

}  // namespace brume::graph

// Validation of names and resource descs at declaration time, with messages naming pass, resource and field.
#include <algorithm>
#include <bit>

#include "graph_state.hpp"

namespace brume::graph::detail {

namespace {
constexpr std::uint32_t kMaxExtent = 65536;  // texels; far beyond any backend's limit, catches garbage

Error desc_error(std::string_view field, std::uint64_t value, std::string_view rule) {
  return make_error(code(GraphErrc::kInvalidDesc), "{} = {} ({})", field, value, rule);
}
}  // namespace

bool is_kebab_case_name(std::string_view name) {
  // module-prefix-name: lowercase/digit words joined by single hyphens, at least two words.
  if (name.empty() || name.front() == '-' || name.back() == '-') return false;
  bool hyphen = false;
  char prev = 0;
  for (char c : name) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (!word && c != '-') return false;
    if (c == '-') {
      if (prev == '-') return false;
      hyphen = true;
    }
    prev = c;
  }
  return hyphen;
}

std::optional<Error> validate_texture_desc(const TextureDesc& d) {
  if (d.width < 1 || d.width > kMaxExtent) return desc_error("width", d.width, "must be in [1, 65536]");
  if (d.height < 1 || d.height > kMaxExtent) return desc_error("height", d.height, "must be in [1, 65536]");
  if (d.dimension == TextureDimension::k3D) {
    if (d.depth < 1 || d.depth > kMaxExtent) return desc_error("depth", d.depth, "must be in [1, 65536] for a 3-D texture");
  } else if (d.depth != 1) {
    return desc_error("depth", d.depth, "must be 1 unless the texture is 3-D");
  }
  if (d.dimension == TextureDimension::k2DArray) {
    if (d.layers < 1 || d.layers > 2048) return desc_error("layers", d.layers, "must be in [1, 2048] for an array");
  } else if (d.layers != 1) {
    return desc_error("layers", d.layers, "must be 1 unless the texture is a 2-D array");
  }
  std::uint32_t largest = std::max(d.width, d.height);
  if (d.dimension == TextureDimension::k3D) largest = std::max(largest, d.depth);
  // A full chain halves the largest extent down to 1 texel: floor(log2(largest)) + 1 levels.
  const auto max_mips = static_cast<std::uint32_t>(std::bit_width(largest));
  if (d.mip_levels < 1 || d.mip_levels > max_mips) {
    return make_error(code(GraphErrc::kInvalidDesc), "mip_levels = {} (must be in [1, {}] for largest extent {})",
                      d.mip_levels, max_mips, largest);
  }
  if (static_cast<std::uint32_t>(d.format) > static_cast<std::uint32_t>(TextureFormat::kDepth24Stencil8)) {
    return desc_error("format", static_cast<std::uint32_t>(d.format), "not a TextureFormat value");
  }
  return std::nullopt;
}

std::optional<Error> validate_buffer_desc(const BufferDesc& d) {
  if (d.size == 0) return desc_error("size", d.size, "must be at least 1 byte");
  return std::nullopt;
}

std::string_view kind_name(ResourceKind k) { return k == ResourceKind::kTexture ? "texture" : "buffer"; }

}  // namespace brume::graph::detail

// Parser of literal compute local sizes (the null device has no compiler to ask).
#include "local_size.hpp"

#include <cctype>
#include <cstdint>

namespace brume::rhi::detail {

namespace {
// Value of `key = <digits>` in text; 0 when absent, nullopt when present but not a literal.
std::optional<std::uint32_t> literal_after(std::string_view text, std::string_view key) {
  const auto at = text.find(key);
  if (at == std::string_view::npos) return 1u;  // GLSL default for an omitted dimension
  std::size_t i = at + key.size();
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i >= text.size() || text[i] != '=') return std::nullopt;
  ++i;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  std::uint64_t v = 0;
  std::size_t digits = 0;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    v = v * 10 + static_cast<std::uint64_t>(text[i] - '0');
    if (v > 0xffffffffull) return std::nullopt;
    ++i;
    ++digits;
  }
  if (digits == 0) return std::nullopt;
  while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
  if (i < text.size() && text[i] != ',' && text[i] != ')') return std::nullopt;  // e.g. "8 * 2"
  return static_cast<std::uint32_t>(v);
}
}  // namespace

std::optional<Uint3> parse_local_size(std::string_view source) {
  // Scan `layout ( ... )` qualifiers; the one naming local_size_* is the work group size.
  std::size_t pos = 0;
  while ((pos = source.find("layout", pos)) != std::string_view::npos) {
    std::size_t i = pos + 6;
    pos = i;
    while (i < source.size() && std::isspace(static_cast<unsigned char>(source[i]))) ++i;
    if (i >= source.size() || source[i] != '(') continue;
    const auto close = source.find(')', i);
    if (close == std::string_view::npos) return std::nullopt;
    const std::string_view inside = source.substr(i + 1, close - i - 1);
    if (inside.find("local_size_") == std::string_view::npos) continue;
    const auto x = literal_after(inside, "local_size_x");
    const auto y = literal_after(inside, "local_size_y");
    const auto z = literal_after(inside, "local_size_z");
    if (!x || !y || !z) return std::nullopt;
    return Uint3{*x, *y, *z};
  }
  return std::nullopt;
}

}  // namespace brume::rhi::detail

// Turns Mesa/NVIDIA shader info logs into "shader <name>: <file>:<line>: <message>" with the failing source line.
#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "brume/rhi/gl/gl_device.hpp"

namespace brume::rhi::gl {

namespace {

struct Location {
  std::uint32_t string = 0;
  std::uint32_t line = 0;
  std::string message;
};

std::optional<std::uint32_t> number(std::string_view s, std::size_t& i) {
  const std::size_t start = i;
  std::uint64_t v = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && v < 0xffffffffull)
    v = v * 10 + static_cast<std::uint64_t>(s[i++] - '0');
  if (i == start) return std::nullopt;
  return static_cast<std::uint32_t>(v);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// Mesa: "0:12(3): error: msg"; NVIDIA: "0(12) : error C1008: msg".
std::optional<Location> parse(std::string_view text) {
  std::size_t i = 0;
  const auto s = number(text, i);
  if (!s || i >= text.size()) return std::nullopt;
  Location loc;
  loc.string = *s;
  if (text[i] == ':') {  // Mesa
    ++i;
    const auto l = number(text, i);
    if (!l || i >= text.size() || text[i] != '(') return std::nullopt;
    loc.line = *l;
    const auto close = text.find(')', i);
    if (close == std::string_view::npos || close + 1 >= text.size() || text[close + 1] != ':') return std::nullopt;
    loc.message = std::string(trim(text.substr(close + 2)));
    return loc;
  }
  if (text[i] == '(') {  // NVIDIA
    ++i;
    const auto l = number(text, i);
    if (!l || i >= text.size() || text[i] != ')') return std::nullopt;
    loc.line = *l;
    const auto colon = text.find(':', i);
    if (colon == std::string_view::npos) return std::nullopt;
    loc.message = std::string(trim(text.substr(colon + 1)));
    return loc;
  }
  return std::nullopt;
}

// The text of `line` of source string `string`, following the #line directives of the resolved source.
std::optional<std::string_view> source_line(std::string_view source, std::uint32_t string, std::uint32_t line) {
  std::uint32_t cur_line = 1, cur_string = 0;
  std::size_t pos = 0;
  while (pos <= source.size()) {
    auto end = source.find('\n', pos);
    if (end == std::string_view::npos) end = source.size();
    const std::string_view text = source.substr(pos, end - pos);
    const std::string_view t = trim(text);
    if (t.substr(0, 5) == "#line") {
      std::size_t i = 5;
      while (i < t.size() && t[i] == ' ') ++i;
      const auto n = number(t, i);
      while (i < t.size() && t[i] == ' ') ++i;
      const auto sn = number(t, i);
      if (n) {
        cur_line = *n;
        if (sn) cur_string = *sn;
      }
    } else {
      if (cur_string == string && cur_line == line) return text;
      ++cur_line;
    }
    if (end == source.size()) break;
    pos = end + 1;
  }
  return std::nullopt;
}

}  // namespace

std::string format_shader_log(std::string_view shader_name, std::string_view stage, std::string_view source,
                              std::span<const std::string_view> files, std::string_view info_log) {
  std::string out;
  std::size_t pos = 0;
  while (pos < info_log.size()) {
    auto end = info_log.find('\n', pos);
    if (end == std::string_view::npos) end = info_log.size();
    const std::string_view raw = trim(info_log.substr(pos, end - pos));
    pos = end + 1;
    if (raw.empty()) continue;
    if (!out.empty()) out += '\n';
    const auto loc = parse(raw);
    if (!loc) {
      out += fmt::format("shader {} ({}): {}", shader_name, stage, raw);
      continue;
    }
    const std::string file = loc->string < files.size() ? std::string(files[loc->string])
                                                        : fmt::format("<{} source {}>", stage, loc->string);
    out += fmt::format("shader {}: {}:{}: {}", shader_name, file, loc->line, loc->message);
    if (const auto text = source_line(source, loc->string, loc->line)) out += fmt::format("\n  > {}", trim(*text));
  }
  return out;
}

}  // namespace brume::rhi::gl

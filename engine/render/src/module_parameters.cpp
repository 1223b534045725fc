// Text parsing and formatting of ParameterSet values, shared by every module so that --set, the
// panels and --help speak one vocabulary and one set of messages.
#include "brume/render/module_parameters.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

#include "brume/render/render_error.hpp"

namespace brume::render {
namespace {

std::string join_choices(const std::vector<std::string>& choices) {
  std::string out;
  for (const std::string& c : choices) {
    if (!out.empty()) out += '|';
    out += c;
  }
  return out;
}

Error bad_value(const ParameterInfo& info, std::string_view value) {
  return make_error(RenderErrc::invalid_parameter, "{}: '{}' is not {}", info.name, value, describe_parameter_range(info));
}

}  // namespace

std::string format_number_parameter(double value) {
  std::array<char, 64> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  if (ec != std::errc{}) return fmt::format("{}", value);
  return std::string(buf.data(), end);
}

std::string format_boolean_parameter(bool value) { return value ? "true" : "false"; }

std::string describe_parameter_range(const ParameterInfo& info) {
  switch (info.kind) {
    case ParameterInfo::Kind::number:
      return fmt::format("a number in [{}, {}]", format_number_parameter(info.min),
                         format_number_parameter(info.max));
    case ParameterInfo::Kind::integer:
      return fmt::format("an integer in [{}, {}]", format_number_parameter(info.min),
                         format_number_parameter(info.max));
    case ParameterInfo::Kind::boolean:
      return "a boolean (true|false)";
    case ParameterInfo::Kind::choice:
      return fmt::format("one of {}", join_choices(info.choices));
  }
  return "a value";
}

Result<double> parse_number_parameter(const ParameterInfo& info, std::string_view value) {
  double x = 0;
  const char* first = value.data();
  const char* last = value.data() + value.size();
  // from_chars rejects a leading '+', which users type.
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  auto [end, ec] = std::from_chars(first, last, x);
  if (value.empty() || ec != std::errc{} || end != last || !std::isfinite(x) || x < info.min || x > info.max)
    return bad_value(info, value);
  return x;
}

Result<int> parse_integer_parameter(const ParameterInfo& info, std::string_view value) {
  long long x = 0;
  const char* first = value.data();
  const char* last = value.data() + value.size();
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  auto [end, ec] = std::from_chars(first, last, x);
  if (value.empty() || ec != std::errc{} || end != last || static_cast<double>(x) < info.min ||
      static_cast<double>(x) > info.max)
    return bad_value(info, value);
  return static_cast<int>(x);
}

Result<bool> parse_boolean_parameter(const ParameterInfo& info, std::string_view value) {
  if (value == "true" || value == "1" || value == "on" || value == "yes") return true;
  if (value == "false" || value == "0" || value == "off" || value == "no") return false;
  return bad_value(info, value);
}

Result<int> parse_choice_parameter(const ParameterInfo& info, std::string_view value) {
  for (std::size_t i = 0; i < info.choices.size(); ++i)
    if (info.choices[i] == value) return static_cast<int>(i);
  return bad_value(info, value);
}

Status validate_parameter_value(const ParameterInfo& info, std::string_view value) {
  switch (info.kind) {
    case ParameterInfo::Kind::number: {
      auto r = parse_number_parameter(info, value);
      if (!r) return r.error();
      return {};
    }
    case ParameterInfo::Kind::integer: {
      auto r = parse_integer_parameter(info, value);
      if (!r) return r.error();
      return {};
    }
    case ParameterInfo::Kind::boolean: {
      auto r = parse_boolean_parameter(info, value);
      if (!r) return r.error();
      return {};
    }
    case ParameterInfo::Kind::choice: {
      auto r = parse_choice_parameter(info, value);
      if (!r) return r.error();
      return {};
    }
  }
  return bad_value(info, value);
}

const ParameterInfo* find_parameter(const std::vector<ParameterInfo>& infos, std::string_view name) {
  for (const ParameterInfo& info : infos)
    if (info.name == name) return &info;
  return nullptr;
}

}  // namespace brume::render

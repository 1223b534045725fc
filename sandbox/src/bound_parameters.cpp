// BoundParameters: lookup by name over closure-bound entries.
#include "bound_parameters.hpp"

#include <array>
#include <charconv>

#include "sandbox_error.hpp"

namespace brume::sandbox {

std::vector<render::ParameterInfo> BoundParameters::parameter_infos() const {
  std::vector<render::ParameterInfo> infos;
  infos.reserve(entries_.size());
  for (const BoundParameter& e : entries_) infos.push_back(e.info);
  return infos;
}

std::string BoundParameters::parameter_value(std::string_view name) const {
  for (const BoundParameter& e : entries_)
    if (e.info.name == name) return e.get();
  return {};
}

Status BoundParameters::set_parameter(std::string_view name, std::string_view value) {
  for (BoundParameter& e : entries_)
    if (e.info.name == name) return e.set(value);
  return make_error(code(SandboxErrc::unknown_parameter), "{}: unknown parameter", name);
}

std::string format_float(float value) {
  std::array<char, 32> buf{};
  auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  if (ec != std::errc{}) return render::format_number_parameter(static_cast<double>(value));
  return std::string(buf.data(), end);
}

BoundParameter bound_number(render::ParameterInfo info, std::function<float*()> target) {
  BoundParameter p;
  p.get = [target] { return format_float(*target()); };
  p.set = [target, info](std::string_view value) -> Status {
    auto x = render::parse_number_parameter(info, value);
    if (!x) return Error{code(SandboxErrc::bad_parameter_value), x.error().message};
    *target() = static_cast<float>(*x);
    return {};
  };
  p.info = std::move(info);
  return p;
}

BoundParameter bound_boolean(render::ParameterInfo info, std::function<bool*()> target) {
  BoundParameter p;
  p.get = [target] { return render::format_boolean_parameter(*target()); };
  p.set = [target, info](std::string_view value) -> Status {
    auto b = render::parse_boolean_parameter(info, value);
    if (!b) return Error{code(SandboxErrc::bad_parameter_value), b.error().message};
    *target() = *b;
    return {};
  };
  p.info = std::move(info);
  return p;
}

}  // namespace brume::sandbox

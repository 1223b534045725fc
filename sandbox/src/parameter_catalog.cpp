// ParameterCatalog: name lookup over the sets, uniqueness and prefix checks, --set parsing.
#include "parameter_catalog.hpp"

#include <algorithm>

#include "sandbox_error.hpp"

namespace brume::sandbox {

Result<ParameterAssignment> parse_assignment(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0)
    return make_error(code(SandboxErrc::usage), "--set: expected NAME=VALUE, got '{}'", text);
  return ParameterAssignment{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

Status ParameterCatalog::add(std::string_view title, render::ParameterSet& set, std::string_view prefix) {
  for (const render::ParameterInfo& info : set.parameter_infos()) {
    if (find(info.name) != nullptr)
      return make_error(SandboxErrc::invalid_parameter_list, "parameter '{}' of '{}' is listed twice", info.name, title);
    if (!prefix.empty() && info.name.rfind(prefix, 0) != 0)
      return make_error(SandboxErrc::invalid_parameter_list, "parameter '{}' of '{}' does not start with '{}'", info.name, title, prefix);
  }
  auto it = std::find_if(groups_.begin(), groups_.end(), [&](const ParameterGroup& g) { return g.title == title; });
  if (it == groups_.end()) it = groups_.insert(groups_.end(), ParameterGroup{std::string(title), {}});
  it->sets.push_back(&set);
  return {};
}

Status ParameterCatalog::add_owned(std::string_view title, std::unique_ptr<render::ParameterSet> set,
                                   std::string_view prefix) {
  BRUME_TRY(add(title, *set, prefix));
  owned_.push_back(std::move(set));
  return {};
}

std::vector<render::ParameterInfo> ParameterCatalog::infos() const {
  std::vector<render::ParameterInfo> out;
  for (const ParameterGroup& g : groups_)
    for (const render::ParameterSet* s : g.sets)
      for (render::ParameterInfo& info : s->parameter_infos()) out.push_back(std::move(info));
  return out;
}

render::ParameterSet* ParameterCatalog::find(std::string_view name) const {
  for (const ParameterGroup& g : groups_)
    for (render::ParameterSet* s : g.sets)
      for (const render::ParameterInfo& info : s->parameter_infos())
        if (info.name == name) return s;
  return nullptr;
}

Result<std::string> ParameterCatalog::value(std::string_view name) const {
  const render::ParameterSet* s = find(name);
  if (s == nullptr) return make_error(code(SandboxErrc::unknown_parameter), "unknown parameter '{}'", name);
  return s->parameter_value(name);
}

Status ParameterCatalog::set(std::string_view name, std::string_view value) {
  render::ParameterSet* s = find(name);
  if (s == nullptr)
    return make_error(code(SandboxErrc::unknown_parameter), "--set {}={}: unknown parameter '{}' (--help lists them)",
                      name, value, name);
  Status st = s->set_parameter(name, value);
  if (st) return {};
  // A module's own error keeps its message; its code becomes the sandbox's, so the user gets
  // the command-line exit status for any rejected value.
  const int c = is_usage_error(st.error().code) ? st.error().code : code(SandboxErrc::bad_parameter_value);
  const std::string& m = st.error().message;
  if (m.rfind(name, 0) == 0) return Error{c, "--set " + m};
  return Error{c, fmt::format("--set {}={}: {}", name, value, m)};
}

Status ParameterCatalog::apply(const std::vector<ParameterAssignment>& assignments) {
  for (const ParameterAssignment& a : assignments) BRUME_TRY(set(a.name, a.value));
  return {};
}

}  // namespace brume::sandbox

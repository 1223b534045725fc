// Formats the catalogue as aligned --help lines.
#include "parameter_help.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace brume::sandbox {

std::string parameter_help(const ParameterCatalog& catalog, const std::string& value_note_for_empty) {
  std::size_t width = 0;
  for (const render::ParameterInfo& info : catalog.infos()) width = std::max(width, info.name.size());
  std::string out;
  for (const ParameterGroup& g : catalog.groups()) {
    out += fmt::format("  {}:\n", g.title);
    for (const render::ParameterSet* s : g.sets) {
      for (const render::ParameterInfo& info : s->parameter_infos()) {
        const std::string value = s->parameter_value(info.name);
        out += fmt::format("    {:<{}}  {}; {} [{}]\n", info.name, width, render::describe_parameter_range(info),
                           info.help, value.empty() ? value_note_for_empty : value);
      }
    }
  }
  return out;
}

}  // namespace brume::sandbox

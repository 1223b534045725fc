// Formats the catalogue as aligned --help lines.
#include "parameter_help.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace brume::sandbox {

std::string parameter_help(const ParameterCatalog& catalog, const std::vector<std::string>& scene_groups,
                           const std::string& scene_note) {
  std::size_t width = 0;
  for (const render::ParameterInfo& info : catalog.infos()) width = std::max(width, info.name.size());
  std::string out;
  for (const ParameterGroup& g : catalog.groups()) {
    out += fmt::format("  {}:\n", g.title);
    const bool from_scene = std::find(scene_groups.begin(), scene_groups.end(), g.title) != scene_groups.end();
    for (const render::ParameterSet* s : g.sets) {
      for (const render::ParameterInfo& info : s->parameter_infos()) {
        const std::string value = from_scene ? scene_note : s->parameter_value(info.name);
        out += fmt::format("    {:<{}}  {}; {} [{}]\n", info.name, width, render::describe_parameter_range(info),
                           info.help, value);
      }
    }
  }
  return out;
}

}  // namespace brume::sandbox

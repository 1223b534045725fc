// The --help section listing every --set parameter, generated from the catalogue so a new
// module's parameters appear without editing the sandbox.
#pragma once

#include <string>
#include <vector>

#include "parameter_catalog.hpp"

namespace brume::sandbox {

// One block per group; per parameter: name, kind and range, help, and the current value, or
// `scene_note` for the groups in `scene_groups`, whose values come from the scene loaded later.
[[nodiscard]] std::string parameter_help(const ParameterCatalog& catalog, const std::vector<std::string>& scene_groups,
                                         const std::string& scene_note);

}  // namespace brume::sandbox

// The --help section listing every --set parameter, generated from the catalogue so a new
// module's parameters appear without editing the sandbox.
#pragma once

#include <string>

#include "parameter_catalog.hpp"

namespace brume::sandbox {

// One block per group; per parameter: name, kind and range, help, and the current value
// (left out where it is empty, as for a medium that comes from the scene).
[[nodiscard]] std::string parameter_help(const ParameterCatalog& catalog, const std::string& value_note_for_empty);

}  // namespace brume::sandbox

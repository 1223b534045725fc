// Error codes of the reference tools' shared kit (the tools row of brume/base/error_ranges.hpp, 9150-9159).
#pragma once

#include "brume/base/error_catalogue.hpp"

namespace brume::reference {

#define BRUME_REFERENCE_ERRORS(X)                                                   \
  X(unknown_device_path, 9150, "a --path names no device this tool knows")          \
  X(device_unavailable, 9151, "the named device cannot be opened in this build or here")
BRUME_ERROR_CATALOGUE(ReferenceErrc, tools, BRUME_REFERENCE_ERRORS);

}  // namespace brume::reference

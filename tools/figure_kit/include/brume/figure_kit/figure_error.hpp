// Error codes of the figure kit (the tools row of brume/base/error_ranges.hpp is 9100-9199).
#pragma once

#include "brume/base/error_catalogue.hpp"

namespace brume::figure_kit {

#define BRUME_FIGURE_KIT_ERRORS(X) X(write_failed, 9100, "a figure file could not be written")
BRUME_ERROR_CATALOGUE(FigureErrc, tools, BRUME_FIGURE_KIT_ERRORS);

}  // namespace brume::figure_kit

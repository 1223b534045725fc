// The SSLPV module's error catalogue (codes tests assert).
//
// error_ranges.hpp has no sslpv row yet; until it gets one, the codes live in the `tools` row,
// 9180-9189, which no other catalogue uses.
#pragma once

#include "brume/base/error.hpp"

namespace brume::sslpv {

#define BRUME_SSLPV_ERRORS(X)                                                                        \
  X(bad_grid, 9180, "a grid's resolution or the propagation settings are not valid")                \
  X(bad_medium, 9181, "a medium parameter (sigma_t, sigma_s', g, cell size) is out of its range")   \
  X(bad_shadow_map, 9182, "a shadow map's field of view, aspect ratio or resolution is not valid")  \
  X(bad_interface, 9183, "a direction, normal or refractive index at an interface is not valid")
BRUME_ERROR_CATALOGUE(SslpvErrc, tools, BRUME_SSLPV_ERRORS);

}  // namespace brume::sslpv

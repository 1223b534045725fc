// The SSLPV module's error catalogue (codes tests assert).
//
// Codes 5300-5399: the sslpv row of engine/base's error_ranges.hpp.
#pragma once

#include "brume/base/error.hpp"

namespace brume::sslpv {

#define BRUME_SSLPV_ERRORS(X)                                                                        \
  X(bad_grid, 5300, "a grid's resolution or the propagation settings are not valid")                \
  X(bad_medium, 5301, "a medium parameter (sigma_t, sigma_s', g, cell size) is out of its range")   \
  X(bad_shadow_map, 5302, "a shadow map's field of view, aspect ratio or resolution is not valid")  \
  X(bad_interface, 5303, "a direction, normal or refractive index at an interface is not valid")    \
  X(unknown_parameter, 5304, "no SSLPV module parameter has this name")
BRUME_ERROR_CATALOGUE(SslpvErrc, sslpv, BRUME_SSLPV_ERRORS);

}  // namespace brume::sslpv

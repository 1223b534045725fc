// Validation of the airlight parameters: every rejection names the component, the field and the value.
#include "brume/airlight/airlight_params.hpp"

#include <cmath>

#include "airlight_constants.h"

namespace brume::airlight {
namespace {
constexpr std::array<const char*, 3> kChannel = {"r", "g", "b"};
}

Status validate_medium_params(const std::array<double, 3>& kt_rgb, double g, double albedo,
                              std::string_view component) {
  for (std::size_t c = 0; c < 3; ++c) {
    if (!std::isfinite(kt_rgb[c]) || kt_rgb[c] < 0.0)
      return make_error(kErrBadExtinction, "{}: extinction.{} = {} (1/m) must be finite and >= 0", component,
                        kChannel[c], kt_rgb[c]);
  }
  if (!std::isfinite(g) || g <= -1.0 || g >= 1.0)
    return make_error(kErrBadAsymmetry, "{}: g = {} must lie in the open interval (-1, 1)", component, g);
  if (!std::isfinite(albedo) || albedo < 0.0 || albedo > 1.0)
    return make_error(kErrBadAlbedo, "{}: albedo = {} must lie in [0, 1]", component, albedo);
  return {};
}

Status validate_point_light(const std::array<double, 3>& intensity_rgb, std::string_view component) {
  for (std::size_t c = 0; c < 3; ++c) {
    if (!std::isfinite(intensity_rgb[c]) || intensity_rgb[c] < 0.0)
      return make_error(kErrBadIntensity, "{}: intensity.{} = {} (W/sr) must be finite and >= 0", component,
                        kChannel[c], intensity_rgb[c]);
  }
  return {};
}

Status validate_phase(const AirlightPhase& phase, std::string_view component) {
  if (!std::isfinite(phase.g) || phase.g <= -1.0 || phase.g >= 1.0)
    return make_error(kErrBadAsymmetry, "{}: g = {} must lie in the open interval (-1, 1)", component, phase.g);
  if (phase.mode == PhaseMode::kLegendre && (phase.order < 0 || phase.order > BRUME_AIRLIGHT_MAX_ORDER))
    return make_error(kErrBadOrder, "{}: legendre order = {} must lie in 0..{}", component, phase.order,
                      BRUME_AIRLIGHT_MAX_ORDER);
  return {};
}

}  // namespace brume::airlight

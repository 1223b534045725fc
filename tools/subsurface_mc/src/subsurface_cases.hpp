// The shared subsurface ground-truth cases (docs/subsurface/README.md): two materials, a 10 mm
// sphere under a directional light along -z and a semi-infinite slab at normal incidence, in mm.
// The Monte Carlo reference and the technique comparison both read them from here, so the numbers
// are the same everywhere.
#pragma once

#include <array>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/scene/translucent_presets.hpp"

namespace brume::subsurface_cases {

inline constexpr double kSphereRadiusMm = 10.0;
inline constexpr unsigned kThetaBins = 18;
// The radiance tally's half-angle about the normal (SphereSettings::exit_cone_cos = cos 45 deg):
// the comparison reads the techniques' pixels whose view direction lies in the same cone.
inline constexpr double kExitConeDeg = 45.0;

// Jensen et al. 2001's marble (eta 1.5) and Wang et al. 2012 Table 1's "Sphere" row (eta 1.3).
inline constexpr std::array<std::string_view, 2> kMaterials = {"marble", "Sphere"};

struct ChannelMedium {
  double sigma_s_prime_per_mm, sigma_a_per_mm, eta;
};
[[nodiscard]] inline Result<std::array<ChannelMedium, 3>> case_medium(std::string_view preset) {
  const Result<scene::TranslucentPresetRow> found = scene::find_translucent_preset_row(preset);
  if (!found.ok()) return found.error();
  const scene::TranslucentPresetRow& row = *found;
  std::array<ChannelMedium, 3> out{};
  for (std::size_t c = 0; c < 3; ++c) out[c] = {row.sigma_s_prime_per_mm[c], row.sigma_a_per_mm[c], row.eta};
  return out;
}

}  // namespace brume::subsurface_cases

// LightShadow: whether a light casts shadows, and the resolution of its shadow map (texels per side).
#pragma once

#include <cstdint>

#include "brume/base/error.hpp"

namespace brume::scene {

struct LightShadow {
  bool enabled = false;
  // Per face (cube maps) or per cascade (directional); a power of two in [kMinShadowResolution,
  // kMaxShadowResolution]. Checked whether or not the shadow is enabled, so a value that a later
  // toggle would turn on is never invalid.
  std::uint32_t resolution = 1024;
};

inline constexpr std::uint32_t kMinShadowResolution = 64;
inline constexpr std::uint32_t kMaxShadowResolution = 4096;

// resolution a power of two in [64, 4096]; the message names `<component>.shadow.resolution`.
[[nodiscard]] Status validate(const LightShadow& s, const char* component);

}  // namespace brume::scene

// The `translucent` procedural scene: a jade statue, an ear-like shell and a marble slab,
// back-lit (subsurface scattering and SSLPV test scene). Parameters from measured data
// (Jensen et al. 2001 for skin and marble).
#pragma once

#include <cstdint>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

[[nodiscard]] SceneData build_translucent(std::uint64_t seed = 1);
[[nodiscard]] CameraPath translucent_camera_path();

}  // namespace brume::scene

// The `village` procedural scene: a village square at dusk in fog, the one scene that holds all
// five techniques at once. Lanterns along the streets (a few hundred small point lights, airlight),
// a low sun and shadowed lamps whose light comes through tree crowns, a shop window and a doorway
// (light volumes), a jade statue and a slime creature inside a light propagation volume (SSLPV),
// wax candles in the shop window outside it (BRDF-SSS), and clouds over the roofs (clouds).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene {

// Layout, metres (y up, the square centred on the origin, the shop's door facing +z).
inline constexpr float kVillageSquareHalf = 10.0f;
inline constexpr float kVillageShopFrontZ = -12.0f;  // the shop's front wall; it extends to -18
inline constexpr float kVillageShopHalfWidth = 3.5f;
inline constexpr float kVillageShopHeight = 3.6f;
// The cloud deck's base. The fog (kt = 0.03 /m) dims what lies beyond it by e^{-0.03 d}: from the
// square looking up 40 degrees, a base at 70 m is 110 m away (4% of the cloud's light left), at
// 30 m 47 m away (24%), so the clouds show over the roofs (about 7 m high) at the dusk exposure.
inline constexpr float kVillageCloudBaseM = 30.0f;

// Deterministic in `seed` (tree crowns, lantern tints, the slime's blobs, the clouds).
[[nodiscard]] SceneData build_village(std::uint64_t seed = 1);

// Where the slime creeps at `time_s`: a horizontal offset (metres) from where build_village puts it
// (zero at t = 0), one slow loop round the statue's east side every 19 s, the slime's whole mesh
// staying inside the LpvVolume (SSLPV's) for every t. A host moves the node "slime" by it.
[[nodiscard]] glm::vec3 village_slime_offset_m(double time_s);

// A gameplay-like walk: up the street into the square, turn to the statue, look up at the clouds,
// walk to the shop and through its door, turn at the candles in the window, come back out.
[[nodiscard]] CameraPath village_camera_path();

}  // namespace brume::scene

// drive_camera(): the fixed-step system that moves a Camera entity along a camera path.
#pragma once

#include "brume/ecs/entity.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/scene/camera_path_player.hpp"

namespace brume::scene {

// Advances the player one tick, then writes its pose into the entity's Transform and Camera
// (both must exist: asserted, it is a wiring error).
void drive_camera(CameraPathPlayer& player, ecs::Registry& registry, ecs::Entity camera);

}  // namespace brume::scene

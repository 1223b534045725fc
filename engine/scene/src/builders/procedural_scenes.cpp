// The list of procedural scenes (see procedural_scenes.hpp).
#include "brume/scene/procedural_scenes.hpp"

#include "brume/scene/atrium.hpp"
#include "brume/scene/cage.hpp"
#include "brume/scene/cathedral.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/fan.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/slime.hpp"
#include "brume/scene/translucent_scene.hpp"
#include "brume/scene/village.hpp"

namespace brume::scene {
namespace {

// The scenes of the five techniques' papers; pavilion (the airlight paper's lanterns) comes first.
constexpr ProceduralScene kScenes[] = {
    {"pavilion", build_pavilion, pavilion_camera_path},
    {"atrium", build_atrium, atrium_camera_path},
    {"cathedral", build_cathedral, cathedral_camera_path},
    {"translucent", build_translucent, translucent_camera_path},
    {"slime", build_slime, slime_camera_path},
    {"cloudscape", build_cloudscape, cloudscape_camera_path},
    {"village", build_village, village_camera_path},
    {"fan", build_fan, fan_camera_path},
    {"cage", build_cage, cage_camera_path},
};

}  // namespace

std::span<const ProceduralScene> procedural_scenes() { return kScenes; }

const ProceduralScene* find_procedural_scene(std::string_view name) {
  for (const ProceduralScene& s : kScenes)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace brume::scene

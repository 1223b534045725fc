// scene_summary_json: a loaded scene's counts as JSON (what `brume-sandbox --scene FILE --info` prints).
#pragma once

#include <string>

#include "brume/scene/scene_data.hpp"

namespace brume::scene {

// {"name", "entities" (what instantiate() creates: nodes + media + LPV + cloud volumes), "nodes", "meshes", "primitives", "vertices", "triangles",
//  "instanced_triangles" (summed over the nodes drawing each mesh),
//  "lights": {"point", "spot", "directional"}, "materials", "translucent_materials",
//  "textures", "images", "cameras", "media": {"participating", "lpv", "cloud"}, "grids", "sky"};
// pretty-printed.
[[nodiscard]] std::string scene_summary_json(const SceneData& s);

}  // namespace brume::scene

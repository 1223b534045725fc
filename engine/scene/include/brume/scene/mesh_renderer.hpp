// MeshRenderer: draws SceneData::meshes[mesh] with each primitive's own material.
#pragma once

#include <cstdint>

namespace brume::scene {

struct MeshRenderer {
  std::uint32_t mesh = 0;  // index into SceneData::meshes
  bool casts_shadows = true;
};

}  // namespace brume::scene

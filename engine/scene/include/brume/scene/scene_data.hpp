// SceneData: a whole scene as plain arrays (what loaders and procedural builders produce).
//
// Independent of the ECS: instantiate() turns it into entities. Nodes are stored parents first
// (parent < own index), so world transforms are one forward pass.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/image_data.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/scene/material.hpp"
#include "brume/scene/mesh_data.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/sky.hpp"
#include "brume/scene/spot_light.hpp"
#include "brume/scene/transform.hpp"

namespace brume::scene {

inline constexpr std::int32_t kNone = -1;

struct Light {
  std::string name;
  std::variant<PointLight, SpotLight, DirectionalLight> value;
};

struct Node {
  std::string name;
  std::int32_t parent = kNone;  // index into SceneData::nodes, smaller than this node's
  Transform local;
  std::int32_t mesh = kNone;    // SceneData::meshes
  std::int32_t camera = kNone;  // SceneData::cameras
  std::int32_t light = kNone;   // SceneData::lights
};

struct SceneData {
  std::string name;
  std::vector<Node> nodes;
  std::vector<MeshData> meshes;
  std::vector<Material> materials;
  std::vector<TextureRef> textures;
  std::vector<ImageData> images;
  std::vector<Light> lights;
  std::vector<Camera> cameras;
  std::vector<ParticipatingMedium> media;
  std::vector<LpvVolume> lpv_volumes;
  std::vector<CloudVolume> cloud_volumes;
  std::vector<DensityGrid> grids;
  std::optional<Sky> sky;
};

// Every component and cross-reference; the message names the element, e.g. "lights[2]: ...".
[[nodiscard]] Status validate(const SceneData& s);

// World matrix of every node (one pass, parents first).
[[nodiscard]] std::vector<glm::mat4> world_matrices(const SceneData& s);

}  // namespace brume::scene

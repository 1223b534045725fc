// Small helpers the procedural builders share: append a mesh, material or node, look-at keys.
#pragma once

#include <string>

#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::scene::build {

inline std::int32_t add_mesh(SceneData& s, std::string name, Primitive prim, std::int32_t material) {
  prim.material = material;
  MeshData m;
  m.name = std::move(name);
  m.primitives.push_back(std::move(prim));
  s.meshes.push_back(std::move(m));
  return static_cast<std::int32_t>(s.meshes.size() - 1);
}

inline std::int32_t add_material(SceneData& s, Material m) {
  s.materials.push_back(std::move(m));
  return static_cast<std::int32_t>(s.materials.size() - 1);
}

inline std::int32_t add_node(SceneData& s, std::string name, std::int32_t parent, glm::vec3 t,
                             std::int32_t mesh = kNone) {
  Node n;
  n.name = std::move(name);
  n.parent = parent;
  n.local.translation_m = t;
  n.mesh = mesh;
  s.nodes.push_back(std::move(n));
  return static_cast<std::int32_t>(s.nodes.size() - 1);
}

inline std::int32_t add_light(SceneData& s, std::string name, std::int32_t parent, glm::vec3 t, Light light) {
  light.name = name;
  s.lights.push_back(std::move(light));
  const std::int32_t n = add_node(s, std::move(name), parent, t);
  s.nodes[static_cast<std::size_t>(n)].light = static_cast<std::int32_t>(s.lights.size() - 1);
  return n;
}

// A node at `eye` whose -Z looks at `target`.
inline std::int32_t add_looking_node(SceneData& s, std::string name, glm::dvec3 eye, glm::dvec3 target) {
  const std::int32_t n = add_node(s, std::move(name), kNone, glm::vec3(eye));
  s.nodes[static_cast<std::size_t>(n)].local.rotation = glm::quat(look_at_rotation(eye, target));
  return n;
}

inline Material opaque(std::string name, glm::vec3 colour, float roughness, float metallic = 0.0f) {
  Material m;
  m.name = std::move(name);
  m.base_color_factor = glm::vec4(colour, 1.0f);
  m.roughness_factor = roughness;
  m.metallic_factor = metallic;
  return m;
}

inline CameraKeyframe key(double t, glm::dvec3 p, glm::dvec3 target, double fov = 60.0) {
  CameraKeyframe k;
  k.time_s = t;
  k.position_m = p;
  k.has_look_at = true;
  k.look_at_m = target;
  k.fov_deg = fov;
  return k;
}

inline CameraSegment segment(SegmentType type, Ease e) {
  CameraSegment s;
  s.type = type;
  s.ease = e;
  return s;
}

}  // namespace brume::scene::build

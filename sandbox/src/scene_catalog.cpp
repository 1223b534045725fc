// Scene lookup for the sandbox: procedural builders by name; files through engine/assets.
#include "scene_catalog.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/geometric.hpp>
#include <limits>
#include <optional>

#include "brume/assets/gltf_loader.hpp"
#include "brume/scene/atrium.hpp"
#include "brume/scene/cage.hpp"
#include "brume/scene/cathedral.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/fan.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/slime.hpp"
#include "brume/scene/translucent_scene.hpp"
#include "brume/scene/village.hpp"
#include "sandbox_error.hpp"

namespace brume::sandbox {

namespace {

struct ProceduralScene {
  std::string_view name;
  scene::SceneData (*build)(std::uint64_t seed);
  scene::CameraPath (*path)();
  // Radiance multiplier before tone mapping that shows the scene's lit surfaces unclipped: the
  // sunlit scenes reach ~100 W/(sr m^2) on a lit floor, the lamp-lit ones ~0.1.
  float exposure;
};

// The scenes of the five techniques' papers (engine/scene/README.md); pavilion is the default.
constexpr ProceduralScene kScenes[] = {
    {"pavilion", scene::build_pavilion, scene::pavilion_camera_path, 8.0f},
    {"atrium", scene::build_atrium, scene::atrium_camera_path, 0.02f},
    {"cathedral", scene::build_cathedral, scene::cathedral_camera_path, 0.02f},
    {"translucent", scene::build_translucent, scene::translucent_camera_path, 8.0f},
    {"slime", scene::build_slime, scene::slime_camera_path, 8.0f},
    {"cloudscape", scene::build_cloudscape, scene::cloudscape_camera_path, 0.01f},
    {"village", scene::build_village, scene::village_camera_path, 3.0f},
    {"fan", scene::build_fan, scene::fan_camera_path, 4.0f},
    {"cage", scene::build_cage, scene::cage_camera_path, 8.0f},
};

const ProceduralScene* find_scene(std::string_view name) {
  for (const auto& s : kScenes)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace

std::vector<std::string_view> procedural_scene_names() {
  std::vector<std::string_view> names;
  for (const auto& s : kScenes) names.push_back(s.name);
  return names;
}

bool is_procedural_scene(std::string_view name) {
  const auto names = procedural_scene_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::optional<float> default_exposure(std::string_view name) {
  if (const ProceduralScene* s = find_scene(name)) return s->exposure;
  return std::nullopt;
}

Result<scene::SceneData> load_scene(const std::string& name_or_file, std::uint64_t seed) {
  if (const ProceduralScene* s = find_scene(name_or_file)) return s->build(seed);
  const std::filesystem::path p(name_or_file);
  if (p.extension() == ".gltf" || p.extension() == ".glb") return assets::load_gltf(p);
  std::string known;
  for (auto n : procedural_scene_names()) known += (known.empty() ? "" : ", ") + std::string(n);
  return make_error(SandboxErrc::unknown_scene, "unknown scene '{}' (procedural scenes: {}; or give a .gltf/.glb file)", name_or_file, known);
}

Result<scene::CameraPath> default_camera_path(const std::string& name_or_file, const scene::SceneData& s) {
  if (const ProceduralScene* p = find_scene(name_or_file)) return p->path();
  // An orbit at twice the scene's radius, 12 s per turn, looking at its centre.
  glm::dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
  const auto world = scene::world_matrices(s);
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (s.nodes[i].mesh < 0) continue;
    for (const auto& prim : s.meshes[static_cast<std::size_t>(s.nodes[i].mesh)].primitives)
      for (const auto& v : prim.positions) {
        const glm::dvec3 w(world[i] * glm::vec4(v, 1.0f));
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
      }
  }
  if (lo.x > hi.x) lo = hi = glm::dvec3(0.0);
  const glm::dvec3 c = 0.5 * (lo + hi);
  const double r = std::max(1.0, glm::length(hi - lo));
  scene::CameraPath path;
  for (int k = 0; k < 2; ++k) {
    scene::CameraKeyframe kf;
    kf.time_s = 12.0 * k;
    kf.position_m = c + glm::dvec3(r, 0.4 * r, 0.0);
    kf.has_look_at = true;
    kf.look_at_m = c;
    kf.orientation = scene::look_at_rotation(kf.position_m, c);
    path.keyframes.push_back(kf);
  }
  scene::CameraSegment seg;
  seg.type = scene::SegmentType::orbit;
  seg.center_m = c;
  seg.turns = 1;
  path.segments.push_back(seg);
  BRUME_TRY(scene::validate(path));
  return path;
}

}  // namespace brume::sandbox

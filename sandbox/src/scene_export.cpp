// Scene export: the catalogue's loader, then the asset writer (which writes the file whole or
// not at all).
#include "scene_export.hpp"

#include <filesystem>

#include "brume/assets/gltf_writer.hpp"
#include "sandbox_error.hpp"
#include "scene_catalog.hpp"

namespace brume::sandbox {

Status export_scene(const std::string& scene, const std::string& file, bool draco) {
  if (std::filesystem::path(file).extension() != ".glb")
    return make_error(code(SandboxErrc::usage), "--export {}: the file name must end in .glb (binary glTF)", file);
  auto data = load_scene(scene, 1);
  BRUME_TRY(data);
  if (Status s = assets::save_glb(*data, file, {.draco = draco}); !s) return s.error().with_context("--export " + file);
  return {};
}

}  // namespace brume::sandbox

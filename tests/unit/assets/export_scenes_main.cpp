// brume-test-export-scenes OUT_DIR: writes every .glb the project can produce from its own scenes
// (each procedural scene and the feature scene, plain and Draco, and an empty scene) into OUT_DIR,
// for the Khronos glTF Validator check (ctest assets/gltf-validator). Exits 1 naming the scene
// that failed to export, 2 on bad usage.
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "brume/assets/gltf_writer.hpp"
#include "brume/scene/procedural_scenes.hpp"
#include "feature_scene.hpp"

using namespace brume;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-test-export-scenes OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "%s: cannot create (%s)\n", dir.string().c_str(), ec.message().c_str());
    return 1;
  }
  // Files of an earlier run would be validated as if written now.
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() == ".glb") std::filesystem::remove(entry.path());
  }
  int failed = 0;
  auto write = [&](const scene::SceneData& s, const std::string& stem, bool draco) {
    const std::filesystem::path file = dir / (stem + (draco ? "_draco.glb" : ".glb"));
    if (const Status st = assets::save_glb(s, file, {.draco = draco}); !st) {
      std::fprintf(stderr, "%s\n", st.error().message.c_str());
      ++failed;
      return;
    }
    std::printf("%s\n", file.string().c_str());
  };
  for (const scene::ProceduralScene& p : scene::procedural_scenes()) {
    const scene::SceneData s = p.build(1);
    write(s, std::string(p.name), false);
    write(s, std::string(p.name), true);
  }
  const scene::SceneData features = test::feature_scene();
  write(features, "features", false);
  write(features, "features", true);
  scene::SceneData empty;
  empty.name = "empty";
  write(empty, "empty", false);
  return failed == 0 ? 0 : 1;
}

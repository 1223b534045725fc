// --export: every scene the sandbox loads (the procedural ones, and a .glb it exported itself)
// is written as a .glb that loads back to the same scene: same nodes, meshes, triangles, lights
// and media; plain files keep every position bit for bit, Draco files keep each primitive's
// bounds (the quantisation here is lossless floats).
#include <catch2/catch.hpp>
#include <filesystem>
#include <glm/common.hpp>
#include <limits>
#include <string>

#include "brume/assets/gltf_loader.hpp"
#include "scene_catalog.hpp"
#include "scene_export.hpp"
#include "sandbox_error.hpp"

using namespace brume;
namespace fs = std::filesystem;

namespace {

fs::path work_dir() {
  const fs::path d = fs::path(BRUME_TEST_WORK_DIR) / "export";
  fs::create_directories(d);
  return d;
}

struct Bounds {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
};

Bounds bounds_of(const scene::Primitive& p) {
  Bounds b;
  for (const glm::vec3& v : p.positions) {
    b.lo = glm::min(b.lo, v);
    b.hi = glm::max(b.hi, v);
  }
  return b;
}

void check_same_scene(const scene::SceneData& a, const scene::SceneData& b, bool exact_positions) {
  REQUIRE(a.nodes.size() == b.nodes.size());
  REQUIRE(a.meshes.size() == b.meshes.size());
  CHECK(a.lights.size() == b.lights.size());
  CHECK(a.cameras.size() == b.cameras.size());
  REQUIRE(a.media.size() == b.media.size());
  for (std::size_t i = 0; i < a.media.size(); ++i) {
    CHECK(a.media[i].extinction_per_m == b.media[i].extinction_per_m);
    CHECK(a.media[i].g == b.media[i].g);
  }
  for (std::size_t m = 0; m < a.meshes.size(); ++m) {
    REQUIRE(a.meshes[m].primitives.size() == b.meshes[m].primitives.size());
    for (std::size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
      const scene::Primitive& pa = a.meshes[m].primitives[p];
      const scene::Primitive& pb = b.meshes[m].primitives[p];
      INFO("mesh " << m << " primitive " << p);
      CHECK(pa.triangle_count() == pb.triangle_count());
      if (exact_positions) {
        CHECK(pa.positions == pb.positions);
        CHECK(pa.indices == pb.indices);
      } else {
        const Bounds ba = bounds_of(pa), bb = bounds_of(pb);
        CHECK(ba.lo == bb.lo);
        CHECK(ba.hi == bb.hi);
      }
    }
  }
}

}  // namespace

TEST_CASE("Export writes every procedural scene as a .glb that loads back to the same scene", "[null]") {
  const bool draco = GENERATE(false, true);
  for (std::string_view name : sandbox::procedural_scene_names()) {
    INFO(name << (draco ? " (Draco)" : ""));
    const fs::path file = work_dir() / (std::string(name) + (draco ? "-draco.glb" : ".glb"));
    fs::remove(file);
    const Status s = sandbox::export_scene(std::string(name), file.string(), draco);
    INFO((s ? std::string() : s.error().message));
    REQUIRE(s.ok());
    auto original = sandbox::load_scene(std::string(name), 1);
    REQUIRE(original.ok());
    auto loaded = assets::load_gltf(file);
    INFO((loaded ? std::string() : loaded.error().message));
    REQUIRE(loaded.ok());
    check_same_scene(*original, *loaded, !draco);
  }
}

TEST_CASE("Export reads .glb files too: an exported scene exports again unchanged", "[null]") {
  const fs::path first = work_dir() / "pavilion-once.glb";
  const fs::path second = work_dir() / "pavilion-twice.glb";
  REQUIRE(sandbox::export_scene("pavilion", first.string(), false).ok());
  REQUIRE(sandbox::export_scene(first.string(), second.string(), false).ok());
  auto a = assets::load_gltf(first);
  auto b = assets::load_gltf(second);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  check_same_scene(*a, *b, true);
}

TEST_CASE("Export errors name the file or the scene and write nothing", "[null]") {
  const fs::path gltf = work_dir() / "pavilion.gltf";
  fs::remove(gltf);
  const Status wrong_ext = sandbox::export_scene("pavilion", gltf.string(), false);
  REQUIRE_FALSE(wrong_ext.ok());
  CHECK(wrong_ext.error().message ==
        "--export " + gltf.string() + ": the file name must end in .glb (binary glTF)");
  CHECK(sandbox::is_usage_error(wrong_ext.error().code));
  CHECK_FALSE(fs::exists(gltf));

  const fs::path nowhere = work_dir() / "no-such-dir" / "x.glb";
  const Status unwritable = sandbox::export_scene("pavilion", nowhere.string(), false);
  REQUIRE_FALSE(unwritable.ok());
  CHECK(unwritable.error().message.rfind("--export " + nowhere.string() + ": ", 0) == 0);
  CHECK_FALSE(fs::exists(nowhere));

  const fs::path out = work_dir() / "unknown.glb";
  const Status unknown = sandbox::export_scene("no-such-scene", out.string(), false);
  REQUIRE_FALSE(unknown.ok());
  CHECK(unknown.error().message.rfind("unknown scene 'no-such-scene'", 0) == 0);
  CHECK_FALSE(fs::exists(out));
}

// The sandbox's animated scenes on the null device: the slime re-polygonised at each frame's time
// (its blobs merge and split, so the surface's topology changes) and the fan's blades turning.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/world_transform.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/fan.hpp"
#include "brume/scene/scene_animation.hpp"
#include "brume/scene/slime.hpp"
#include "cli_options.hpp"
#include "module_setup.hpp"
#include "sandbox_session.hpp"

namespace {

using namespace brume;

// Two slime times: at kSplit the surface has more separate pieces than at kMerged (counted below,
// not assumed); both were picked by counting the pieces of build_slime(1)'s field every 0.25 s over
// 0..10 s (between 2 and 6 pieces).
constexpr double kSplit = 4.25;  // 6 pieces
constexpr double kMerged = 2.25;  // 2 pieces

// Connected pieces of a triangle mesh whose vertices are shared along edges (union-find).
std::size_t pieces(const scene::Primitive& p) {
  std::vector<std::uint32_t> parent(p.positions.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto root = [&](std::uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3)
    for (int k = 1; k < 3; ++k) parent[root(p.indices[t + static_cast<std::size_t>(k)])] = root(p.indices[t]);
  std::size_t n = 0;
  for (std::uint32_t v = 0; v < parent.size(); ++v) n += root(v) == v ? 1u : 0u;
  return n;
}

struct Session {
  jobs::JobSystem jobs;
  std::unique_ptr<rhi::NullDevice> device;
  std::unique_ptr<sandbox::SandboxSession> session;

  Session(const std::string& scene, std::uint32_t threads) : jobs({.worker_threads = threads}) {
    device = rhi::create_null_device({.jobs = &jobs});
    sandbox::CliOptions o;
    o.scene = scene;
    o.backend = sandbox::BackendKind::null;
    o.width = 96;
    o.height = 54;
    o.max_shadow_resolution = 256;
    auto s = sandbox::SandboxSession::create(o, *device, jobs, sandbox::make_sandbox_modules({.small_airlight_tables = true}));
    INFO((s ? std::string() : s.error().message));
    REQUIRE(s.ok());
    session = std::move(s).value();
  }

  // A frame at `time_s` with the camera held where the path starts, so only the scene moves.
  std::vector<std::uint8_t> frame(std::uint64_t index, double time_s) {
    const Status st = session->render_frame(index, time_s, session->path_pose(0.0));
    INFO((st ? std::string() : st.error().message));
    REQUIRE(st.ok());
    auto rgba = session->renderer().read_output_rgba8();
    REQUIRE(rgba.ok());
    return std::move(rgba).value();
  }
};

}  // namespace

TEST_CASE("The slime's surface splits and merges with time: its mesh is rebuilt for each frame's time", "[sandbox][animation]") {
  const scene::SceneData built = scene::build_slime(1);
  auto anim = scene::procedural_scene_animation("slime", built, 1);
  REQUIRE(anim.ok());
  REQUIRE(anim->slimes.size() == 1);
  const scene::MeshData split = scene::slime_mesh_at(anim->slimes[0], kSplit);
  const scene::MeshData merged = scene::slime_mesh_at(anim->slimes[0], kMerged);
  const std::size_t split_pieces = pieces(split.primitives[0]);
  const std::size_t merged_pieces = pieces(merged.primitives[0]);
  INFO("pieces at " << kSplit << " s: " << split_pieces << ", at " << kMerged << " s: " << merged_pieces);
  CHECK(split_pieces > merged_pieces);
  CHECK(merged_pieces >= 1);
  // The scene's own t = 0 mesh is what the animation gives at t = 0 (the builder and the track agree).
  const scene::MeshData zero = scene::slime_mesh_at(anim->slimes[0], 0.0);
  const auto& built_slime = built.meshes[static_cast<std::size_t>(anim->slimes[0].mesh)].primitives[0];
  CHECK(zero.primitives[0].indices == built_slime.indices);
  CHECK(zero.primitives[0].material == built_slime.material);

  Session one("slime", 1);
  const std::vector<std::uint8_t> a = one.frame(0, kSplit);
  const std::uint64_t tri_split = one.session->gpu_scene().triangle_count();
  const std::vector<std::uint8_t> b = one.frame(1, kMerged);
  const std::uint64_t tri_merged = one.session->gpu_scene().triangle_count();
  // The GPU scene holds the head plus the slime of the frame's time.
  const std::uint64_t head = built.meshes[0].primitives[0].triangle_count();
  CHECK(tri_split == head + split.primitives[0].triangle_count());
  CHECK(tri_merged == head + merged.primitives[0].triangle_count());
  CHECK(tri_split != tri_merged);
  CHECK(a != b);

  // The same frames again in a fresh session on 3 threads: bit for bit the same images.
  Session three("slime", 3);
  CHECK(three.frame(0, kSplit) == a);
  CHECK(three.frame(1, kMerged) == b);
}

TEST_CASE("The fan's blades turn by fan_blades_rotation: a quarter turn anticlockwise (from above) per second", "[sandbox][animation]") {
  Session fan("fan", 1);
  const scene::SceneData& s = fan.session->scene();
  std::size_t blades = s.nodes.size();
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (s.nodes[i].name == "fan-blades") blades = i;
  REQUIRE(blades < s.nodes.size());
  const ecs::Entity e = fan.session->instance().nodes[blades];
  auto world_x = [&](double t) {
    (void)fan.frame(static_cast<std::uint64_t>(t * 8.0), t);
    const glm::mat4 m = fan.session->registry().get<render::WorldTransform>(e).matrix;
    return glm::vec3(m * glm::vec4(1.0f, 0.0f, 0.0f, 0.0f));  // the blades' local +X in the world
  };
  const glm::vec3 x0 = world_x(0.0);
  CHECK(x0.x == Approx(1.0).margin(1e-5));
  // kFanTurnsPerSecond = 0.25: +X goes to -Z after 1 s (anticlockwise seen from +Y), to -X after 2 s.
  const glm::vec3 x1 = world_x(1.0);
  CHECK(x1.x == Approx(0.0).margin(1e-5));
  CHECK(x1.z == Approx(-1.0).margin(1e-5));
  const glm::vec3 x2 = world_x(2.0);
  CHECK(x2.x == Approx(-1.0).margin(1e-5));
  CHECK(x2.z == Approx(0.0).margin(1e-5));
  // And back at a time before: the rotation is a function of time alone.
  CHECK(world_x(0.0) == x0);
}

TEST_CASE("Scene animations: static scenes have none, a scene lacking the animated node is an error", "[sandbox][animation]") {
  auto pavilion = scene::procedural_scene_animation("pavilion", scene::SceneData{}, 1);
  REQUIRE(pavilion.ok());
  CHECK(pavilion->empty());
  auto missing = scene::procedural_scene_animation("fan", scene::SceneData{}, 1);
  REQUIRE_FALSE(missing.ok());
  CHECK_THAT(missing.error().message, Catch::Contains("fan-blades"));
}

TEST_CASE("GpuScene::replace_mesh swaps a mesh's buffers, bounds and triangles; bad input leaves the scene as it was", "[sandbox][animation]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  auto triangle = [](float size, std::int32_t material) {
    scene::Primitive p;
    p.positions = {{0.0f, 0.0f, 0.0f}, {size, 0.0f, 0.0f}, {0.0f, size, 0.0f}};
    p.normals = {{0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f}};
    p.indices = {0, 1, 2};
    p.material = material;
    return p;
  };
  scene::SceneData s;
  scene::Material opaque;
  scene::Material skin;
  skin.translucent = scene::TranslucentMaterial{};
  s.materials = {opaque, skin};
  s.meshes = {{"a", {triangle(1.0f, 0)}}, {"b", {triangle(1.0f, 1)}}};
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, s).ok());
  REQUIRE(gpu.triangle_count() == 2);
  const rhi::BufferHandle old_vertices = gpu.meshes()[1].primitives[0].vertices;

  // Two triangles 3 m across: the bounds, the count and the buffer's bytes are the new mesh's, the
  // material still the translucent one, and the old vertex buffer is gone.
  scene::MeshData bigger{"b", {triangle(3.0f, 1)}};
  scene::Primitive second = triangle(3.0f, 1);
  for (auto& v : second.positions) v.z = -2.0f;
  bigger.primitives.push_back(second);
  REQUIRE(gpu.replace_mesh(*device, 1, bigger).ok());
  CHECK(gpu.triangle_count() == 3);
  const render::GpuMesh& m = gpu.meshes()[1];
  REQUIRE(m.primitives.size() == 2);
  CHECK(m.bounds_min_m == glm::vec3(0.0f, 0.0f, -2.0f));
  CHECK(m.bounds_max_m == glm::vec3(3.0f, 3.0f, 0.0f));
  CHECK(m.primitives[0].translucent == 0);
  auto bytes = device->read_buffer(m.primitives[1].vertices);
  REQUIRE(bytes.ok());
  REQUIRE(bytes->size() == 3 * render::GpuScene::kVertexStride);
  glm::vec3 p1;
  std::memcpy(&p1, bytes->data() + render::GpuScene::kVertexStride, sizeof(p1));
  CHECK(p1 == glm::vec3(3.0f, 0.0f, -2.0f));
  CHECK_FALSE(device->read_buffer(old_vertices).ok());

  // An index past the vertices, or a mesh index past the scene: an error naming it, nothing changed.
  scene::MeshData broken{"broken", {triangle(1.0f, 0)}};
  broken.primitives[0].indices[2] = 7;
  const Status bad = gpu.replace_mesh(*device, 1, broken);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("meshes[1]") && Catch::Contains("broken"));
  const Status past = gpu.replace_mesh(*device, 2, bigger);
  REQUIRE_FALSE(past.ok());
  CHECK_THAT(past.error().message, Catch::Contains("mesh index 2"));
  CHECK(gpu.triangle_count() == 3);
  CHECK(gpu.meshes()[1].primitives.size() == 2);
  CHECK(device->read_buffer(gpu.meshes()[1].primitives[1].vertices).ok());
  gpu.release(*device);
}

// The village, the scene that holds all five techniques, on the null device: every technique's
// passes in one frame, and the image the same for any thread count (the null backend's promise).
// [slow]: ~10 s of CPU here; the sanitizer stage covers the same kernels in each module's own tests.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "brume/clouds/clouds_module.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/rhi/format.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/village.hpp"
#include "cli_options.hpp"
#include "module_setup.hpp"
#include "sandbox_session.hpp"

namespace {

using namespace brume;

struct VillageFrame {
  std::vector<std::string> passes;
  std::vector<std::uint8_t> rgba;
  std::vector<float> hdr;  // the final SceneColor before the tone map, 4 floats per pixel
};

// The blackboard's SceneColor of the last frame as floats (rgba32f or rgba16f).
std::vector<float> scene_color(const render::Renderer& renderer, rhi::Device& device) {
  const auto* color = renderer.graph().blackboard().find<render::SceneColor>();
  REQUIRE(color != nullptr);
  auto bytes = device.read_texture(render::texture_of(renderer.graph().resource(color->color).backend_id));
  REQUIRE(bytes.ok());
  std::vector<float> out;
  if (bytes->size() == std::size_t(96) * 54 * 16) {
    out.resize(std::size_t(96) * 54 * 4);
    std::memcpy(out.data(), bytes->data(), bytes->size());
  } else {
    REQUIRE(bytes->size() == std::size_t(96) * 54 * 8);
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < std::size_t(96) * 54 * 4; ++i) out.push_back(rhi::half_to_float(half[i]));
  }
  return out;
}

// Frame 0 starts the cloud bake; once it finished, a frame at `time_s` along the camera path.
VillageFrame render_village(std::uint32_t threads, double time_s) {
  jobs::JobSystem jobs({.worker_threads = threads});
  auto device = rhi::create_null_device({.jobs = &jobs});
  sandbox::CliOptions o;
  o.scene = "village";
  o.backend = sandbox::BackendKind::null;
  o.width = 96;
  o.height = 54;
  o.max_shadow_resolution = 256;  // the null device rasterises shadow maps on the CPU
  o.sets = {{"light-volumes.enabled", "true"}};
  auto s = sandbox::SandboxSession::create(o, *device, jobs, sandbox::make_sandbox_modules({.small_airlight_tables = true}));
  INFO((s ? std::string() : s.error().message));
  REQUIRE(s.ok());
  auto session = std::move(s).value();
  const double t0 = session->path().path().start_time_s();
  REQUIRE(session->render_frame(0, t0).ok());
  auto* clouds = dynamic_cast<clouds::CloudsModule*>(session->renderer().module("clouds"));
  REQUIRE(clouds != nullptr);
  clouds->wait_for_bake();
  const Status st = session->render_frame(1, t0 + time_s);
  INFO((st ? std::string() : st.error().message));
  REQUIRE(st.ok());
  VillageFrame f;
  const graph::FrameGraph& g = session->renderer().graph();
  for (std::uint32_t i : g.execution_order()) f.passes.emplace_back(g.pass(i).name);
  auto pixels = session->renderer().read_output_rgba8();
  REQUIRE(pixels.ok());
  f.rgba = std::move(pixels).value();
  f.hdr = scene_color(session->renderer(), *device);
  return f;
}

bool has_pass_with_prefix(const std::vector<std::string>& passes, std::string_view prefix) {
  for (const std::string& p : passes)
    if (p.rfind(prefix, 0) == 0) return true;
  return false;
}

}  // namespace

TEST_CASE("The village runs all five techniques in one frame, the same image for 1 and 3 threads", "[null][village][slow]") {
  // At 8 s the walk reaches the square: the statue and slime (SSLPV), the shop window's candles
  // (BRDF-SSS) behind them, lanterns in fog, the sun's shadows, the sky with clouds.
  const VillageFrame one = render_village(1, 8.0);
  for (std::string_view technique : {"airlight-", "light-volumes-", "sslpv-", "clouds-", "translucent-brdf-"}) {
    INFO(technique);
    CHECK(has_pass_with_prefix(one.passes, technique));
  }
  REQUIRE(one.rgba.size() == std::size_t(96) * 54 * 4);
  // Not a blank or saturated frame: a dusk scene spans dark sky to lit walls.
  std::uint8_t lo = 255, hi = 0;
  for (std::size_t i = 0; i < one.rgba.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) {
      lo = std::min(lo, one.rgba[i + c]);
      hi = std::max(hi, one.rgba[i + c]);
    }
  }
  CHECK(lo < 40);
  CHECK(hi > 120);
  // The 8-bit image cannot show a NaN or an infinity; the radiance the tone map reads can.
  std::size_t bad = 0;
  for (float v : one.hdr) bad += std::isfinite(v) ? 0 : 1;
  CHECK(bad == 0);
  const VillageFrame three = render_village(3, 8.0);
  CHECK(three.passes == one.passes);
  CHECK(three.rgba == one.rgba);
}

TEST_CASE("The village's slime creeps round the statue and stays inside its LpvVolume", "[null][village]") {
  // SSLPV owns what lies inside the LpvVolume: the slime's mesh, moved by village_slime_offset_m,
  // must stay in the box for every time along (and past) the camera path, and it must move.
  const scene::SceneData s = scene::build_village(1);
  REQUIRE(s.lpv_volumes.size() == 1);
  const scene::LpvVolume& lpv = s.lpv_volumes.front();
  const scene::Node* node = nullptr;
  for (const scene::Node& n : s.nodes)
    if (n.name == "slime") node = &n;
  REQUIRE(node != nullptr);
  REQUIRE(node->mesh >= 0);
  const scene::MeshData& mesh = s.meshes[static_cast<std::size_t>(node->mesh)];
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const scene::Primitive& p : mesh.primitives)
    for (const glm::vec3& v : p.positions) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
  REQUIRE(lo.x < hi.x);
  CHECK(scene::village_slime_offset_m(0.0) == glm::vec3(0.0f));
  float travelled = 0.0f;
  glm::vec3 prev = scene::village_slime_offset_m(0.0);
  for (int k = 0; k <= 800; ++k) {
    const double t = 0.05 * k;  // 0 .. 40 s
    const glm::vec3 at = node->local.translation_m + scene::village_slime_offset_m(t);
    INFO("t = " << t);
    CHECK(at.x + lo.x >= lpv.bounds_min_m.x);
    CHECK(at.z + lo.z >= lpv.bounds_min_m.z);
    CHECK(at.x + hi.x <= lpv.bounds_max_m.x);
    CHECK(at.z + hi.z <= lpv.bounds_max_m.z);
    CHECK(at.y + hi.y <= lpv.bounds_max_m.y);
    travelled += glm::length(scene::village_slime_offset_m(t) - prev);
    prev = scene::village_slime_offset_m(t);
  }
  CHECK(travelled > 5.0f);  // about two loops of ~4 m
}

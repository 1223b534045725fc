// The FrameView boundary: a host-filled column row that its component's validate would refuse is
// refused by Renderer::render with that component's message, prefixed with the column and row, and
// nothing is rendered; every value inside the components' ranges passes.
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "brume/scene/cathedral.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 32, kH = 18;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// The cathedral's view has every light type (its sun, its spot light), a sky, haze and draws.
struct ValidView {
  scene::SceneData scene = scene::build_cathedral(1);
  ecs::Registry registry;
  render::FrameView view;
  std::size_t meshes = 0;
  ValidView() {
    auto inst = render::spawn_scene(scene, registry);
    REQUIRE(inst.ok());
    REQUIRE(render::update_world_transforms(registry).ok());
    REQUIRE(render::extract_frame(registry, {inst->camera, kW, kH, 0, 0.0}, view).ok());
    REQUIRE(view.spot_lights.size() > 0);
    REQUIRE(view.directional_lights.size() > 0);
    REQUIRE(view.medium.present);
    meshes = scene.meshes.size();
  }
};

std::string refusal(const render::FrameView& v, std::size_t meshes) {
  const Status s = render::validate_frame_view(v, meshes);
  return s.ok() ? std::string("accepted") : s.error().message;
}

}  // namespace

TEST_CASE("a host-filled FrameView field out of its component's range is refused, naming the column, row and field", "[null]") {
  const ValidView base;
  REQUIRE(refusal(base.view, base.meshes) == "accepted");
  struct Bad {
    const char* what;
    std::function<void(render::FrameView&)> spoil;
    std::vector<std::string> named;  // every part the message must contain
  };
  const std::vector<Bad> cases = {
      {"empty viewport", [](render::FrameView& v) { v.camera.width = 0; }, {"FrameView.camera", "viewport"}},
      {"near behind far", [](render::FrameView& v) { v.camera.near_m = v.camera.far_m * 2.0f; }, {"FrameView.camera", "Camera", "near"}},
      {"NaN matrix", [](render::FrameView& v) { v.camera.inv_view_proj[2][1] = kNaN; }, {"FrameView.camera.inv_view_proj"}},
      {"negative point intensity", [](render::FrameView& v) {
         v.point_lights.position_m.emplace_back(0.0f);
         v.point_lights.intensity_w_per_sr.emplace_back(1.0f, -0.5f, 1.0f);
         v.point_lights.range_m.push_back(0.0f);
         v.point_lights.shadow.push_back({});
       }, {"FrameView.point_lights[0]", "PointLight.intensity_w_per_sr"}},
      {"point column rows differ", [](render::FrameView& v) { v.point_lights.range_m.push_back(1.0f); }, {"FrameView.point_lights", "rows"}},
      {"spot range NaN", [](render::FrameView& v) { v.spot_lights.range_m[0] = kNaN; }, {"FrameView.spot_lights[0]", "SpotLight.range_m"}},
      {"spot cone inverted", [](render::FrameView& v) { std::swap(v.spot_lights.cos_inner[0], v.spot_lights.cos_outer[0]); },
       {"FrameView.spot_lights[0]", "cos_inner", "cos_outer"}},
      {"spot cone past pi/2", [](render::FrameView& v) { v.spot_lights.cos_outer[0] = -0.1f; }, {"FrameView.spot_lights[0]", "cos_outer"}},
      {"spot direction not unit", [](render::FrameView& v) { v.spot_lights.direction[0] *= 2.0f; }, {"FrameView.spot_lights.direction[0]", "unit"}},
      {"spot shadow resolution", [](render::FrameView& v) { v.spot_lights.shadow[0].resolution = 100; },
       {"FrameView.spot_lights[0]", "SpotLight.shadow.resolution"}},
      {"sun radius", [](render::FrameView& v) { v.directional_lights.angular_radius_rad[0] = 2.0f; },
       {"FrameView.directional_lights[0]", "DirectionalLight.angular_radius_rad"}},
      {"sun direction zero", [](render::FrameView& v) { v.directional_lights.direction[0] = glm::vec3(0.0f); },
       {"FrameView.directional_lights.direction[0]"}},
      {"sky infinite", [](render::FrameView& v) { v.sky.present = true; v.sky.zenith_radiance_w_per_m2_sr.y = kInf; }, {"FrameView.sky", "Sky."}},
      {"medium albedo", [](render::FrameView& v) { v.medium.medium.albedo.x = 1.5f; }, {"FrameView.medium", "ParticipatingMedium.albedo"}},
      {"medium g", [](render::FrameView& v) { v.medium.medium.g = 1.0f; }, {"FrameView.medium", "ParticipatingMedium"}},
      {"draw mesh index", [](render::FrameView& v) { v.draws.mesh[0] = 100000; }, {"FrameView.draws.mesh[0]", "100000"}},
      {"draw rows differ", [](render::FrameView& v) { v.draws.world.pop_back(); }, {"FrameView.draws", "rows"}},
      {"draw matrix NaN", [](render::FrameView& v) { v.draws.world[0][3][0] = kNaN; }, {"FrameView.draws.world[0]"}},
  };
  for (const Bad& b : cases) {
    INFO(b.what);
    render::FrameView v = base.view;
    b.spoil(v);
    const std::string msg = refusal(v, base.meshes);
    INFO(msg);
    CHECK(msg != "accepted");
    for (const std::string& part : b.named) CHECK(msg.find(part) != std::string::npos);
  }
}

TEST_CASE("host-filled FrameView values across the components' whole ranges are accepted", "[null]") {
  const ValidView base;
  const float half_pi = 0.5f * std::numbers::pi_v<float>;
  // Spot cones from a pencil beam to a half-space, inner from 0 to just inside outer.
  for (const float outer : {1e-3f, 0.3f, 1.0f, half_pi}) {
    for (const float inner_frac : {0.0f, 0.5f, 0.999f}) {
      render::FrameView v = base.view;
      v.spot_lights.cos_outer[0] = std::cos(outer);
      v.spot_lights.cos_inner[0] = std::cos(inner_frac * outer);
      INFO("outer " << outer << " inner " << inner_frac * outer);
      CHECK(refusal(v, base.meshes) == "accepted");
    }
  }
  // The medium's asymmetry over (-1, 1), albedo over [0, 1], zero and large extinction.
  for (const float g : {-0.99f, -0.5f, 0.0f, 0.5f, 0.99f}) {
    for (const float albedo : {0.0f, 0.5f, 1.0f}) {
      for (const float ext : {0.0f, 0.05f, 50.0f}) {
        render::FrameView v = base.view;
        v.medium.medium.g = g;
        v.medium.medium.albedo = glm::vec3(albedo);
        v.medium.medium.extinction_per_m = glm::vec3(ext);
        INFO("g " << g << " albedo " << albedo << " extinction " << ext);
        CHECK(refusal(v, base.meshes) == "accepted");
      }
    }
  }
  // Lights at zero intensity, unbounded and bounded ranges, every shadow resolution.
  for (std::uint32_t res = scene::kMinShadowResolution; res <= scene::kMaxShadowResolution; res *= 2) {
    render::FrameView v = base.view;
    v.spot_lights.shadow[0].resolution = res;
    v.directional_lights.shadow[0].resolution = res;
    v.spot_lights.intensity_w_per_sr[0] = glm::vec3(0.0f);
    v.spot_lights.range_m[0] = res == scene::kMinShadowResolution ? 0.0f : 1e3f;
    INFO("resolution " << res);
    CHECK(refusal(v, base.meshes) == "accepted");
  }
  // No lights, no draws, no sky, no medium: an empty frame is valid.
  render::FrameView v = base.view;
  v.clear();
  v.camera = base.view.camera;
  CHECK(refusal(v, base.meshes) == "accepted");
}

TEST_CASE("Renderer::render refuses a bad host-filled FrameView with the column's message and renders nothing", "[null]") {
  ValidView base;
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = nullptr, .record_trace = false});
  render::GpuScene gpu;
  REQUIRE(gpu.upload(*device, base.scene).ok());
  auto r = render::Renderer::create(*device, jobs, gpu, {.width = kW, .height = kH, .max_shadow_resolution = 64});
  REQUIRE(r.ok());
  render::FrameView v = base.view;
  v.spot_lights.intensity_w_per_sr[0].z = -1.0f;
  const Status st = (*r)->render(base.registry, v);
  REQUIRE_FALSE(st.ok());
  CHECK(st.error().message.find("FrameView.spot_lights[0]") != std::string::npos);
  CHECK(st.error().message.find("SpotLight.intensity_w_per_sr") != std::string::npos);
  CHECK((*r)->frames_rendered() == 0);
  // The same renderer then renders the valid view.
  CHECK((*r)->render(base.registry, base.view).ok());
  CHECK((*r)->frames_rendered() == 1);
}

// A host that fills the FrameView from its own entity store (sandbox/minimal_host's HostWorld) gets
// the rows extract gives from a Brume registry of the same scene (in the host's own entity order),
// and the same frame byte for byte on the null device.
#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <type_traits>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "brume/scene/cathedral.hpp"
#include "brume/scene/pavilion.hpp"
#include "host_frame_paths.hpp"
#include "host_world.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 64, kH = 36;

// Each row of a column group as one tuple of floats, sorted: the host walks its own entity order,
// extract the registry's, so the two views hold the same rows in different orders.
template <class... Columns>
std::vector<std::vector<float>> sorted_rows(std::size_t n, const Columns&... columns) {
  std::vector<std::vector<float>> rows(n);
  const auto append = [&](std::vector<float>& row, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_same_v<T, float>) {
      row.push_back(value);
    } else if constexpr (std::is_same_v<T, std::uint32_t>) {
      row.push_back(static_cast<float>(value));
    } else if constexpr (std::is_same_v<T, scene::LightShadow>) {
      row.push_back(value.enabled ? 1.0f : 0.0f);
      row.push_back(static_cast<float>(value.resolution));
    } else if constexpr (std::is_same_v<T, glm::mat4>) {
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) row.push_back(value[c][r]);
    } else {
      for (int c = 0; c < T::length(); ++c) row.push_back(value[c]);
    }
  };
  for (std::size_t i = 0; i < n; ++i) (append(rows[i], columns[i]), ...);
  std::sort(rows.begin(), rows.end());
  return rows;
}

void require_same_columns(const render::FrameView& a, const render::FrameView& b) {
  CHECK(a.camera.view == b.camera.view);
  CHECK(a.camera.proj == b.camera.proj);
  CHECK(a.camera.view_proj == b.camera.view_proj);
  CHECK(a.camera.inv_view_proj == b.camera.inv_view_proj);
  CHECK(a.camera.position_m == b.camera.position_m);
  const auto points = [](const render::FrameView& v) {
    const auto& p = v.point_lights;
    return sorted_rows(p.size(), p.position_m, p.intensity_w_per_sr, p.range_m, p.shadow);
  };
  const auto spots = [](const render::FrameView& v) {
    const auto& s = v.spot_lights;
    return sorted_rows(s.size(), s.position_m, s.direction, s.intensity_w_per_sr, s.range_m, s.cos_inner, s.cos_outer, s.shadow);
  };
  const auto suns = [](const render::FrameView& v) {
    const auto& d = v.directional_lights;
    return sorted_rows(d.size(), d.direction, d.irradiance_w_per_m2, d.angular_radius_rad, d.shadow);
  };
  const auto draws = [](const render::FrameView& v) { return sorted_rows(v.draws.size(), v.draws.mesh, v.draws.world); };
  CHECK(points(a) == points(b));
  CHECK(spots(a) == spots(b));
  CHECK(suns(a) == suns(b));
  CHECK(draws(a) == draws(b));
  CHECK(a.sky.present == b.sky.present);
  CHECK(a.sky.zenith_radiance_w_per_m2_sr == b.sky.zenith_radiance_w_per_m2_sr);
  CHECK(a.medium.present == b.medium.present);
  CHECK(a.medium.medium.extinction_per_m == b.medium.medium.extinction_per_m);
  CHECK(a.medium.medium.albedo == b.medium.medium.albedo);
  CHECK(a.medium.medium.g == b.medium.medium.g);
}

}  // namespace

TEST_CASE("a host-filled FrameView holds the registry's rows in its own order and gives the same bytes on null", "[null]") {
  struct Case {
    const char* name;
    scene::SceneData scene;
  };
  // The pavilion has point lights and fog; the cathedral a sun and a spot light, both shadowed.
  for (Case& c : std::vector<Case>{{"pavilion", scene::build_pavilion(1)}, {"cathedral", scene::build_cathedral(1)}}) {
    INFO(c.name);
    jobs::JobSystem jobs({.worker_threads = 1});
    auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
    test::HostFramePaths p(*device, jobs, std::move(c.scene), kW, kH);
    REQUIRE(render::update_world_transforms(p.registry).ok());
    render::FrameView from_registry;
    REQUIRE(render::extract_frame(p.registry, {p.inst.camera, kW, kH, 0, 0.0}, from_registry).ok());

    const minimal_host::HostWorld world = minimal_host::host_world_from(p.scene);
    const std::int32_t cam = minimal_host::first_camera(world);
    REQUIRE(cam >= 0);
    render::FrameView from_host;
    minimal_host::fill_frame_view(world, cam, kW, kH, 0, from_host);
    REQUIRE(from_host.point_lights.size() + from_host.spot_lights.size() + from_host.directional_lights.size() > 0);
    REQUIRE(from_host.draws.size() > 0);
    require_same_columns(from_host, from_registry);

    const std::vector<std::uint8_t> registry_frame = p.render(p.registry, from_registry);
    // The host's path hands the renderer an empty registry: everything the core and the airlight
    // module read is in the FrameView.
    const ecs::Registry empty;
    const std::vector<std::uint8_t> host_frame = p.render(empty, from_host);
    CHECK(host_frame == registry_frame);
    // The comparison can fail: a frame without the fog differs.
    render::FrameView clear_air = from_host;
    clear_air.medium = {};
    CHECK(p.render(empty, clear_air) != registry_frame);
  }
}

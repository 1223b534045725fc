// On GL a host-fed FrameView (sandbox/minimal_host's HostWorld, its own entity order) gives the
// registry-fed frame of the same scene within 2 of 255 per channel: the same inputs through the
// same shaders, where only the rows' order (light sums, draw order at equal depths) may differ.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>

#include "brume/scene/cathedral.hpp"
#include "brume/scene/pavilion.hpp"
#include "host_frame_paths.hpp"
#include "host_world.hpp"

using namespace brume;

TEST_CASE("GL: a host-filled FrameView gives the registry-fed frame within 2 of 255 per channel", "[gl]") {
  constexpr std::uint32_t kW = 160, kH = 90;
  struct Case {
    const char* name;
    scene::SceneData scene;
  };
  for (Case& c : std::vector<Case>{{"pavilion", scene::build_pavilion(1)}, {"cathedral", scene::build_cathedral(1)}}) {
    INFO(c.name);
    jobs::JobSystem jobs({.worker_threads = 1});
    auto device = rhi::create_gl_device({});
    REQUIRE(device.ok());
    test::HostFramePaths p(**device, jobs, std::move(c.scene), kW, kH);
    REQUIRE(render::update_world_transforms(p.registry).ok());
    render::FrameView from_registry;
    REQUIRE(render::extract_frame(p.registry, {p.inst.camera, kW, kH, 0, 0.0}, from_registry).ok());
    const minimal_host::HostWorld world = minimal_host::host_world_from(p.scene);
    render::FrameView from_host;
    minimal_host::fill_frame_view(world, minimal_host::first_camera(world), kW, kH, 0, from_host);

    const std::vector<std::uint8_t> registry_frame = p.render(p.registry, from_registry);
    const ecs::Registry empty;
    const std::vector<std::uint8_t> host_frame = p.render(empty, from_host);
    render::FrameView clear_air = from_host;
    clear_air.medium = {};
    const std::vector<std::uint8_t> fog_off = p.render(empty, clear_air);
    REQUIRE(host_frame.size() == registry_frame.size());
    int worst = 0, fog_worst = 0;
    for (std::size_t i = 0; i < host_frame.size(); ++i) {
      if (i % 4 == 3) continue;
      worst = std::max(worst, std::abs(int{host_frame[i]} - int{registry_frame[i]}));
      fog_worst = std::max(fog_worst, std::abs(int{fog_off[i]} - int{registry_frame[i]}));
    }
    CHECK(worst <= 2);
    // The bound can fail: the frame without fog is further off than it.
    CHECK(fog_worst > 2);
    WARN(c.name << " on GL, host-fed vs registry-fed: worst " << worst << " of 255 (fog off vs on: " << fog_worst << ")");
  }
}

// HostFramePaths: one scene on one renderer with the fog (airlight) module, rendered from a
// registry-fed FrameView and from a host-fed one (sandbox/minimal_host's HostWorld), on any device.
#pragma once

#include <catch2/catch.hpp>

#include <memory>
#include <string>
#include <vector>

#include <brume/brume.hpp>

namespace brume::test {

struct HostFramePaths {
  scene::SceneData scene;
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;

  HostFramePaths(rhi::Device& device, jobs::JobSystem& jobs, scene::SceneData s, std::uint32_t w, std::uint32_t h)
      : scene(std::move(s)) {
    REQUIRE(gpu.upload(device, scene).ok());
    auto i = render::spawn_scene(scene, registry);
    REQUIRE(i.ok());
    inst = *i;
    auto r = render::Renderer::create(device, jobs, gpu, {.width = w, .height = h, .max_shadow_resolution = 64});
    REQUIRE(r.ok());
    renderer = std::move(*r);
    REQUIRE(renderer
                ->add_module(std::make_unique<airlight::AirlightModule>(airlight::AirlightModuleDesc{
                    .h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3}))
                .ok());
  }

  std::vector<std::uint8_t> render(const ecs::Registry& reg, const render::FrameView& view) {
    const Status st = renderer->render(reg, view);
    INFO((st.ok() ? std::string() : st.error().message));
    REQUIRE(st.ok());
    auto px = renderer->read_output_rgba8();
    REQUIRE(px.ok());
    return *px;
  }
};

}  // namespace brume::test

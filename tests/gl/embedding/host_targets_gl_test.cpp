// Host-target mode on GL (llvmpipe, 160x90), two ways.
//
// 1. The whole frame's own pre-media colour and depth handed back as host targets: the media
//    stage then has exactly the whole frame's inputs, so its composed colour must come back (the
//    same passes on the same driver), within 1e-6 relative.
// 2. A host with its own forward renderer (sandbox/minimal_host: Lambert, no shadows, no specular)
//    draws the pavilion into its own GL textures, imported by rhi::gl::import_texture; Brume adds
//    the fog. Where the host's surfaces agree with Brume's own (depth within 1e-5 and pre-fog
//    radiance within 2% + 1e-4), the fogged radiance must agree within that same 2% + 1e-4: the
//    media stage is T * colour + La with the same T and La. The fog's effect (fog on vs clear air)
//    is measured on the tone-mapped output.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <brume/brume.hpp>

#include "brume/rhi/gl/texture_import.hpp"
#include "brume/scene/pavilion.hpp"
#include "host_forward_renderer.hpp"
#include "host_target_capture.hpp"
#include "host_world.hpp"

using namespace brume;

namespace {

constexpr std::uint32_t kW = 160, kH = 90;

std::vector<float> floats(const std::vector<std::byte>& b) {
  std::vector<float> f(b.size() / sizeof(float));
  std::memcpy(f.data(), b.data(), f.size() * sizeof(float));
  return f;
}

void require_ok(const Status& st) {
  INFO((st.ok() ? std::string() : st.error().message));
  REQUIRE(st.ok());
}

struct Whole {
  scene::SceneData scene = scene::build_pavilion(1);
  render::GpuScene gpu;
  ecs::Registry registry;
  render::SceneInstance inst;
  std::unique_ptr<render::Renderer> renderer;
  test::CaptureModule* pre = nullptr;
  test::CaptureModule* final = nullptr;
  render::FrameView view;

  explicit Whole(rhi::Device& device, jobs::JobSystem& jobs) {
    require_ok(gpu.upload(device, scene));
    auto i = render::spawn_scene(scene, registry);
    REQUIRE(i.ok());
    inst = *i;
    auto r = render::Renderer::create(device, jobs, gpu, {.width = kW, .height = kH, .max_shadow_resolution = 64});
    REQUIRE(r.ok());
    renderer = std::move(*r);
    auto p = std::make_unique<test::CaptureModule>("capture-pre-media", render::Stage::media, kW, kH);
    pre = p.get();
    require_ok(renderer->add_module(std::move(p)));
    require_ok(renderer->add_module(std::make_unique<airlight::AirlightModule>(airlight::AirlightModuleDesc{
        .h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3})));
    auto f = std::make_unique<test::CaptureModule>("capture-final", render::Stage::clouds, kW, kH);
    final = f.get();
    require_ok(renderer->add_module(std::move(f)));
    require_ok(render::update_world_transforms(registry));
    require_ok(render::extract_frame(registry, {inst.camera, kW, kH, 0, 0.0}, view));
  }
  void set_captures(bool on) {
    renderer->set_module_enabled("capture-pre-media", on);
    renderer->set_module_enabled("capture-final", on);
  }
};

double rel(float a, float b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-4f}); }

}  // namespace

TEST_CASE("GL: host-target mode on the whole frame's own pre-media colour and depth gives its composed colour", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_gl_device({});
  REQUIRE(dev.ok());
  rhi::Device& device = **dev;
  Whole w(device, jobs);
  require_ok(w.renderer->render(w.registry, w.view));
  auto out = w.renderer->read_output_rgba8();
  REQUIRE(out.ok());
  const std::vector<std::uint8_t> whole_output = *out;
  const auto pre = test::read_all(device, w.pre->color);
  const auto depth = test::read_all(device, w.pre->depth);
  const auto composed = floats(test::read_all(device, w.final->color));
  REQUIRE(pre != test::read_all(device, w.final->color));

  auto color = device.create_texture({.name = "host-color", .format = rhi::Format::rgba32f, .width = kW, .height = kH,
                                      .usage = rhi::TextureUsage::sampled | rhi::TextureUsage::render_target});
  auto host_depth = device.create_texture(
      {.name = "host-depth", .format = rhi::Format::depth32f, .width = kW, .height = kH, .usage = rhi::TextureUsage::sampled});
  REQUIRE(color.ok());
  REQUIRE(host_depth.ok());
  require_ok(device.update_texture(*color, {}, pre));
  require_ok(device.update_texture(*host_depth, {}, depth));
  w.set_captures(false);
  require_ok(w.renderer->render(w.registry, w.view, {.color = *color, .depth = *host_depth, .tonemap_output = true}));
  const auto host = floats(test::read_all(device, *color));
  double worst = 0.0;
  for (std::size_t i = 0; i < host.size(); ++i) worst = std::max(worst, rel(host[i], composed[i]));
  CHECK(worst <= 1e-6);
  out = w.renderer->read_output_rgba8();
  REQUIRE(out.ok());
  int worst8 = 0;
  for (std::size_t i = 0; i < out->size(); ++i) worst8 = std::max(worst8, std::abs(int{(*out)[i]} - int{whole_output[i]}));
  CHECK(worst8 == 0);
  WARN("GL host-target vs whole frame on its own pre-media colour: worst relative " << worst << ", tone-mapped worst "
                                                                                  << worst8 << " of 255");
  CHECK(gl::debug_error_count() == 0);
}

TEST_CASE("GL: a host's own forward renderer plus Brume's fog agrees with Brume's whole frame where the surfaces agree", "[gl]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_gl_device({});
  REQUIRE(dev.ok());
  rhi::Device& device = **dev;
  Whole w(device, jobs);
  require_ok(w.renderer->render(w.registry, w.view));
  const auto whole_pre = floats(test::read_all(device, w.pre->color));
  const auto whole_depth = floats(test::read_all(device, w.pre->depth));
  const auto whole_final = floats(test::read_all(device, w.final->color));
  w.set_captures(false);

  // The host: its own entity store, its own FrameView, its own renderer and textures.
  const minimal_host::HostWorld world = minimal_host::host_world_from(w.scene);
  render::FrameView view;
  minimal_host::fill_frame_view(world, minimal_host::first_camera(world), kW, kH, 0, view);
  std::string error;
  auto forward = minimal_host::HostForwardRenderer::create(w.scene, kW, kH, error);
  INFO(error);
  REQUIRE(forward != nullptr);
  auto color = rhi::gl::import_texture(device, forward->color_texture(),
                                       {.name = "host-color", .format = rhi::Format::rgba16f, .width = kW, .height = kH,
                                        .usage = rhi::TextureUsage::sampled | rhi::TextureUsage::render_target});
  auto depth = rhi::gl::import_texture(device, forward->depth_texture(),
                                       {.name = "host-depth", .format = rhi::Format::depth32f, .width = kW, .height = kH,
                                        .usage = rhi::TextureUsage::sampled});
  REQUIRE(color.ok());
  REQUIRE(depth.ok());
  const ecs::Registry no_components;

  // Clear air: no media pass runs, the tone map reads the host's colour as it drew it.
  render::FrameView clear = view;
  clear.medium = {};
  forward->draw(world, clear, false);
  device.invalidate_state_cache();
  require_ok(w.renderer->render(no_components, clear, {.color = *color, .depth = *depth, .tonemap_output = true}));
  auto out = w.renderer->read_output_rgba8();
  REQUIRE(out.ok());
  const std::vector<std::uint8_t> clear_output = *out;

  forward->draw(world, view, true);
  const std::vector<float> host_pre = forward->read_color();
  const auto host_depth = floats(test::read_all(device, *depth));
  device.invalidate_state_cache();
  require_ok(w.renderer->render(no_components, view, {.color = *color, .depth = *depth, .tonemap_output = true}));
  const std::vector<float> host_final = forward->read_color();
  out = w.renderer->read_output_rgba8();
  REQUIRE(out.ok());
  const std::vector<std::uint8_t> fog_output = *out;

  std::size_t agree = 0, nonfinite = 0;
  double worst = 0.0;
  for (std::size_t p = 0; p < std::size_t{kW} * kH; ++p) {
    bool same = std::abs(host_depth[p] - whole_depth[p]) <= 1e-5f;
    for (std::size_t c = 0; c < 3; ++c) {
      const float a = host_pre[4 * p + c], b = whole_pre[4 * p + c];
      same = same && std::abs(a - b) <= 0.02f * std::max(std::abs(a), std::abs(b)) + 1e-4f;
      nonfinite += std::isfinite(host_final[4 * p + c]) ? 0 : 1;
    }
    if (!same) continue;
    ++agree;
    for (std::size_t c = 0; c < 3; ++c) {
      const float a = host_final[4 * p + c], b = whole_final[4 * p + c];
      worst = std::max(worst, (std::abs(a - b) - 1e-4) / std::max({std::abs(a), std::abs(b), 1e-30f}));
    }
  }
  const double agree_fraction = static_cast<double>(agree) / (kW * kH);
  CHECK(nonfinite == 0);
  // The sky (the far plane in fog) and the lit floor agree; the lanterns' shadowed and specular
  // surfaces are where the host's own lighting differs.
  CHECK(agree_fraction >= 0.25);
  CHECK(worst <= 0.02);
  std::size_t changed = 0;
  double mean = 0.0;
  for (std::size_t p = 0; p < std::size_t{kW} * kH; ++p) {
    bool any = false;
    for (std::size_t c = 0; c < 3; ++c) {
      const int e = std::abs(int{fog_output[4 * p + c]} - int{clear_output[4 * p + c]});
      mean += e;
      any = any || e != 0;
    }
    changed += any ? 1 : 0;
  }
  mean /= 3.0 * kW * kH;
  const double changed_fraction = static_cast<double>(changed) / (kW * kH);
  CHECK(changed_fraction >= 0.25);
  CHECK(mean >= 0.5);
  WARN("GL forward host + Brume fog vs Brume's whole frame: surfaces agree on " << 100.0 * agree_fraction
       << "% of pixels, worst relative difference there " << worst << "; fog on vs clear air: " << 100.0 * changed_fraction
       << "% of pixels changed, mean " << mean << " of 255");
  CHECK(gl::debug_error_count() == 0);
  (void)device.destroy(*color);
  (void)device.destroy(*depth);
}

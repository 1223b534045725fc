// Flicker: the block and the camera move together through a fixed grid under a sun straight down, so
// the exact frame is the same every frame (everything that lights or occludes the block moves with
// it, and the sun is translation invariant); what changes on the block's pixels from one frame to the
// next is the grid's discretisation, the flicker the accumulation skip is meant to damp.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "brume/render/gbuffer_surface.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "sslpv_frame.hpp"

using namespace brume;

namespace {

struct Flicker {
  double mean_change = 0;  // mean over frame pairs and the block's pixels of |L_{k+1} - L_k| (all channels)
  double mean_light = 0;   // mean SSLPV light on the block's pixels (on - off, frame 0)
  std::size_t pixels = 0;
};

// `frames` frames, the block and camera moved by `step_cells` cells along x (and half that along z)
// each frame; the grid is the volume's fixed 16^3 over 1 m, 6.25 cm cells.
Flicker measure(int skip, int frames, float step_cells) {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto dev = rhi::create_null_device({.jobs = &jobs});
  test::SslpvFrame f(*dev, jobs, true, true, true);
  REQUIRE(f.module().set_parameter("sslpv.skip", std::to_string(skip)).ok());
  ecs::Registry& reg = f.registry();
  auto& block = reg.get<scene::Transform>(f.instance().nodes[1]);
  auto& camera = reg.get<scene::Transform>(f.instance().camera);
  const glm::vec3 eye0 = camera.translation_m;
  const float cell = 1.0f / 16.0f;
  std::vector<float> prev, mask;
  Flicker out;
  double change = 0;
  std::size_t count = 0;
  for (int k = 0; k < frames; ++k) {
    const glm::vec3 shift = step_cells * cell * static_cast<float>(k) * glm::vec3(1.0f, 0.0f, 0.5f);
    block.translation_m = test::kBlockCentre + shift;
    camera.translation_m = eye0 + shift;
    const std::vector<float> on = f.render();
    const std::vector<float> nrm = f.normals();
    REQUIRE(f.module().set_parameter("sslpv.enabled", "off").ok());
    const std::vector<float> off = f.render();
    REQUIRE(f.module().set_parameter("sslpv.enabled", "on").ok());
    // SSLPV's own light: the core's shading has its own discretisation (shadow-map texels).
    std::vector<float> img(on.size());
    for (std::size_t i = 0; i < on.size(); ++i) img[i] = on[i] - off[i];
    if (k == 0) {
      double light = 0;
      for (std::size_t i = 0; i < std::size_t{test::kSslpvW} * test::kSslpvH; ++i) {
        if (render::translucent_index_of(nrm[4 * i + 3]) < 0) continue;
        for (std::size_t c = 0; c < 3; ++c) light += img[4 * i + c];
        ++out.pixels;
      }
      out.mean_light = light / (3.0 * static_cast<double>(out.pixels));
    } else {
      // Pixels that show the block in both frames (the frames should be identical, so nearly all).
      for (std::size_t i = 0; i < std::size_t{test::kSslpvW} * test::kSslpvH; ++i) {
        if (render::translucent_index_of(nrm[4 * i + 3]) < 0 || mask[i] == 0.0f) continue;
        for (std::size_t c = 0; c < 3; ++c) change += std::fabs(static_cast<double>(img[4 * i + c]) - prev[4 * i + c]);
        count += 3;
      }
    }
    prev = img;
    mask.assign(std::size_t{test::kSslpvW} * test::kSslpvH, 0.0f);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = render::translucent_index_of(nrm[4 * i + 3]) >= 0 ? 1.0f : 0.0f;
  }
  out.mean_change = change / static_cast<double>(count);
  return out;
}

}  // namespace

TEST_CASE("SSLPV flicker: the block's frame-to-frame change while it moves through the grid stays bounded",
          "[sslpv][null][flicker]") {
  // 6 frames, a quarter of a cell per frame: the block crosses 1.25 cells, so its faces meet the
  // cell faces at every quarter alignment. Figures: the mean |change| per pixel and channel over the
  // mean light SSLPV adds to the block. Measured 0.036 with the skip 2 (default), 0.052 with skip 0.
  // The same scan at 0.1 / 0.2 / 0.37 / 0.5 cells per frame over 9 frames gave 0.025 / 0.026 /
  // 0.052 / 0.053 against 0.050 / 0.044 / 0.070 / 0.066, so the skip lowers the relative flicker by
  // 21-50% at every speed (the absolute change by 2.2-3.4x). Unmoved, the change is exactly 0.
  const Flicker skip2 = measure(2, 6, 0.25f), skip0 = measure(0, 6, 0.25f);
  const double r2 = skip2.mean_change / skip2.mean_light, r0 = skip0.mean_change / skip0.mean_light;
  CAPTURE(skip2.pixels, skip2.mean_light, skip2.mean_change, r2, skip0.mean_light, skip0.mean_change, r0);
  REQUIRE(skip2.pixels > 400);
  REQUIRE(skip2.mean_light > 0.0);
  // The bound: 5% of the light per frame at a quarter cell per frame (measured 3.6%).
  CHECK(r2 < 0.05);
  // Lower with the skip than without, with margin (measured ratio 0.70; 0.50-0.79 over the scan).
  CHECK(r2 < 0.85 * r0);
}

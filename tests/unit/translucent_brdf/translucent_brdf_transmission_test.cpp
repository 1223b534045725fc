// Lcr in the frame on the null device: translucent-brdf-thickness and -transmission on a slab of known
// thickness lit from behind, against lcr_term (brdf_sss_terms.hpp) with the chord the slab's geometry
// gives each pixel; the passes' presence; thread determinism; the back face's shadow.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "brume/rhi/null/null_device.hpp"
#include "brume/translucent_brdf/brdf_sss_terms.hpp"
#include "translucent_brdf_constants.h"
#include "translucent_brdf_module_test_frame.hpp"

using namespace brume;
using translucent_brdf::DebugView;

namespace {

constexpr double kSlab = 0.02;  // thickness (m): e^{-sigma_t' d} = 0.59 .. 0.47 for the floor's medium

void set_view(test::TbrdfFrame& f, DebugView v, double lambda3 = 1.0) {
  translucent_brdf::TranslucentBrdfSettings s = f.module().settings();
  s.view = v;
  s.weights.lambda3 = lambda3;
  REQUIRE(f.module().set_settings(s).ok());
}

test::TbrdfFrame slab_frame(rhi::Device& device, jobs::JobSystem& jobs, bool card = false, std::uint32_t w = test::kTbrdfW,
                            std::uint32_t h = test::kTbrdfH, double thickness = kSlab) {
  return test::TbrdfFrame(device, jobs, test::tbrdf_slab_scene(thickness, card), test::kTbrdfSlabEye, glm::dvec3(0.0), w, h);
}

// The pixel's ray through the slab: where it enters the front face and leaves by the back face,
// if both lie within `margin` of the slab's edges (elsewhere it leaves through a side face).
struct Chord {
  bool inside = false;
  glm::dvec3 front{0.0}, back{0.0};
  double cos_o = 0.0;
};
Chord chord(const test::TbrdfFrame& f, double sx, double sy, double margin, double thickness = kSlab) {
  Chord c;
  const glm::dvec3 d = f.ray_dir(sx, sy);
  const glm::dvec3 eye = test::kTbrdfSlabEye;
  c.front = eye + d * ((thickness / 2 - eye.z) / d.z);
  c.back = eye + d * ((-thickness / 2 - eye.z) / d.z);
  const double lim = test::kTbrdfSlabHalf - margin;
  c.inside = std::abs(c.back.x) < lim && std::abs(c.back.y) < lim;
  c.cos_o = -d.z;
  return c;
}

translucent_brdf::DipoleMaterial channel(int c) {
  const scene::TranslucentMaterial m = test::tbrdf_floor_medium();
  return {m.sigma_s_reduced_per_m[c], m.sigma_a_per_m[c], m.ior};
}

}  // namespace

TEST_CASE("A slab lit from behind: the frame's Lcr is lcr_term with the slab's chord at every pixel", "[translucent_brdf]") {
  // Per pixel: d = |x_back - x_front| along the pixel's ray (t / cos), cos_o = N.V, cos_back = 1
  // (the light meets the back face at normal incidence), E_back the light's irradiance, per
  // channel lcr_term; thickness t from 0.5 mm (e^{-sigma_t' d} ~ 0.98) to 10 cm (~0.03). The
  // thickness view shows d (x 100 / m). Budget: float arithmetic and the depth32f of both depth
  // targets (the chord rebuilt from two window depths at 1.5 m, an absolute error of a few um in d):
  // measured worst on Lcr 7.9e-5 (0.5 mm), 7.1e-5 (2 cm), 1.2e-4 (10 cm); on d 3.1e-6 m; bounds
  // 5e-4 relative and 1e-5 m.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  for (const double t : {0.0005, kSlab, 0.1}) {
    DYNAMIC_SECTION("thickness " << t << " m") {
      test::TbrdfFrame f = slab_frame(*device, jobs, false, test::kTbrdfW, test::kTbrdfH, t);
      set_view(f, DebugView::transmission);
      const std::vector<float> lcr = f.render();
      set_view(f, DebugView::thickness);
      const std::vector<float> thick = f.render();
      double worst_lcr = 0.0, worst_d = 0.0;
      int n = 0;
      for (std::uint32_t y = 0; y < f.height(); ++y)
        for (std::uint32_t x = 0; x < f.width(); ++x) {
          const Chord c = chord(f, x + 0.5, y + 0.5, 0.02, t);
          if (!c.inside) continue;
          ++n;
          const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
          const double d = glm::length(c.back - c.front);
          worst_d = std::max(worst_d, std::abs(thick[i] / BRUME_TBRDF_THICKNESS_VIEW_PER_M - d));
          for (int ch = 0; ch < 3; ++ch) {
            const double expect = translucent_brdf::lcr_term(channel(ch), c.cos_o, 1.0, d, test::kTbrdfSlabSun[ch]);
            worst_lcr = std::max(worst_lcr, std::abs(lcr[i + static_cast<std::size_t>(ch)] - expect) / expect);
          }
        }
      REQUIRE(n > 2500);
      WARN("slab " << t << " m, Lcr vs lcr_term: worst " << worst_lcr << ", thickness worst " << worst_d << " m over " << n
                   << " pixels");
      CHECK(worst_lcr < 5e-4);
      CHECK(worst_d < 1e-5);
    }
  }
}

TEST_CASE("An open mesh has no back face: Lcr and d are 0 on the floor", "[translucent_brdf]") {
  // The floor frame's single quad: the thickness pass culls its only (front) face, so no pixel has
  // a back face and the transmission pass leaves Lcr out, under a low lamp that lights it from above.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::low_point, true, 80, 45);
  for (const DebugView v : {DebugView::transmission, DebugView::thickness}) {
    set_view(f, v);
    const std::vector<float> img = f.render();
    float peak = 0.0f;
    for (std::size_t i = 0; i < img.size(); ++i)
      if (i % 4 != 3) peak = std::max(peak, img[i]);
    CHECK(peak == 0.0f);
  }
  set_view(f, DebugView::irradiance);
  const std::vector<float> irr = f.render();
  CHECK(*std::max_element(irr.begin(), irr.end()) > 0.0f);  // the floor is lit: the zeros are Lcr's own
}

TEST_CASE("Eq. 4 with lambda3: on the back-lit slab the full frame is lambda3 Lcr", "[translucent_brdf]") {
  // The front faces see no light (it arrives from behind, no sky): Phong, Lss and Lsm are 0 there,
  // so the composed pixel is lambda3 Lcr exactly; with lambda3 = 0 it is the core's 0.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f = slab_frame(*device, jobs, false, 80, 45);
  set_view(f, DebugView::transmission);
  const std::vector<float> lcr = f.render();
  set_view(f, DebugView::full, 0.5);
  const std::vector<float> full = f.render();
  set_view(f, DebugView::full, 0.0);
  const std::vector<float> off = f.render();
  double worst = 0.0, peak = 0.0, off_peak = 0.0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (i % 4 == 3) continue;
    worst = std::max(worst, std::abs(full[i] - 0.5 * lcr[i]) / std::max(0.5 * lcr[i], 1e-6));
    peak = std::max(peak, static_cast<double>(lcr[i]));
    off_peak = std::max(off_peak, static_cast<double>(off[i]));
  }
  CHECK(peak > 0.01);
  CHECK(worst < 1e-3);  // SceneColor is rgba16f: 2^-11 relative
  CHECK(off_peak == 0.0);
}

TEST_CASE("The thickness and transmission passes run only when Lcr is used", "[translucent_brdf]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f = slab_frame(*device, jobs, false, 80, 45);
  auto ours = [&] {
    std::vector<std::string> names;
    for (const auto& n : f.pass_names())
      if (n.rfind("translucent-brdf-", 0) == 0) names.push_back(n);
    return names;
  };
  const std::vector<std::string> four{"translucent-brdf-irradiance", "translucent-brdf-single", "translucent-brdf-multiple",
                                      "translucent-brdf-compose"};
  const std::vector<std::string> six{"translucent-brdf-irradiance", "translucent-brdf-single",
                                     "translucent-brdf-multiple",   "translucent-brdf-thickness",
                                     "translucent-brdf-transmission", "translucent-brdf-compose"};
  set_view(f, DebugView::full, 1.0);
  (void)f.render();
  CHECK(ours() == six);
  set_view(f, DebugView::full, 0.0);
  (void)f.render();
  CHECK(ours() == four);
  set_view(f, DebugView::thickness, 0.0);
  (void)f.render();
  CHECK(ours() == six);
}

TEST_CASE("The back-lit slab's frame is bit-identical for 1 and 3 threads", "[translucent_brdf]") {
  std::vector<float> frames[2];
  for (int t = 0; t < 2; ++t) {
    jobs::JobSystem jobs({.worker_threads = t == 0 ? 0u : 2u});
    auto device = rhi::create_null_device({.jobs = &jobs});
    test::TbrdfFrame f = slab_frame(*device, jobs, true, 80, 45);
    frames[t] = f.render();
  }
  REQUIRE(frames[0].size() == frames[1].size());
  CHECK(std::memcmp(frames[0].data(), frames[1].data(), frames[0].size() * sizeof(float)) == 0);
}

TEST_CASE("Lcr sees the shadow at the back face: a card behind half the slab darkens that half", "[translucent_brdf]") {
  // The card covers x > 0 between the light and the slab: there the back face is in its shadow and
  // Lcr is 0; on x < 0 the back face is lit and Lcr is lcr_term's (the slab's own back face is the
  // nearest surface to the light, so the shadow test passes it). Pixels within 5 cm of x = 0 are
  // left out (the map's texels and PCF).
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f = slab_frame(*device, jobs, true);
  set_view(f, DebugView::transmission);
  const std::vector<float> lcr = f.render();
  int lit = 0, lit_ok = 0, dark = 0, dark_ok = 0;
  for (std::uint32_t y = 0; y < f.height(); ++y)
    for (std::uint32_t x = 0; x < f.width(); ++x) {
      const Chord c = chord(f, x + 0.5, y + 0.5, 0.05);
      if (!c.inside || std::abs(c.back.x) < 0.05) continue;
      const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
      const double d = glm::length(c.back - c.front);
      const double expect = translucent_brdf::lcr_term(channel(0), c.cos_o, 1.0, d, test::kTbrdfSlabSun[0]);
      if (c.back.x > 0.0) {
        ++dark;
        dark_ok += lcr[i] == 0.0f ? 1 : 0;
      } else {
        ++lit;
        lit_ok += std::abs(lcr[i] - expect) < 1e-3 * expect ? 1 : 0;
      }
    }
  REQUIRE(lit > 1000);
  REQUIRE(dark > 1000);
  CHECK(lit_ok == lit);
  CHECK(dark_ok == dark);
}

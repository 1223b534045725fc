// TranslucentBrdfModule on the null device: the passes' CPU kernels through the whole frame against
// closed forms and the CPU reference terms (brdf_sss_terms.hpp), on the flat translucent floor of
// translucent_brdf_module_test_frame.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/translucent_brdf/brdf_sss_terms.hpp"
#include "brume/translucent_brdf/dipole.hpp"
#include "translucent_brdf_constants.h"
#include "translucent_brdf_module_test_frame.hpp"

using namespace brume;
using translucent_brdf::DebugView;

namespace {

constexpr double kPi = 3.14159265358979323846;

translucent_brdf::DipoleMaterial channel(int c) {
  const scene::TranslucentMaterial m = test::tbrdf_floor_medium();
  return {m.sigma_s_reduced_per_m[c], m.sigma_a_per_m[c], m.ior};
}

void set_view(test::TbrdfFrame& f, DebugView v, int samples = BRUME_TBRDF_DEFAULT_SAMPLES) {
  translucent_brdf::TranslucentBrdfSettings s = f.module().settings();
  s.view = v;
  s.samples = samples;
  REQUIRE(f.module().set_settings(s).ok());
}

// The radius of sample k of n, as the module's block holds it (float).
double sample_radius(const translucent_brdf::DipoleCoefficients& k, int i, int n) {
  return static_cast<double>(static_cast<float>(translucent_brdf::dipole_sample_radius(k, (i + 0.5) / n)));
}

// The kernel's tangent frame for the floor's normal (0, 1, 0): t = (0, 0, 1), b = (1, 0, 0).
glm::dvec3 sample_point(const glm::dvec3& p, double r, int k) {
  const double a = static_cast<double>(static_cast<float>(k) * static_cast<float>(BRUME_TBRDF_GOLDEN_ANGLE));
  return p + r * (std::cos(a) * glm::dvec3(0, 0, 1) + std::sin(a) * glm::dvec3(1, 0, 0));
}

struct Landing {
  bool on_screen = false;
  bool near_edge = false;  // within 1e-3 px of a texel edge: float and double may disagree on the texel
  glm::dvec2 texel_centre{0.0};
};
Landing land(const test::TbrdfFrame& f, const glm::dvec3& q) {
  Landing l;
  const auto s = f.project(q);
  if (!s) return l;
  const double w = f.width(), h = f.height();
  l.on_screen = s->x >= 0.0 && s->y >= 0.0 && s->x < w && s->y < h;
  const double fx = s->x - std::floor(s->x), fy = s->y - std::floor(s->y);
  l.near_edge = std::min({fx, 1.0 - fx, fy, 1.0 - fy, std::abs(s->x), std::abs(s->y), std::abs(w - s->x),
                          std::abs(h - s->y)}) < 1e-3;
  l.texel_centre = glm::floor(*s) + 0.5;
  return l;
}

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-30); }

}  // namespace

TEST_CASE("Under a uniform sun the floor's Lsm is Ft/pi Rd_total E times the share of samples on screen", "[translucent_brdf]") {
  // A flat, uniformly lit half-space: every sample's rebuilt distance equals its aimed radius, so
  // each contributes Rd_total E / N exactly (the estimator's weight Rd(d) / pdf(r) = Rd_total) and
  // the gather is Ft(N.V)/pi Rd_total E_t (Jensen's Sd integrated over the plane) up to the samples
  // that leave the screen. Budget: float arithmetic of the kernel (Rd(d)/Rd(r) at d = r rebuilt
  // from depth32f): 2e-4.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::overhead_sun);
  const float eta = test::tbrdf_floor_medium().ior;
  const glm::dvec3 sun(2.0, 1.5, 1.0);
  const double ft_in = translucent_brdf::fresnel_transmittance(eta, 1.0);

  set_view(f, DebugView::irradiance);
  const std::vector<float> irr = f.render();
  set_view(f, DebugView::multiple);
  const std::vector<float> lsm = f.render();
  const int n = BRUME_TBRDF_DEFAULT_SAMPLES;
  double worst_e = 0.0, worst_m = 0.0;
  int checked = 0;
  for (std::uint32_t y = 0; y < f.height(); y += 3)
    for (std::uint32_t x = 0; x < f.width(); x += 3) {
      const auto hit = f.floor_hit(x + 0.5, y + 0.5);
      if (!hit) continue;
      const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
      const glm::dvec3 to_eye = glm::normalize(test::TbrdfFrame::kEye - *hit);
      const double ft_out = translucent_brdf::fresnel_transmittance(eta, to_eye.y);
      bool skip = false;
      double expect[3];
      for (int c = 0; c < 3 && !skip; ++c) {
        const auto k = translucent_brdf::dipole_coefficients(channel(c));
        int on = 0;
        for (int s = 0; s < n; ++s) {
          const Landing l = land(f, sample_point(*hit, sample_radius(k, s, n), s));
          skip = skip || l.near_edge;
          on += l.on_screen && f.floor_hit(l.texel_centre.x, l.texel_centre.y) ? 1 : 0;
        }
        expect[c] = ft_out / kPi * translucent_brdf::dipole_rd_total(k) * sun[c] * ft_in * on / n;
      }
      if (skip) continue;
      ++checked;
      for (int c = 0; c < 3; ++c) {
        worst_e = std::max(worst_e, rel(irr[i + c], sun[c] * ft_in / kPi));
        worst_m = std::max(worst_m, rel(lsm[i + c], expect[c]));
      }
    }
  REQUIRE(checked > 500);
  INFO("pixels " << checked << ", worst irradiance " << worst_e << ", worst Lsm " << worst_m);
  CHECK(worst_e < 1e-5);
  CHECK(worst_m < 2e-4);
}

TEST_CASE("Under a low point light the kernel's Lsm is lsm_estimate over the same samples", "[translucent_brdf]") {
  // The reference is brdf_sss_terms.hpp's double lsm_estimate fed the samples the kernel draws: sample
  // k of channel c at radius r_k (the block's float radius), pdf Rd(r_k)/Rd_total, the irradiance
  // of the texel it lands on (the light's I cos / d^2 Ft at that texel's floor point, in double),
  // zero for samples off the floor or the screen. Budget: float kernel and the irradiance pass's
  // float E: 1e-3 relative.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::low_point);
  const float eta = test::tbrdf_floor_medium().ior;
  const glm::dvec3 lamp_pos(0.15, 0.25, -0.9), lamp(0.6, 0.5, 0.4);
  auto irradiance = [&](const glm::dvec3& x, int c) {
    const glm::dvec3 d = lamp_pos - x;
    const double d2 = glm::dot(d, d), cos_i = d.y / std::sqrt(d2);
    return lamp[c] / d2 * cos_i * translucent_brdf::fresnel_transmittance(eta, cos_i);
  };
  for (const int n : {4, BRUME_TBRDF_DEFAULT_SAMPLES}) {
    DYNAMIC_SECTION("samples " << n) {
      set_view(f, DebugView::multiple, n);
      const std::vector<float> lsm = f.render();
      double worst = 0.0;
      int checked = 0;
      for (std::uint32_t y = 2; y < f.height(); y += 5)
        for (std::uint32_t x = 2; x < f.width(); x += 5) {
          const auto hit = f.floor_hit(x + 0.5, y + 0.5);
          if (!hit) continue;
          const double cos_o = glm::normalize(test::TbrdfFrame::kEye - *hit).y;
          bool skip = false;
          double expect[3];
          for (int c = 0; c < 3 && !skip; ++c) {
            const auto k = translucent_brdf::dipole_coefficients(channel(c));
            std::vector<translucent_brdf::IrradianceSample> samples;
            for (int s = 0; s < n; ++s) {
              const double r = sample_radius(k, s, n);
              const Landing l = land(f, sample_point(*hit, r, s));
              skip = skip || l.near_edge;
              const auto xc = l.on_screen ? f.floor_hit(l.texel_centre.x, l.texel_centre.y) : std::nullopt;
              samples.push_back({r, xc ? irradiance(*xc, c) : 0.0, translucent_brdf::dipole_area_pdf(k, r)});
            }
            expect[c] = translucent_brdf::lsm_estimate(k, eta, cos_o, samples);
          }
          if (skip) continue;
          ++checked;
          const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
          for (int c = 0; c < 3; ++c) worst = std::max(worst, rel(lsm[i + c], expect[c]));
        }
      REQUIRE(checked > 150);
      INFO("pixels " << checked << ", worst relative " << worst);
      CHECK(worst < 1e-3);
    }
  }
}

TEST_CASE("The naive full-neighbourhood gather integrates the same dipole", "[translucent_brdf]") {
  // Sum of Rd(d) E dA over a 2R+1 square of pixels: the midpoint rule of the plane integral, which
  // converges to Rd_total E for a square that holds the kernel. R = 24 px (38 cm at the frame's
  // centre, 1.6 cm pixels) holds all but e^{-sigma_tr R} ~ 2% of the widest channel (1/sigma_tr = 9 cm);
  // cells of 0.4..0.6 zr overestimate the kernel's peak by a few per cent (measured worst 1.1%, 1.3%,
  // 1.8% for R, G, B; a B channel with 1/sigma_tr = 2 px gave 7%): within 4% of the importance gather.
  // Four LpvVolume boxes hand every floor pixel but a 0.2 m square around the centre to SSLPV, so
  // the 2401-texel gather runs on ~150 pixels only.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::overhead_sun);
  const scene::LpvVolume boxes[] = {{{-4, -1, -4}, {-0.1f, 1, 4}, {32, 32, 32}, 8},
                                    {{0.1f, -1, -4}, {4, 1, 4}, {32, 32, 32}, 8},
                                    {{-4, -1, -4}, {4, 1, -1.1f}, {32, 32, 32}, 8},
                                    {{-4, -1, -0.9f}, {4, 1, 4}, {32, 32, 32}, 8}};
  for (const scene::LpvVolume& b : boxes) f.registry().emplace<scene::LpvVolume>(f.registry().create(), b);
  translucent_brdf::TranslucentBrdfSettings s = f.module().settings();
  s.view = DebugView::multiple;
  s.samples = BRUME_TBRDF_MAX_SAMPLES;
  REQUIRE(f.module().set_settings(s).ok());
  const std::vector<float> importance = f.render();
  s.gather = translucent_brdf::GatherMode::naive;
  s.naive_radius_px = 24;
  REQUIRE(f.module().set_settings(s).ok());
  const std::vector<float> naive = f.render();
  double worst[3] = {0.0, 0.0, 0.0};
  int checked = 0;
  for (std::uint32_t y = 0; y < f.height(); ++y)
    for (std::uint32_t x = 0; x < f.width(); ++x) {
      const auto hit = f.floor_hit(x + 0.5, y + 0.5);
      if (!hit || std::abs(hit->x) > 0.08 || std::abs(hit->z + 1.0) > 0.08) continue;
      ++checked;
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (std::size_t{y} * f.width() + x) * 4 + static_cast<std::size_t>(c);
        REQUIRE(importance[i] > 0.0f);
        worst[c] = std::max(worst[c], rel(naive[i], importance[i]));
      }
    }
  REQUIRE(checked > 30);
  INFO("pixels " << checked << ", worst naive vs importance R " << worst[0] << " G " << worst[1] << " B " << worst[2]);
  for (double w : worst) CHECK(w < 0.04);
}

TEST_CASE("No translucent-brdf pass in a frame without a translucent surface", "[translucent_brdf]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  auto count = [](const std::vector<std::string>& names) {
    return std::count_if(names.begin(), names.end(), [](const std::string& n) { return n.rfind("translucent-brdf-", 0) == 0; });
  };
  SECTION("opaque floor: the frame is the core's") {
    test::TbrdfFrame f(*device, jobs, test::TbrdfLight::overhead_sun, false);
    (void)f.render();
    CHECK(count(f.pass_names()) == 0);
  }
  SECTION("translucent floor: the six passes, in order") {
    test::TbrdfFrame f(*device, jobs, test::TbrdfLight::overhead_sun, true);
    (void)f.render();
    const auto names = f.pass_names();
    std::vector<std::string> ours;
    for (const auto& n : names)
      if (n.rfind("translucent-brdf-", 0) == 0) ours.push_back(n);
    CHECK(ours == std::vector<std::string>{"translucent-brdf-irradiance", "translucent-brdf-single",
                                           "translucent-brdf-multiple", "translucent-brdf-thickness",
                                           "translucent-brdf-transmission", "translucent-brdf-compose"});
  }
}

TEST_CASE("The composed frame is bit-identical for 1 and 3 threads", "[translucent_brdf]") {
  std::vector<float> frames[2];
  for (int t = 0; t < 2; ++t) {
    jobs::JobSystem jobs({.worker_threads = t == 0 ? 0u : 2u});
    auto device = rhi::create_null_device({.jobs = &jobs});
    test::TbrdfFrame f(*device, jobs, test::TbrdfLight::low_point, true, 80, 45);
    frames[t] = f.render();
  }
  REQUIRE(frames[0].size() == frames[1].size());
  CHECK(std::memcmp(frames[0].data(), frames[1].data(), frames[0].size() * sizeof(float)) == 0);
}

TEST_CASE("Eq. 4 on the module's pixels: lambda1 core + lambda2 (lambda_s Lss + lambda_m Lsm)", "[translucent_brdf]") {
  // The full view against the separately rendered terms, with weights away from 1 so each one shows.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::low_point, true, 80, 45);
  translucent_brdf::TranslucentBrdfSettings s = f.module().settings();
  s.weights = {0.5, 1.5, 1.0, 0.7, 1.3};
  REQUIRE(f.module().set_settings(s).ok());
  const std::vector<float> full = f.render();
  set_view(f, DebugView::phong);
  const std::vector<float> core = f.render();
  set_view(f, DebugView::single);
  const std::vector<float> lss = f.render();
  set_view(f, DebugView::multiple);
  const std::vector<float> lsm = f.render();
  double worst = 0.0, lss_peak = 0.0, lsm_peak = 0.0;
  for (std::size_t i = 0; i < full.size(); ++i) {
    if (i % 4 == 3) continue;
    const double expect = 0.5 * core[i] + 1.5 * (0.7 * lss[i] + 1.3 * lsm[i]);
    worst = std::max(worst, std::abs(full[i] - expect) / std::max(expect, 1e-6));
    lss_peak = std::max(lss_peak, static_cast<double>(lss[i]));
    lsm_peak = std::max(lsm_peak, static_cast<double>(lsm[i]));
  }
  CHECK(lss_peak > 0.0);
  CHECK(lsm_peak > 0.0);
  CHECK(worst < 1e-6);
}

TEST_CASE("Translucent pixels inside an LpvVolume are SSLPV's: the module passes them through", "[translucent_brdf]") {
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::low_point, true, 80, 45);
  set_view(f, DebugView::phong);
  const std::vector<float> core = f.render();
  set_view(f, DebugView::full);
  const ecs::Entity e = f.registry().create();
  f.registry().emplace<scene::LpvVolume>(e, scene::LpvVolume{{-3.0f, -1.0f, -3.0f}, {0.0f, 1.0f, 3.0f}, {32, 32, 32}, 8});
  const std::vector<float> img = f.render();
  int inside_same = 0, inside = 0, outside_changed = 0, outside = 0;
  for (std::uint32_t y = 0; y < f.height(); ++y)
    for (std::uint32_t x = 0; x < f.width(); ++x) {
      const auto hit = f.floor_hit(x + 0.5, y + 0.5);
      if (!hit || std::abs(hit->x) < 0.02) continue;
      const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
      const bool same = img[i] == core[i] && img[i + 1] == core[i + 1] && img[i + 2] == core[i + 2];
      if (hit->x < 0.0) {
        ++inside;
        inside_same += same ? 1 : 0;
      } else {
        ++outside;
        outside_changed += same ? 0 : 1;
      }
    }
  REQUIRE(inside > 50);
  REQUIRE(outside > 50);
  CHECK(inside_same == inside);
  CHECK(outside_changed == outside);
}

TEST_CASE("translucent-brdf parameters are range-checked and name themselves", "[translucent_brdf]") {
  translucent_brdf::TranslucentBrdfModule m;
  CHECK(m.set_parameter("translucent-brdf.samples", "0").error().message.find("translucent-brdf.samples") != std::string::npos);
  CHECK(!m.set_parameter("translucent-brdf.samples", "65").ok());
  CHECK(m.set_parameter("translucent-brdf.samples", "64").ok());
  CHECK(m.parameter_value("translucent-brdf.samples") == "64");
  CHECK(!m.set_parameter("translucent-brdf.lambda1", "-0.1").ok());
  CHECK(m.set_parameter("translucent-brdf.lambda_m", "0").ok());
  CHECK(m.settings().weights.lambda_m == 0.0);
  CHECK(m.set_parameter("translucent-brdf.debug_view", "single").ok());
  CHECK(m.settings().view == DebugView::single);
  CHECK(!m.set_parameter("translucent-brdf.debug_view", "nope").ok());
  CHECK(m.set_parameter("translucent-brdf.debug_view", "lcr").ok());
  CHECK(m.settings().view == DebugView::transmission);
  CHECK(m.set_parameter("translucent-brdf.debug_view", "thickness").ok());
  CHECK(m.parameter_value("translucent-brdf.debug_view") == "thickness");
  CHECK(m.set_parameter("translucent-brdf.lambda3", "0.25").ok());
  CHECK(m.settings().weights.lambda3 == 0.25);
  CHECK(m.parameter_value("translucent-brdf.lambda3") == "0.25");
  CHECK(m.set_parameter("translucent-brdf.lambda3", "5").error().message.find("translucent-brdf.lambda3") != std::string::npos);
  // Every parameter the panel lists reads back through parameter_value.
  for (const render::ParameterInfo& info : m.parameter_infos()) CHECK(!m.parameter_value(info.name).empty());
  CHECK(m.set_parameter("translucent-brdf.preset", "marble").ok());
  CHECK(m.parameter_value("translucent-brdf.preset") != "scene");
  CHECK(!m.set_parameter("translucent-brdf.preset", "plutonium").ok());
  CHECK(m.set_parameter("translucent-brdf.preset", "scene").ok());
  CHECK(m.settings().preset.empty());
  CHECK(!m.set_parameter("translucent-brdf.nope", "1").ok());
  translucent_brdf::TranslucentBrdfSettings bad;
  bad.naive_radius_px = 0;
  CHECK(m.set_settings(bad).error().message.find("naive_radius_px") != std::string::npos);
}

TEST_CASE("Under a uniform sun the kernel's Lss is lss_gather over the same samples", "[translucent_brdf]") {
  // The reference is brdf_sss_terms.hpp's double Eq. 9 (lss_gather, tau = 0) in the paper's unit
  // (1/mm, mm): per channel, sample k's path length s_k = single_scatter_path_length(x_o, to_eye,
  // x_k, to_sun, N, eta) with x_k the sample's point on the floor, sigma_tc = combined_extinction,
  // weight 1/N (0 for samples off the floor or the screen), L_BRDF the sun's Phong radiance at x_o
  // with the G-buffer's kd 204/255, ks half(0.02), n 30. Budget: the float kernel: 1e-3 relative.
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::overhead_sun);
  set_view(f, DebugView::single);
  const std::vector<float> lss = f.render();
  const scene::TranslucentMaterial medium = test::tbrdf_floor_medium();
  const double eta = medium.ior;
  const glm::dvec3 sun(2.0, 1.5, 1.0), n(0.0, 1.0, 0.0), to_sun(0.0, 1.0, 0.0);
  const double kd = 204.0 / 255.0, ks = rhi::half_to_float(rhi::float_to_half(0.02f)), shininess = 30.0;
  const int samples = BRUME_TBRDF_DEFAULT_SAMPLES;
  double worst = 0.0;
  int checked = 0;
  for (std::uint32_t y = 2; y < f.height(); y += 5)
    for (std::uint32_t x = 2; x < f.width(); x += 5) {
      const auto hit = f.floor_hit(x + 0.5, y + 0.5);
      if (!hit) continue;
      const glm::dvec3 to_eye = glm::normalize(test::TbrdfFrame::kEye - *hit);
      const glm::dvec3 r = -to_eye - 2.0 * glm::dot(n, -to_eye) * n;
      const glm::dvec3 wo = translucent_brdf::refract_inward(to_eye, n, eta);
      const glm::dvec3 wi = translucent_brdf::refract_inward(to_sun, n, eta);
      bool skip = false;
      double expect[3];
      for (int c = 0; c < 3 && !skip; ++c) {
        const auto k = translucent_brdf::dipole_coefficients(channel(c));
        const translucent_brdf::DipoleMaterial mm{medium.sigma_s_reduced_per_m[c] * 1e-3, medium.sigma_a_per_m[c] * 1e-3, eta};
        const auto med = translucent_brdf::single_scatter_medium(mm, 0.0);
        const double sigma_tc = translucent_brdf::combined_extinction(med, glm::dot(n, wo), glm::dot(n, wi));
        const double l_brdf = sun[c] * (kd * 1.0 + ks * std::pow(std::max(glm::dot(r, to_sun), 0.0), shininess));
        std::vector<translucent_brdf::SingleScatterSample> gather;
        for (int s = 0; s < samples; ++s) {
          const glm::dvec3 q = sample_point(*hit, sample_radius(k, s, samples), s);
          const Landing l = land(f, q);
          skip = skip || l.near_edge;
          const bool on = l.on_screen && f.floor_hit(l.texel_centre.x, l.texel_centre.y).has_value();
          const double path_mm =
              translucent_brdf::single_scatter_path_length(*hit * 1e3, to_eye, q * 1e3, to_sun, n, eta);
          gather.push_back({path_mm, sigma_tc, l_brdf, 1.0, on ? 1.0 / samples : 0.0});
        }
        expect[c] = translucent_brdf::lss_gather(med, gather, 0.0);
      }
      if (skip) continue;
      ++checked;
      const std::size_t i = (std::size_t{y} * f.width() + x) * 4;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, rel(lss[i + c], expect[c]));
    }
  REQUIRE(checked > 150);
  INFO("pixels " << checked << ", worst relative " << worst);
  CHECK(worst < 1e-3);
}

TEST_CASE("The lamp's shadow map reaches the irradiance: the card's shadow is dark, the floor beside it lit", "[translucent_brdf]") {
  // The card (12 cm, 12 cm under the lamp) shadows a 0.25 m square of the floor centred under the
  // lamp; the floor has no sky, so E_t is 0 there, and the unshadowed lamp's I cos / d^2 Ft / pi
  // beside it (float: 1e-4; measured 1.1e-6).
  jobs::JobSystem jobs({.worker_threads = 0});
  auto device = rhi::create_null_device({.jobs = &jobs});
  test::TbrdfFrame f(*device, jobs, test::TbrdfLight::shadowed_lamp);
  set_view(f, DebugView::irradiance);
  const std::vector<float> irr = f.render();
  const float eta = test::tbrdf_floor_medium().ior;
  // The value of the pixel under world point x, and that pixel's own floor point.
  auto pixel_of = [&](const glm::dvec3& x) {
    const auto s = f.project(x);
    REQUIRE(s);
    return glm::dvec2(std::floor(s->x), std::floor(s->y));
  };
  auto at = [&](const glm::dvec3& x, int c) {
    const glm::dvec2 p = pixel_of(x);
    const std::size_t i = (static_cast<std::size_t>(p.y) * f.width() + static_cast<std::size_t>(p.x)) * 4;
    return static_cast<double>(irr[i + static_cast<std::size_t>(c)]);
  };
  const glm::dvec3 under(0.15, 0.0, -0.9), lamp_pos(0.15, 0.25, -0.9), lamp(0.6, 0.5, 0.4);
  // Beside the shadow on the same (-Y) face of the cube, 27 texels from the shadow's edge: a point
  // near the 45-degree seam between faces reads 12% dark (the core's PCF at the seam, measured).
  const glm::dvec2 pb = pixel_of({0.34, 0.0, -0.9});
  const auto beside = f.floor_hit(pb.x + 0.5, pb.y + 0.5);
  REQUIRE(beside);
  const glm::dvec3 d = lamp_pos - *beside;
  const double d2 = glm::dot(d, d), cos_i = d.y / std::sqrt(d2);
  for (int c = 0; c < 3; ++c) {
    const double lit = lamp[c] / d2 * cos_i * translucent_brdf::fresnel_transmittance(eta, cos_i) / kPi;
    CHECK(at(under, c) == 0.0);
    CHECK(rel(at(*beside, c), lit) < 1e-4);
  }
}

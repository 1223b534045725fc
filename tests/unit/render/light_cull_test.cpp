// Light culling: the cull radii against their definitions, the medium bound against a brute-force
// integral, and the tile lists against an exhaustive per-pixel test over 256 point + 32 spot lights.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>
#include <vector>

#include "brume/math/hg_phase.hpp"
#include "brume/math/rng.hpp"
#include "brume/render/light_cull.hpp"
#include "brume/render/shadow_constants.h"
#include "brume/rhi/format.hpp"

using namespace brume;

namespace {

constexpr double kPi = std::numbers::pi;

// A camera, a depth image ray-cast from a floor and spheres (sky above the horizon), and the
// cull kernel's bindings over them: the whole input of `scene-light-cull` without a device.
struct CullFixture {
  std::uint32_t width, height;
  render::CameraView camera;
  std::vector<float> depth;
  render::LightBufferData lights;
  render::LightCullBlock block{};
  std::vector<std::byte> light_bytes, grid_bytes;

  CullFixture(std::uint32_t w, std::uint32_t h, bool medium, std::uint64_t seed) : width(w), height(h) {
    camera.width = w;
    camera.height = h;
    camera.near_m = 0.1f;
    camera.far_m = 200.0f;
    camera.position_m = glm::vec3(0.0f, 2.0f, 8.0f);
    camera.view = glm::lookAt(camera.position_m, glm::vec3(0.0f, 0.5f, -10.0f), glm::vec3(0, 1, 0));
    camera.proj = glm::perspective(1.0f, static_cast<float>(w) / static_cast<float>(h), camera.near_m, camera.far_m);
    camera.view_proj = camera.proj * camera.view;
    camera.inv_view_proj = glm::inverse(camera.view_proj);
    cast_depth();
    build_lights(medium, seed);
    block = render::light_cull_block(camera, static_cast<std::uint32_t>(lights.local_lights()), medium);
    light_bytes.resize(render::light_buffer_bytes(lights.records.size()));
    std::memcpy(light_bytes.data(), &lights.header, sizeof(lights.header));
    std::memcpy(light_bytes.data() + 16, lights.records.data(), lights.records.size() * sizeof(render::LightRecord));
  }

  void cast_depth() {
    const glm::vec4 spheres[] = {{-2.0f, 1.0f, -4.0f, 1.0f}, {3.0f, 1.5f, -9.0f, 1.5f}, {0.0f, 0.6f, 2.0f, 0.6f}};
    depth.assign(std::size_t{width} * height, 1.0f);
    for (std::uint32_t y = 0; y < height; ++y)
      for (std::uint32_t x = 0; x < width; ++x) {
        const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(width);
        const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(height);
        const glm::vec4 far4 = camera.inv_view_proj * glm::vec4(u * 2 - 1, v * 2 - 1, 1, 1);
        const glm::vec3 o = camera.position_m, d = glm::normalize(glm::vec3(far4) / far4.w - o);
        float t = d.y < 0.0f ? -o.y / d.y : 1e30f;
        for (const glm::vec4& s : spheres) {
          const glm::vec3 oc = o - glm::vec3(s);
          const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.w * s.w, disc = b * b - c;
          if (disc > 0.0f && -b - std::sqrt(disc) > 0.0f) t = std::min(t, -b - std::sqrt(disc));
        }
        if (t > 150.0f) continue;
        const glm::vec4 clip = camera.view_proj * glm::vec4(o + t * d, 1.0f);
        depth[std::size_t{y} * width + x] = 0.5f * (clip.z / clip.w) + 0.5f;
      }
  }

  void build_lights(bool medium, std::uint64_t seed) {
    math::Rng rng(seed);
    render::FrameView view;
    view.camera = camera;
    const auto u = [&](float lo, float hi) { return lo + (hi - lo) * static_cast<float>(rng.uniform()); };
    for (int i = 0; i < 256; ++i) {
      view.point_lights.position_m.emplace_back(u(-12, 12), u(-1, 5), u(-25, 9));
      view.point_lights.intensity_w_per_sr.emplace_back(u(0, 0.5f), u(0, 0.5f), u(0, 0.5f));
      view.point_lights.range_m.push_back(i % 3 == 0 ? u(0.5f, 4.0f) : 0.0f);
      view.point_lights.shadow.push_back({});
    }
    for (int i = 0; i < 32; ++i) {
      view.spot_lights.position_m.emplace_back(u(-12, 12), u(0, 5), u(-25, 9));
      view.spot_lights.direction.push_back(glm::normalize(glm::vec3(u(-1, 1), -1.0f, u(-1, 1))));
      view.spot_lights.intensity_w_per_sr.emplace_back(u(0, 2), u(0, 2), u(0, 2));
      view.spot_lights.range_m.push_back(i % 2 == 0 ? u(1.0f, 6.0f) : 0.0f);
      view.spot_lights.cos_inner.push_back(0.9f);
      view.spot_lights.cos_outer.push_back(0.7f);
      view.spot_lights.shadow.push_back({});
    }
    render::LightRecordsDesc d;
    d.cutoffs.irradiance_cutoff_w_per_m2 = 0.02f;
    d.cutoffs.radiance_cutoff_w_per_m2_sr = 0.002f;
    d.eye_m = camera.position_m;
    d.medium_glow = medium;
    d.medium.extinction_per_m = glm::vec3(0.05f);
    d.medium.albedo = glm::vec3(0.9f);
    d.medium.g = 0.5f;
    lights = render::build_light_records(view, d);
  }

  // Runs the CPU kernel over the dispatch in chunks of `chunk` invocations (the null device's
  // split across workers), into a fresh grid buffer.
  void cull(std::uint32_t chunk) {
    grid_bytes.assign(render::light_grid_bytes(block.grid.x, block.grid.y, block.grid.w), std::byte{0xAB});
    rhi::KernelBindings b;
    b.storage_buffers[BRUME_SSBO_LIGHTS] = light_bytes;
    b.storage_buffers[BRUME_SSBO_LIGHT_GRID] = grid_bytes;
    b.uniform_buffers[BRUME_UBO_PASS] = std::as_bytes(std::span(&block, 1));
    b.textures[BRUME_TEX_GBUFFER_DEPTH] = {rhi::Format::depth32f, width, height, 1,
                                           std::as_writable_bytes(std::span(depth))};
    rhi::KernelGrid g;
    g.group_count = {block.grid.x, block.grid.y, 1};
    g.local_size = {16, 16, 1};
    g.global_size = {block.grid.x * 16, block.grid.y * 16, 1};
    g.invocation_count = g.global_size.x * g.global_size.y;
    const rhi::CpuKernel k = render::light_cull_kernel();
    for (std::uint32_t i = 0; i < g.invocation_count; i += chunk) k({b, g}, i, std::min(i + chunk, g.invocation_count));
  }

  [[nodiscard]] std::vector<std::uint32_t> list(std::uint32_t tile) const {
    rhi::KernelBindings b;
    b.storage_buffers[BRUME_SSBO_LIGHT_GRID] = std::span(const_cast<std::byte*>(grid_bytes.data()), grid_bytes.size());
    const render::LightGridView grid(b);
    std::vector<std::uint32_t> out;
    for (std::uint32_t k = 0; k < grid.count(tile); ++k) out.push_back(static_cast<std::uint32_t>(grid.light(tile, k)));
    return out;
  }

  // The world point of pixel (x, y), as the lighting pass reconstructs it (double here).
  [[nodiscard]] glm::dvec3 world(std::uint32_t x, std::uint32_t y, double window_depth) const {
    const glm::dvec4 ndc((x + 0.5) / width * 2 - 1, (y + 0.5) / height * 2 - 1, window_depth * 2 - 1, 1);
    const glm::dvec4 w = glm::dmat4(camera.inv_view_proj) * ndc;
    return glm::dvec3(w) / w.w;
  }
};

double segment_distance(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  const glm::dvec3 ab = b - a;
  const double t = std::clamp(glm::dot(c - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(a + t * ab - c);
}

// Every light whose cull sphere holds a pixel's surface point (clear air) or meets the pixel's view
// segment (medium) must be in that pixel's tile list: the exhaustive test the tiles stand in for.
void check_no_light_missed(CullFixture& f, bool medium) {
  f.cull(1u << 30);
  const std::size_t local = f.lights.local_lights();
  std::size_t needed = 0, listed = 0, pixels = 0;
  std::vector<std::vector<std::uint32_t>> lists(std::size_t{f.block.grid.x} * f.block.grid.y);
  for (std::size_t t = 0; t < lists.size(); ++t) {
    lists[t] = f.list(static_cast<std::uint32_t>(t));
    REQUIRE(std::is_sorted(lists[t].begin(), lists[t].end()));
    listed += lists[t].size();
  }
  for (std::uint32_t y = 0; y < f.height; ++y)
    for (std::uint32_t x = 0; x < f.width; ++x) {
      const float z = f.depth[std::size_t{y} * f.width + x];
      if (z >= 1.0f && !medium) continue;
      ++pixels;
      const std::uint32_t tile = (y / 16) * f.block.grid.x + x / 16;
      // The sky's view segment ends at the far plane.
      const glm::dvec3 p = f.world(x, y, z >= 1.0f ? 1.0 : z);
      const glm::dvec3 eye(f.camera.position_m);
      for (std::size_t i = 0; i < local; ++i) {
        const render::LightRecord& l = f.lights.records[i];
        const glm::dvec3 c(l.position_range);
        const double dist = medium ? segment_distance(eye, p, c) : glm::length(p - c);
        if (dist >= l.cone_cull.w) continue;
        ++needed;
        const bool in = std::binary_search(lists[tile].begin(), lists[tile].end(), static_cast<std::uint32_t>(i));
        if (!in) FAIL_CHECK("pixel (" << x << ", " << y << ") needs light " << i << " at " << dist << " m < radius "
                                      << l.cone_cull.w << " but tile " << tile << " does not list it");
      }
    }
  INFO("needed pairs " << needed);
  REQUIRE(needed > 1000);  // the frame exercises the test: many lights reach many pixels
  WARN((medium ? "medium" : "clear air") << ": " << f.width << "x" << f.height << ", " << local
                                         << " local lights, mean list " << double(listed) / double(lists.size())
                                         << " per tile, " << pixels << " pixels tested");
}

}  // namespace

TEST_CASE("surface cull radius: I / r^2 equals the irradiance cutoff, and range_m bounds it", "[null]") {
  for (const float cutoff : {1e-6f, 1e-3f, 0.5f}) {
    for (const glm::vec3 I : {glm::vec3(1.0f), glm::vec3(0.1f, 3.0f, 0.2f), glm::vec3(1e-4f, 0.0f, 0.0f)}) {
      const float r = render::surface_cull_radius_m(I, 0.0f, cutoff);
      const float imax = std::max(I.x, std::max(I.y, I.z));
      CHECK(imax / (r * r) == Approx(cutoff).epsilon(1e-5));
      CHECK(render::surface_cull_radius_m(I, 0.5f * r, cutoff) == 0.5f * r);
      CHECK(render::surface_cull_radius_m(I, 2.0f * r, cutoff) == r);
    }
  }
  CHECK(render::surface_cull_radius_m(glm::vec3(0.0f), 0.0f, 1e-3f) == 0.0f);  // a dark light reaches nothing
}

TEST_CASE("LightCullDesc: zero, negative, NaN and infinite cutoffs are rejected by field name", "[null]") {
  CHECK(render::validate(render::LightCullDesc{}).ok());
  for (const float bad : {0.0f, -1.0f, std::nanf(""), INFINITY}) {
    const Status a = render::validate(render::LightCullDesc{bad, 1e-3f});
    REQUIRE_FALSE(a.ok());
    CHECK_THAT(a.error().message, Catch::Contains("irradiance_cutoff_w_per_m2"));
    const Status b = render::validate(render::LightCullDesc{1e-3f, bad});
    REQUIRE_FALSE(b.ok());
    CHECK_THAT(b.error().message, Catch::Contains("radiance_cutoff_w_per_m2_sr"));
  }
}

TEST_CASE("p_max = (1 + |g|) / (4 pi (1 - |g|)^2) bounds Henyey-Greenstein and every truncated Legendre series of it",
          "[null]") {
  for (double g = -0.95; g <= 0.951; g += 0.05) {
    const double p_max = (1 + std::abs(g)) / (4 * kPi * (1 - std::abs(g)) * (1 - std::abs(g)));
    double worst = 0.0;
    for (int i = 0; i <= 400; ++i) {
      const double c = -1.0 + i / 200.0;
      worst = std::max(worst, math::hg_phase(g, c));
      for (int n = 0; n <= 15; ++n) worst = std::max(worst, math::hg_legendre_phase(g, n, c));
    }
    INFO("g " << g);
    CHECK(worst <= p_max * (1 + 1e-12));
    CHECK(math::hg_phase(g, g >= 0 ? 1.0 : -1.0) == Approx(p_max).epsilon(1e-12));  // attained: the bound is tight
  }
}

TEST_CASE("medium cull radius: the in-scatter of a ray passing at h >= h_cut, integrated by brute force, stays below the cutoff",
          "[null]") {
  // Single scattering from a point light along a ray segment, int sigma_s p(theta) I e^(-kt (s + r)) / r^2 ds,
  // by composite Simpson over 20,000 steps (the integrand is smooth: the ray misses the light by h > 0).
  math::Rng rng(7);
  double worst_ratio = 0.0;
  int cases = 0;
  for (const float g : {-0.9f, -0.3f, 0.0f, 0.5f, 0.9f})
    for (const float kt : {0.0f, 0.01f, 0.1f, 1.0f})
      for (int k = 0; k < 6; ++k) {
        scene::ParticipatingMedium m;
        m.extinction_per_m = glm::vec3(kt, 0.5f * kt, 2.0f * kt);
        m.albedo = glm::vec3(static_cast<float>(rng.uniform()), 1.0f, 0.3f);
        m.g = g;
        const glm::dvec3 eye(0.0), light(rng.uniform() * 20 - 10, rng.uniform() * 10, -rng.uniform() * 30 - 1);
        const glm::vec3 I(1.0f, 0.4f, 2.5f);
        const double D = glm::length(light - eye);
        const float cutoff = 1e-3f;
        const double h_cut = render::medium_cull_radius_m(I, static_cast<float>(D), m, cutoff);
        if (!(h_cut > 0.0)) continue;
        // The ray from the eye whose closest approach to the light is exactly h_cut (it exists when
        // h_cut < D): at angle asin(h_cut / D) to the eye-light line, from the eye to 4 h_cut past
        // the closest point.
        if (!(h_cut < D)) continue;
        const glm::dvec3 to_light = glm::normalize(light - eye);
        const glm::dvec3 side = glm::normalize(glm::cross(to_light, glm::dvec3(0.3, 1.0, 0.2)));
        const double alpha = std::asin(h_cut / D);
        const glm::dvec3 dir = std::cos(alpha) * to_light + std::sin(alpha) * side;
        const double len = D * std::cos(alpha) + 4 * h_cut;
        for (int c = 0; c < 3; ++c) {
          const double sig_s = double(m.albedo[c]) * m.extinction_per_m[c], ktc = m.extinction_per_m[c];
          const int n = 20000;
          double sum = 0.0;
          for (int i = 0; i <= n; ++i) {
            const double s = len * i / n;
            const glm::dvec3 x = eye + dir * s;
            const double r = glm::length(light - x);
            const double cos_theta = glm::dot(dir, (x - light) / r);  // scattering angle: light -> x -> eye direction
            const double f = sig_s * math::hg_phase(g, cos_theta) * I[c] * std::exp(-ktc * (s + r)) / (r * r);
            sum += f * (i == 0 || i == n ? 1 : (i % 2 == 1 ? 4 : 2));
          }
          const double L = sum * len / (3.0 * n);
          worst_ratio = std::max(worst_ratio, L / cutoff);
          INFO("g " << g << " kt " << m.extinction_per_m[c] << " D " << D << " h_cut " << h_cut << " L " << L);
          CHECK(L <= cutoff * (1 + 1e-6));
          ++cases;
        }
      }
  REQUIRE(cases > 100);
  WARN("in-scatter at h = h_cut over the cutoff, worst " << worst_ratio << " (1 would be a tight bound)");
}

TEST_CASE("tile lists at 320x180 hold every light an exhaustive per-pixel test needs (clear air)", "[null]") {
  CullFixture f(320, 180, false, 11);
  check_no_light_missed(f, false);
}

TEST_CASE("tile lists at 320x180 hold every light whose sphere meets a pixel's view segment (medium)", "[null]") {
  CullFixture f(320, 180, true, 12);
  check_no_light_missed(f, true);
}

TEST_CASE("tile lists of a partial last row and column (200x90: 13 x 6 tiles) hold every needed light", "[null]") {
  CullFixture f(200, 90, false, 13);
  REQUIRE(f.block.grid.x == 13);
  REQUIRE(f.block.grid.y == 6);
  check_no_light_missed(f, false);
}

TEST_CASE("the cull kernel's grid is bit-identical however the dispatch is split across workers", "[null]") {
  CullFixture f(320, 180, true, 14);
  f.cull(1u << 30);
  const std::vector<std::byte> whole = f.grid_bytes;
  for (const std::uint32_t chunk : {1u, 7u, 256u, 4096u}) {
    f.cull(chunk);
    INFO("chunk " << chunk);
    CHECK(f.grid_bytes == whole);
  }
}

TEST_CASE("a clear-air tile that shows only sky lists no light; in a medium the same tile lists the lights along its rays",
          "[null]") {
  CullFixture clear(320, 180, false, 15), fog(320, 180, true, 15);
  clear.cull(1u << 30);
  fog.cull(1u << 30);
  // The top row of tiles looks above the horizon and the spheres.
  const std::uint32_t top = (clear.block.grid.y - 1) * clear.block.grid.x;
  bool all_sky = true;
  for (std::uint32_t y = (clear.block.grid.y - 1) * 16; y < clear.height; ++y)
    for (std::uint32_t x = 0; x < 16; ++x) all_sky = all_sky && clear.depth[std::size_t{y} * clear.width + x] >= 1.0f;
  REQUIRE(all_sky);
  CHECK(clear.list(top).empty());
  CHECK_FALSE(fog.list(top).empty());
}

TEST_CASE("in a medium the lights a tile leaves out add at most radiance_cutoff each to any of its view rays",
          "[null][slow]") {
  // The frame-level cost of the medium cutoff: per sampled pixel, the single-scattered radiance of
  // every light left out of the pixel's tile, integrated along the pixel's view segment (Simpson,
  // 500 steps: the lights left out pass h >= h_cut metres from the ray, a smooth integrand), must each stay under radiance_cutoff, and their sum is the error the tiles cost
  // against the uncut sum. The medium is the fixture's: kt 0.05/m, albedo 0.9, HG g = 0.5.
  CullFixture f(160, 90, true, 31);
  f.cull(1u << 30);
  const double cutoff = 0.002, kt = 0.05, sigma_s = 0.9 * 0.05, g = 0.5;
  const glm::dvec3 eye(f.camera.position_m);
  const auto in_scatter = [&](const render::LightRecord& l, glm::dvec3 p, int ch) {
    const glm::dvec3 c(l.position_range);
    const double len = glm::length(p - eye);
    const glm::dvec3 dir = (p - eye) / len;
    const int n = 500;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double s = len * i / n;
      const glm::dvec3 x = eye + dir * s;
      const double r = glm::length(c - x);
      const double fval = sigma_s * math::hg_phase(g, glm::dot(dir, (x - c) / r)) * l.intensity_shadow[ch] *
                          std::exp(-kt * (s + r)) / (r * r);
      sum += fval * (i == 0 || i == n ? 1 : (i % 2 == 1 ? 4 : 2));
    }
    return sum * len / (3.0 * n);
  };
  double worst_single = 0.0, worst_abs = 0.0, worst_rel = 0.0;
  std::size_t left_out = 0;
  for (std::uint32_t y = 2; y < f.height; y += 8)
    for (std::uint32_t x = 3; x < f.width; x += 8) {
      const float z = f.depth[std::size_t{y} * f.width + x];
      const glm::dvec3 p = f.world(x, y, z >= 1.0f ? 1.0 : z);
      const std::vector<std::uint32_t> list = f.list((y / 16) * f.block.grid.x + x / 16);
      for (int ch = 0; ch < 3; ++ch) {
        double err = 0.0, total = 0.0;
        for (std::size_t i = 0; i < f.lights.local_lights(); ++i) {
          const double v = in_scatter(f.lights.records[i], p, ch);
          total += v;
          if (std::binary_search(list.begin(), list.end(), static_cast<std::uint32_t>(i))) continue;
          ++left_out;
          worst_single = std::max(worst_single, v);
          CHECK(v <= cutoff * (1 + 1e-3));
          err += v;
        }
        worst_abs = std::max(worst_abs, err);
        if (total > 0) worst_rel = std::max(worst_rel, err / total);
      }
    }
  REQUIRE(left_out > 1000);  // the tiles do leave lights out
  WARN("medium cutoff " << cutoff << " W/(m^2 sr), 288 lights: worst single light left out " << worst_single
                        << ", max abs error " << worst_abs << ", max relative " << worst_rel);
}

TEST_CASE("light records: points, spots, directionals in FrameView order; shadow index k on the light owning map k", "[null]") {
  render::FrameView v;
  for (int i = 0; i < 3; ++i) {
    v.point_lights.position_m.emplace_back(static_cast<float>(i), 0, 0);
    v.point_lights.intensity_w_per_sr.emplace_back(1.0f);
    v.point_lights.range_m.push_back(0.0f);
    v.point_lights.shadow.push_back({true, 512});
  }
  for (int i = 0; i < 2; ++i) {
    v.spot_lights.position_m.emplace_back(0, static_cast<float>(i), 0);
    v.spot_lights.direction.emplace_back(0, -1, 0);
    v.spot_lights.intensity_w_per_sr.emplace_back(2.0f);
    v.spot_lights.range_m.push_back(5.0f);
    v.spot_lights.cos_inner.push_back(0.9f);
    v.spot_lights.cos_outer.push_back(0.8f);
    v.spot_lights.shadow.push_back({true, 512});
  }
  v.directional_lights.direction.emplace_back(0, -1, 0);
  v.directional_lights.irradiance_w_per_m2.emplace_back(100.0f);
  v.directional_lights.angular_radius_rad.push_back(0.01f);
  v.directional_lights.shadow.push_back({true, 2048});
  // Maps for spot 1, point 0 and the sun, in that order (points 1 and 2 and spot 0 got none).
  const glm::ivec2 owners[] = {{BRUME_SHADOW_SPOT, 1}, {BRUME_SHADOW_POINT, 0}, {BRUME_SHADOW_DIRECTIONAL, 0}};
  render::LightRecordsDesc d;
  d.shadow_owners = owners;
  const render::LightBufferData b = render::build_light_records(v, d);
  CHECK(b.header.counts == glm::ivec4(6, 3, 2, 1));
  REQUIRE(b.records.size() == 6);
  const float expected_shadow[6] = {1, -1, -1, -1, 0, 2};
  const float expected_type[6] = {BRUME_LIGHT_POINT, BRUME_LIGHT_POINT, BRUME_LIGHT_POINT, BRUME_LIGHT_SPOT,
                                  BRUME_LIGHT_SPOT, BRUME_LIGHT_DIRECTIONAL};
  for (std::size_t i = 0; i < 6; ++i) {
    INFO("record " << i);
    CHECK(b.records[i].intensity_shadow.a == expected_shadow[i]);
    CHECK(b.records[i].direction_type.w == expected_type[i]);
  }
  CHECK(b.records[1].position_range == glm::vec4(1, 0, 0, 0));
  CHECK(b.records[4].position_range == glm::vec4(0, 1, 0, 5));
  CHECK(b.records[4].cone_cull.x == 0.8f);  // cos_outer
  CHECK(b.records[4].cone_cull.y == 0.9f);  // cos_inner
  CHECK(b.records[5].intensity_shadow == glm::vec4(100, 100, 100, 2));
  CHECK(b.records[5].cone_cull.z == 0.01f);
  // Without maps every light is unshadowed.
  for (const render::LightRecord& r : render::build_light_records(v, {}).records) CHECK(r.intensity_shadow.a == -1.0f);
}

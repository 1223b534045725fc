// Depth and interpolation facts of the null rasteriser: opaque order independence, compare ops, clamp, perspective-correct varyings, near-plane clipping.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "raster_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::uint32_t kW = 80, kH = 60;

RasterVertex at(double x, double y, double z, std::array<float, 4> c) { return {clip_of_window(x, y, z, kW, kH), c}; }

// A triangle covering the whole viewport of any size at window depth z.
std::vector<RasterVertex> screen_triangle(double z, std::array<float, 4> c) {
  const auto v = [&](float x, float y) { return RasterVertex{{x, y, static_cast<float>(2 * z - 1), 1}, c}; };
  return {v(-1, -1), v(3, -1), v(-1, 3)};
}

// Random constant-depth triangles, each with its own colour id in red.
std::vector<std::array<RasterVertex, 3>> random_layers(std::uint32_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> px(-10, kW + 10), py(-10, kH + 10), pz(0.05, 0.95);
  std::vector<std::array<RasterVertex, 3>> tris;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double z = pz(rng);
    const std::array<float, 4> c{static_cast<float>(i + 1), static_cast<float>(z), 0, 1};
    tris.push_back({at(px(rng), py(rng), z, c), at(px(rng), py(rng), z, c), at(px(rng), py(rng), z, c)});
  }
  return tris;
}

std::vector<RasterVertex> flatten(const std::vector<std::array<RasterVertex, 3>>& tris, const std::vector<std::size_t>& order) {
  std::vector<RasterVertex> v;
  for (std::size_t i : order) v.insert(v.end(), tris[i].begin(), tris[i].end());
  return v;
}

}  // namespace

TEST_CASE("opaque geometry with a depth test gives the same image in any draw order", "[null][raster]") {
  // With depth `less` every pixel keeps the nearest surface, whatever the submission order; the
  // image equals a brute-force "nearest covering triangle" (ties between equal depths cannot
  // occur: depths are distinct random values).
  const auto tris = random_layers(24, 7);
  std::vector<std::size_t> order(tris.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<float> first;
  std::mt19937 rng(99);
  for (int pass = 0; pass < 4; ++pass) {
    RasterRig rig(kW, kH, {Format::rgba32f}, Format::depth32f);
    GraphicsPipelineDesc g;
    g.depth = {.test = true, .write = true, .compare = CompareOp::less};
    rig.draw(rig.pipeline(g), flatten(tris, order));
    const auto img = rig.read_rgba32f();
    if (pass == 0)
      first = img;
    else
      CHECK(img == first);
    if (pass == 1) std::reverse(order.begin(), order.end());
    else std::shuffle(order.begin(), order.end(), rng);
  }
  // Brute force: the red channel (triangle id) of the nearest triangle whose interior holds the centre.
  std::size_t checked = 0, mismatched = 0;
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) {
      double best_z = 2;
      float best_id = 0;
      bool near_edge = false;
      for (const auto& t : tris) {
        std::array<double, 6> p{};
        for (int k = 0; k < 3; ++k) {
          p[2 * k] = (t[k].position[0] + 1.0) * 0.5 * kW;
          p[2 * k + 1] = (t[k].position[1] + 1.0) * 0.5 * kH;
        }
        const double a2 = (p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1]);
        double md = 1e30;
        for (int e = 0; e < 3; ++e) {
          const double ax = p[2 * e], ay = p[2 * e + 1], bx = p[(2 * e + 2) % 6], by = p[(2 * e + 3) % 6];
          const double d = ((bx - ax) * (y + 0.5 - ay) - (by - ay) * (x + 0.5 - ax)) / std::hypot(bx - ax, by - ay);
          md = std::min(md, a2 > 0 ? d : -d);
        }
        if (std::abs(md) < 1.0 / 128) near_edge = true;
        if (md > 0 && t[0].color[1] < best_z) {
          best_z = t[0].color[1];
          best_id = t[0].color[0];
        }
      }
      if (near_edge) continue;
      ++checked;
      mismatched += first[(std::size_t{y} * kW + x) * 4] != best_id;
    }
  CHECK(checked > kW * kH * 9 / 10);
  CHECK(mismatched == 0);
}

TEST_CASE("every depth compare op and depth write off", "[null][raster]") {
  // Background depth 0.5 everywhere; a full-screen quad at depth z draws where `z op 0.5` holds.
  struct Case {
    CompareOp op;
    float z;
    bool drawn;
  };
  const Case cases[] = {{CompareOp::less, 0.25f, true},          {CompareOp::less, 0.5f, false},
                        {CompareOp::less_equal, 0.5f, true},     {CompareOp::less_equal, 0.75f, false},
                        {CompareOp::greater, 0.75f, true},       {CompareOp::greater, 0.5f, false},
                        {CompareOp::greater_equal, 0.5f, true},  {CompareOp::greater_equal, 0.25f, false},
                        {CompareOp::equal, 0.5f, true},          {CompareOp::equal, 0.25f, false},
                        {CompareOp::not_equal, 0.25f, true},     {CompareOp::not_equal, 0.5f, false},
                        {CompareOp::always, 0.9f, true},         {CompareOp::never, 0.1f, false}};
  for (const Case& c : cases) {
    for (const bool write : {true, false}) {
      RasterRig rig(8, 8, {Format::rgba32f}, Format::depth32f);
      GraphicsPipelineDesc g;
      g.depth = {.test = true, .write = write, .compare = c.op};
      const std::array<float, 4> red{1, 0, 0, 1};
      const double z = c.z;
      rig.draw(rig.pipeline(g), screen_triangle(z, red), {}, {0, 0, 0, 0}, 0.5f);
      const auto img = rig.read_rgba32f();
      const auto depth = rig.read_depth();
      INFO("op " << static_cast<int>(c.op) << " z " << c.z << " write " << write);
      for (std::size_t i = 0; i < 64; ++i) {
        CHECK(img[4 * i] == (c.drawn ? 1.0f : 0.0f));
        CHECK(depth[i] == (c.drawn && write ? c.z : 0.5f));
      }
    }
  }
}

TEST_CASE("depth test off: later triangles win and depth is not written", "[null][raster]") {
  RasterRig rig(8, 8, {Format::rgba32f}, Format::depth32f);
  GraphicsPipelineDesc g;
  g.depth = {.test = false, .write = true};
  const std::array<float, 4> a{1, 0, 0, 1}, b{2, 0, 0, 1};
  auto v = screen_triangle(0.2, a);
  const auto later = screen_triangle(0.9, b);
  v.insert(v.end(), later.begin(), later.end());
  rig.draw(rig.pipeline(g), v);
  const auto img = rig.read_rgba32f();
  const auto depth = rig.read_depth();
  for (std::size_t i = 0; i < 64; ++i) {
    CHECK(img[4 * i] == 2.0f);
    CHECK(depth[i] == 1.0f);  // GL updates depth only while the test is enabled
  }
}

TEST_CASE("depth24 stores window depth in 24-bit fixed point", "[null][raster]") {
  RasterRig rig(4, 4, {Format::rgba32f}, Format::depth24);
  GraphicsPipelineDesc g;
  g.depth = {.test = true, .write = true, .compare = CompareOp::always};
  const double z = 0.3;
  const std::array<float, 4> c{1, 0, 0, 1};
  rig.draw(rig.pipeline(g), screen_triangle(z, c));
  const auto depth = rig.read_depth();
  // The vertices carry z as float clip coordinates: window z = float(2z - 1) / 2 + 0.5.
  const float zw = static_cast<float>(2.0 * z - 1.0) * 0.5f + 0.5f;
  const double expected = std::nearbyint(static_cast<double>(zw) * 16777215.0) / 16777215.0;
  CHECK(depth[0] == static_cast<float>(expected));
  CHECK(depth[0] != zw);  // 0.3 is not a multiple of 2^-24 - 1
}

TEST_CASE("perspective-correct varyings and window depth on a tilted plane match the analytic values", "[null][raster]") {
  // A plane y = -1 (camera at the origin looking down -z, fovy 90 deg, aspect kW/kH) spans
  // z in [-1.5 near .. -40]; its varyings are world x and z. At each pixel the analytic value is
  // the ray-plane intersection in double precision. Screen-linear interpolation would be off by
  // far more than the tolerance here (computed below, so the tolerance is known to separate them).
  const double n = 0.5, f = 50.0, aspect = static_cast<double>(kW) / kH;
  const auto project = [&](double x, double y, double z) {
    // GL perspective: x_c = x / aspect, y_c = y, z_c = (f + n)/(n - f) z + 2 f n/(n - f), w_c = -z.
    return std::array<float, 4>{static_cast<float>(x / aspect), static_cast<float>(y),
                                static_cast<float>((f + n) / (n - f) * z + 2 * f * n / (n - f)), static_cast<float>(-z)};
  };
  const double zs[2] = {-1.5, -40.0};
  const double xs[2] = {-60.0, 60.0};
  std::vector<RasterVertex> v;
  const auto vert = [&](int i, int k) {
    return RasterVertex{project(xs[i], -1.0, zs[k]), {static_cast<float>(xs[i]), static_cast<float>(zs[k]), 0, 0}};
  };
  v = {vert(0, 0), vert(1, 0), vert(1, 1), vert(0, 0), vert(1, 1), vert(0, 1)};
  RasterRig rig(kW, kH, {Format::rgba32f}, Format::depth32f,
                nullptr, [](const KernelBindings&, const FragmentInput& in, FragmentOutput& out) {
                  out.colors[0] = {in.varyings[0][0], in.varyings[0][1], in.z, in.x + 1000.0f * in.y};
                });
  GraphicsPipelineDesc g;
  g.depth = {.test = true, .write = true, .compare = CompareOp::less};
  rig.draw(rig.pipeline(g), v);
  const auto img = rig.read_rgba32f();
  std::size_t covered = 0;
  double max_err_x = 0, max_err_z = 0, max_err_depth = 0, max_linear_err = 0;
  for (std::uint32_t y = 0; y < kH; ++y)
    for (std::uint32_t x = 0; x < kW; ++x) {
      const double ndc_x = (x + 0.5) / kW * 2 - 1, ndc_y = (y + 0.5) / kH * 2 - 1;
      // View ray direction (ndc_x * aspect, ndc_y, -1); hits y = -1 at t = -1 / ndc_y.
      if (ndc_y >= 0) continue;
      const double t = -1.0 / ndc_y;
      const double wx = ndc_x * aspect * t, wz = -t;
      if (wz > zs[0] - 1e-3 || wz < zs[1] + 1e-3 || std::abs(wx) > 59.0) continue;  // near the plane's border
      const float* p = &img[(std::size_t{y} * kW + x) * 4];
      ++covered;
      CHECK(p[3] == static_cast<float>(x + 0.5 + 1000.0 * (y + 0.5)));  // gl_FragCoord.xy at the centre
      const double depth = ((f + n) / (n - f) * wz + 2 * f * n / (n - f)) / (-wz) * 0.5 + 0.5;
      max_err_x = std::max(max_err_x, std::abs(p[0] - wx) / (1 + std::abs(wx)));
      max_err_z = std::max(max_err_z, std::abs(p[1] - wz) / (1 + std::abs(wz)));
      max_err_depth = std::max(max_err_depth, std::abs(p[2] - depth));
      // What screen-linear interpolation between the near and far edges would give.
      const double s_near = (-1.0 / (-zs[0])), s_far = (-1.0 / (-zs[1]));
      const double a = (ndc_y - s_near) / (s_far - s_near);
      max_linear_err = std::max(max_linear_err, std::abs((zs[0] + a * (zs[1] - zs[0])) - wz) / (1 + std::abs(wz)));
    }
  CHECK(covered > kW * kH / 4);
  CHECK(max_err_x < 2e-4);
  CHECK(max_err_z < 2e-4);
  CHECK(max_err_depth < 1e-5);
  CHECK(max_linear_err > 0.1);
}

TEST_CASE("near-plane clipping: a plane through the camera is cut at the near plane, not dropped or inverted", "[null][raster]") {
  // The ground y = -1 from z = +10 (behind the camera) to z = -20: the part behind the near plane
  // must vanish; every pixel below the horizon whose ray hits the plane within z in [-20, -n] is
  // covered with the right varying. Without clipping, vertices with w < 0 would flip the triangle.
  const double n = 0.5, f = 50.0, aspect = static_cast<double>(kW) / kH;
  const auto project = [&](double x, double y, double z) {
    return std::array<float, 4>{static_cast<float>(x / aspect), static_cast<float>(y),
                                static_cast<float>((f + n) / (n - f) * z + 2 * f * n / (n - f)), static_cast<float>(-z)};
  };
  const auto vert = [&](double x, double z) {
    return RasterVertex{project(x, -1.0, z), {static_cast<float>(x), static_cast<float>(z), 1, 0}};
  };
  for (const bool clamp : {false, true}) {
    RasterRig rig(kW, kH, {Format::rgba32f}, Format::depth32f);
    GraphicsPipelineDesc g;
    g.depth = {.test = true, .write = true, .compare = CompareOp::less, .clamp = clamp};
    rig.draw(rig.pipeline(g), {vert(-30, 10), vert(30, 10), vert(30, -20), vert(-30, 10), vert(30, -20), vert(-30, -20)});
    const auto img = rig.read_rgba32f();
    std::size_t checked = 0, wrong_cover = 0;
    double max_err = 0;
    for (std::uint32_t y = 0; y < kH; ++y)
      for (std::uint32_t x = 0; x < kW; ++x) {
        const double ndc_x = (x + 0.5) / kW * 2 - 1, ndc_y = (y + 0.5) / kH * 2 - 1;
        const float* p = &img[(std::size_t{y} * kW + x) * 4];
        bool expect = false;
        double wz = 0;
        if (ndc_y < 0) {
          const double t = -1.0 / ndc_y;
          const double wx = ndc_x * aspect * t;
          wz = -t;
          if (std::abs(wx) > 29.5 || wz < -19.9) continue;  // border pixels
          expect = true;
        } else if (ndc_y < 0.05) {
          continue;  // horizon rows
        }
        ++checked;
        wrong_cover += (p[2] == 1.0f) != expect;
        if (expect && p[2] == 1.0f) max_err = std::max(max_err, std::abs(p[1] - wz) / (1 + std::abs(wz)));
      }
    INFO("depth clamp " << clamp);
    CHECK(checked > kW * kH / 2);
    CHECK(wrong_cover == 0);
    CHECK(max_err < 2e-4);
  }
}

TEST_CASE("depth clamp keeps geometry beyond the far plane at depth 1; without it the geometry is clipped", "[null][raster]") {
  for (const bool clamp : {false, true}) {
    RasterRig rig(8, 8, {Format::rgba32f}, Format::depth32f);
    GraphicsPipelineDesc g;
    g.depth = {.test = true, .write = true, .compare = CompareOp::always, .clamp = clamp};
    const std::array<float, 4> c{1, 0, 0, 1};
    // Window depth 1.25 (clip z = 1.5 w): outside the far plane.
    rig.draw(rig.pipeline(g), screen_triangle(1.25, c), {}, {0, 0, 0, 0}, 0.5f);
    const auto img = rig.read_rgba32f();
    const auto depth = rig.read_depth();
    for (std::size_t i = 0; i < 64; ++i) {
      CHECK(img[4 * i] == (clamp ? 1.0f : 0.0f));
      CHECK(depth[i] == (clamp ? 1.0f : 0.5f));
    }
  }
}

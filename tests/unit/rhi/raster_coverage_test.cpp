// Coverage facts of the null rasteriser: a mesh tiling the screen covers every pixel exactly once, and a triangle covers the pixel centres inside it.
#include <cmath>
#include <random>

#include "raster_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::uint32_t kW = 96, kH = 64;

// Additive r32f: each fragment adds 1, so a texel holds how many triangles covered its centre.
std::vector<float> coverage_counts(const std::vector<RasterVertex>& v, const std::vector<std::uint32_t>& idx = {}) {
  RasterRig rig(kW, kH, {Format::r32f}, Format::undefined);
  GraphicsPipelineDesc g;
  g.blend[0] = BlendMode::additive;
  rig.draw(rig.pipeline(g), v, idx);
  std::vector<float> all = rig.read_rgba32f();
  return all;  // r32f: one float per texel
}

RasterVertex at(double x, double y) { return {clip_of_window(x, y, 0.5, kW, kH), {1, 0, 0, 0}}; }

// A grid of (n+1)^2 points spanning beyond the screen, split into two triangles per cell along
// alternating diagonals. `jitter` moves inner points off the grid (0: exactly on pixel centres and
// pixel corners, so edges pass through pixel centres horizontally, vertically and diagonally).
void tiling(double jitter, std::uint32_t seed, std::vector<RasterVertex>& v, std::vector<std::uint32_t>& idx) {
  const int n = 8;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double x0 = -10.5, y0 = -7.5, sx = (kW + 20.0) / n, sy = (kH + 15.0) / n;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && i < n && j > 0 && j < n;
      v.push_back(at(x0 + sx * i + (inner ? u(rng) : 0.0), y0 + sy * j + (inner ? u(rng) : 0.0)));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (n + 1) + i), b = a + 1, c = a + n + 1, d = c + 1;
      if ((i + j) % 2 == 0) {
        idx.insert(idx.end(), {a, b, d, a, d, c});
      } else {
        idx.insert(idx.end(), {a, b, c, b, d, c});
      }
    }
}

}  // namespace

TEST_CASE("a mesh tiling the screen covers every pixel exactly once (top-left fill rule)", "[null][raster]") {
  // Shared edges must give each pixel centre to exactly one triangle: none counted twice (a fill
  // rule including both sides) and none missed (one excluding both).
  for (const double jitter : {0.0, 0.5, 3.0}) {
    for (std::uint32_t seed = 1; seed <= 3; ++seed) {
      std::vector<RasterVertex> v;
      std::vector<std::uint32_t> idx;
      tiling(jitter, seed, v, idx);
      const auto counts = coverage_counts(v, idx);
      std::size_t wrong = 0;
      for (float c : counts) wrong += c != 1.0f;
      INFO("jitter " << jitter << " seed " << seed);
      CHECK(wrong == 0);
    }
  }
}

TEST_CASE("pixel-aligned quads: a w x h rectangle covers exactly w*h pixels", "[null][raster]") {
  // Edges on pixel boundaries pass between centres; edges through centres (offset 0.5) take the
  // left and top rows (GL's y-up window: top = larger y), so the count is still w*h.
  for (const double offset : {0.0, 0.5}) {
    const double x0 = 10 + offset, y0 = 7 + offset, x1 = x0 + 23, y1 = y0 + 11;
    const auto counts = coverage_counts({at(x0, y0), at(x1, y0), at(x1, y1), at(x0, y0), at(x1, y1), at(x0, y1)});
    double total = 0;
    for (float c : counts) {
      CHECK(c <= 1.0f);
      total += c;
    }
    CHECK(total == 23.0 * 11.0);
    if (offset == 0.5) {
      // Centre (10.5, 7.5) lies on the left and bottom edges: left belongs, bottom does not.
      CHECK(counts[std::size_t{7} * kW + 10] == 0.0f);   // bottom-left corner row: bottom edge, excluded
      CHECK(counts[std::size_t{18} * kW + 10] == 1.0f);  // (10.5, 18.5) on the top edge: included
      CHECK(counts[std::size_t{10} * kW + 33] == 0.0f);  // (33.5, 10.5) on the right edge: excluded
    }
  }
}

TEST_CASE("a triangle covers the pixel centres inside it: brute force against the exact vertices", "[null][raster]") {
  // Independent check in double precision with the unsnapped vertices: pixels whose centre is
  // inside by more than the snapping error (1/512 px per coordinate, so < 1/256 px of edge
  // distance) are covered, those outside by as much are not; only the band in between may go
  // either way. Over many triangles the covered count also matches the area: the mean of
  // (count - area) / perimeter tends to 0 (pixels lost and gained at edges balance).
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> px(-20.0, kW + 20.0), py(-20.0, kH + 20.0);
  double sum_excess = 0;
  int measured = 0;
  for (int trial = 0; trial < 120; ++trial) {
    std::array<double, 6> p{px(rng), py(rng), px(rng), py(rng), px(rng), py(rng)};
    const double area2 = (p[2] - p[0]) * (p[5] - p[1]) - (p[4] - p[0]) * (p[3] - p[1]);
    if (std::abs(area2) < 4.0) continue;
    const auto counts = coverage_counts({at(p[0], p[1]), at(p[2], p[3]), at(p[4], p[5])});
    std::size_t band = 0, wrong = 0;
    double count = 0;
    for (std::uint32_t y = 0; y < kH; ++y)
      for (std::uint32_t x = 0; x < kW; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        double min_dist = 1e30;
        for (int e = 0; e < 3; ++e) {
          const double ax = p[2 * e], ay = p[2 * e + 1], bx = p[(2 * e + 2) % 6], by = p[(2 * e + 3) % 6];
          const double len = std::hypot(bx - ax, by - ay);
          const double d = ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) / len * (area2 > 0 ? 1 : -1);
          min_dist = std::min(min_dist, d);
        }
        const float c = counts[std::size_t{y} * kW + x];
        count += c;
        if (std::abs(min_dist) < 1.0 / 256) {
          ++band;
          continue;
        }
        wrong += (min_dist > 0) != (c == 1.0f);
      }
    INFO("trial " << trial);
    CHECK(wrong == 0);
    CHECK(static_cast<double>(band) <= 5.0 + 0.05 * (std::hypot(p[2] - p[0], p[3] - p[1]) + std::hypot(p[4] - p[2], p[5] - p[3]) + std::hypot(p[0] - p[4], p[1] - p[5])));
    // Only triangles inside the screen have a known covered area.
    bool inside = true;
    for (int i = 0; i < 3; ++i) inside = inside && p[2 * i] >= 0 && p[2 * i] <= kW && p[2 * i + 1] >= 0 && p[2 * i + 1] <= kH;
    if (inside) {
      const double perimeter = std::hypot(p[2] - p[0], p[3] - p[1]) + std::hypot(p[4] - p[2], p[5] - p[3]) +
                               std::hypot(p[0] - p[4], p[1] - p[5]);
      // Per triangle: every misclassified centre lies within half a pixel diagonal of an edge.
      CHECK(std::abs(count - std::abs(area2) / 2) <= 0.7072 * perimeter + 1);
      sum_excess += (count - std::abs(area2) / 2) / perimeter;
      ++measured;
    }
  }
  REQUIRE(measured >= 1);
  CHECK(std::abs(sum_excess / measured) < 0.15);
}

TEST_CASE("degenerate triangles cover nothing", "[null][raster]") {
  // Zero area (collinear, repeated vertex) and sub-pixel triangles between centres.
  const auto counts = coverage_counts({at(5, 5), at(40, 30), at(75, 55),      // collinear
                                       at(20, 20), at(20, 20), at(60, 10),    // repeated vertex
                                       at(30.6, 30.6), at(30.9, 30.6), at(30.6, 30.9)});  // no centre inside
  for (float c : counts) CHECK(c == 0.0f);
}

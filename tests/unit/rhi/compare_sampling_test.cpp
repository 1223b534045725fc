// Depth-comparison sampling for CPU kernels (rhi::sample_compare) against GL 4.5 8.23.1, on hand-built depth images.
#include <algorithm>
#include <cmath>
#include <vector>

#include "brume/rhi/cpu_sampling.hpp"
#include "raster_test_util.hpp"

using namespace brume;
using namespace brume::rhi;

namespace {

struct DepthImage {
  std::vector<float> data;
  KernelImage image;
  DepthImage(Format f, std::uint32_t w, std::uint32_t h, std::uint32_t layers, std::vector<float> values)
      : data(std::move(values)) {
    REQUIRE(data.size() == std::size_t{w} * h * layers);
    image = {f, w, h, layers, std::as_writable_bytes(std::span(data))};
  }
  [[nodiscard]] float at(std::int32_t x, std::int32_t y, std::uint32_t z = 0) const {
    return data[(std::size_t{z} * image.height + static_cast<std::uint32_t>(y)) * image.width + static_cast<std::uint32_t>(x)];
  }
};

SamplerDesc shadow_sampler(Filter f, CompareOp op = CompareOp::less_equal, Wrap wrap = Wrap::clamp_to_edge) {
  SamplerDesc s;
  s.min_filter = s.mag_filter = f;
  s.wrap_u = s.wrap_v = wrap;
  s.compare = true;
  s.compare_op = op;
  return s;
}

// GL's linear filter written as a tent: texel i weighs max(0, 1 - |u W - (i + 1/2)|) per axis, and
// with clamp_to_edge a tap past the edge reads the edge texel. Written independently of the
// floor/fraction form the sampler uses, so the two agree only if both follow the definition.
double expected_linear_compare(const DepthImage& img, double u, double v, double r, std::uint32_t z) {
  const auto w = static_cast<std::int32_t>(img.image.width), h = static_cast<std::int32_t>(img.image.height);
  double sum = 0.0;
  for (std::int32_t j = -1; j <= h; ++j)
    for (std::int32_t i = -1; i <= w; ++i) {
      const double wu = std::max(0.0, 1.0 - std::abs(u * w - (i + 0.5)));
      const double wv = std::max(0.0, 1.0 - std::abs(v * h - (j + 0.5)));
      if (wu * wv == 0.0) continue;
      const float d = img.at(std::clamp(i, 0, w - 1), std::clamp(j, 0, h - 1), z);
      sum += wu * wv * (r <= d ? 1.0 : 0.0);
    }
  return sum;
}

}  // namespace

TEST_CASE("nearest comparison is `reference op stored` at the texel containing (u, v), for every compare op",
          "[null][sampling][shadow]") {
  // One texel of depth 0.5; references below, at and above it.
  DepthImage img(Format::depth32f, 1, 1, 1, {0.5f});
  struct Row {
    CompareOp op;
    float below, equal, above;  // results for r = 0.25, 0.5, 0.75 from the op's definition
  };
  const Row rows[] = {{CompareOp::less, 1, 0, 0},          {CompareOp::less_equal, 1, 1, 0},
                      {CompareOp::greater, 0, 0, 1},       {CompareOp::greater_equal, 0, 1, 1},
                      {CompareOp::equal, 0, 1, 0},         {CompareOp::not_equal, 1, 0, 1},
                      {CompareOp::always, 1, 1, 1},        {CompareOp::never, 0, 0, 0}};
  for (const Row& row : rows) {
    const SamplerDesc s = shadow_sampler(Filter::nearest, row.op);
    CAPTURE(static_cast<int>(row.op));
    CHECK(sample_compare(img.image, s, 0.5f, 0.5f, 0, 0.25f) == row.below);
    CHECK(sample_compare(img.image, s, 0.5f, 0.5f, 0, 0.5f) == row.equal);
    CHECK(sample_compare(img.image, s, 0.5f, 0.5f, 0, 0.75f) == row.above);
  }
}

TEST_CASE("nearest comparison picks texel floor(u W), floor(v H) in the layer asked for", "[null][sampling][shadow]") {
  // 4x3x2: layer 0 holds depth 0.1 * (x + 1), layer 1 the mirror image; reference 0.25 passes
  // (r <= D) exactly where the stored depth is >= 0.3.
  std::vector<float> v;
  for (std::uint32_t z = 0; z < 2; ++z)
    for (std::uint32_t y = 0; y < 3; ++y)
      for (std::uint32_t x = 0; x < 4; ++x) v.push_back(0.1f * static_cast<float>((z == 0 ? x : 3 - x) + 1));
  DepthImage img(Format::depth32f, 4, 3, 2, v);
  const SamplerDesc s = shadow_sampler(Filter::nearest);
  for (std::uint32_t z = 0; z < 2; ++z)
    for (std::int32_t y = 0; y < 3; ++y)
      for (std::int32_t x = 0; x < 4; ++x)
        for (const float fx : {0.02f, 0.5f, 0.98f}) {
          const float u = (static_cast<float>(x) + fx) / 4.0f, vv = (static_cast<float>(y) + 0.5f) / 3.0f;
          CHECK(sample_compare(img.image, s, u, vv, z, 0.25f) == (0.25f <= img.at(x, y, z) ? 1.0f : 0.0f));
        }
}

TEST_CASE("linear comparison is the bilinear blend of the four 0/1 results (GL's 2x2 PCF)", "[null][sampling][shadow]") {
  // 2x2 depths 0.2 0.4 / 0.6 0.8 with r = 0.5: only the top row passes. At the image centre the
  // four weights are 1/4: 0.5. At a texel centre the blend is that texel's result alone.
  DepthImage img(Format::depth32f, 2, 2, 1, {0.2f, 0.4f, 0.6f, 0.8f});
  const SamplerDesc s = shadow_sampler(Filter::linear);
  CHECK(sample_compare(img.image, s, 0.5f, 0.5f, 0, 0.5f) == 0.5f);
  CHECK(sample_compare(img.image, s, 0.25f, 0.25f, 0, 0.5f) == 0.0f);
  CHECK(sample_compare(img.image, s, 0.75f, 0.75f, 0, 0.5f) == 1.0f);
  // Halfway between the two top texels and a quarter of the way up from the bottom row's centres:
  // weight of the top row 0.25 -> 0.25.
  CHECK(sample_compare(img.image, s, 0.5f, 0.375f, 0, 0.5f) == 0.25f);
}

TEST_CASE("linear comparison matches the tent-filter definition over the whole image, edges clamped",
          "[null][sampling][shadow]") {
  // A 7x5 image with depths from a fixed pattern in [0, 1]; u, v sweep past both edges (clamp to
  // edge) and references sweep the depth range, so every mix of passing and failing taps occurs.
  std::vector<float> v;
  for (std::uint32_t y = 0; y < 5; ++y)
    for (std::uint32_t x = 0; x < 7; ++x) v.push_back(static_cast<float>((x * 37 + y * 61) % 17) / 16.0f);
  DepthImage img(Format::depth32f, 7, 5, 1, v);
  const SamplerDesc s = shadow_sampler(Filter::linear);
  double worst = 0.0;
  for (int i = -4; i <= 60; ++i)
    for (int j = -4; j <= 44; ++j)
      for (const float r : {0.0f, 0.2f, 0.45f, 0.5f, 0.77f, 1.0f}) {
        const float u = static_cast<float>(i) / 56.0f, vv = static_cast<float>(j) / 40.0f;
        const double expect = expected_linear_compare(img, u, vv, r, 0);
        worst = std::max(worst, std::abs(sample_compare(img.image, s, u, vv, 0, r) - expect));
      }
  INFO("worst |sample_compare - definition| = " << worst);
  CHECK(worst < 1e-6);  // float weights against double: a few ulps of 1
}

TEST_CASE("the reference is clamped to [0, 1] for fixed-point depth only", "[null][sampling][shadow]") {
  // GL 4.5 8.23.1: D_ref is clamped for fixed-point depth formats, not for floating-point ones.
  DepthImage d24(Format::depth24, 1, 1, 1, {1.0f});
  DepthImage d32(Format::depth32f, 1, 1, 1, {1.0f});
  const SamplerDesc le = shadow_sampler(Filter::nearest, CompareOp::less_equal);
  CHECK(sample_compare(d24.image, le, 0.5f, 0.5f, 0, 1.5f) == 1.0f);  // clamp(1.5) = 1 <= 1
  CHECK(sample_compare(d32.image, le, 0.5f, 0.5f, 0, 1.5f) == 0.0f);  // 1.5 <= 1 fails
  DepthImage z24(Format::depth24, 1, 1, 1, {0.0f});
  DepthImage z32(Format::depth32f, 1, 1, 1, {0.0f});
  const SamplerDesc ge = shadow_sampler(Filter::nearest, CompareOp::greater_equal);
  CHECK(sample_compare(z24.image, ge, 0.5f, 0.5f, 0, -0.5f) == 1.0f);  // clamp(-0.5) = 0 >= 0
  CHECK(sample_compare(z32.image, ge, 0.5f, 0.5f, 0, -0.5f) == 0.0f);
}

TEST_CASE("comparison taps past the edge follow the wrap mode", "[null][sampling][shadow]") {
  // 2x1: depths 0 (fails r = 0.5) and 1 (passes). At u = 0 the linear taps are texels -1 and 0,
  // half each: clamp reads texel 0 twice (0), repeat reads texel 1 and texel 0 (0.5).
  DepthImage img(Format::depth32f, 2, 1, 1, {0.0f, 1.0f});
  CHECK(sample_compare(img.image, shadow_sampler(Filter::linear, CompareOp::less_equal, Wrap::clamp_to_edge), 0.0f,
                       0.5f, 0, 0.5f) == 0.0f);
  CHECK(sample_compare(img.image, shadow_sampler(Filter::linear, CompareOp::less_equal, Wrap::repeat), 0.0f, 0.5f, 0,
                       0.5f) == 0.5f);
}

// CPU-kernel sampling (cpu_sampling.hpp) against GL's conventions: texel centres, linear filtering of linear data, every wrap mode.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "brume/rhi/cpu_sampling.hpp"
#include "raster_test_util.hpp"

using namespace brume;
using namespace brume::rhi;

namespace {

// A host rgba32f image whose texel (x, y, z) holds f(x, y, z) in red.
struct HostImage {
  std::vector<float> data;
  KernelImage image;
  template <class F>
  HostImage(std::uint32_t w, std::uint32_t h, std::uint32_t d, F f) : data(std::size_t{w} * h * d * 4) {
    for (std::uint32_t z = 0; z < d; ++z)
      for (std::uint32_t y = 0; y < h; ++y)
        for (std::uint32_t x = 0; x < w; ++x) {
          float* p = &data[((std::size_t{z} * h + y) * w + x) * 4];
          p[0] = f(x, y, z);
          p[3] = 1;
        }
    image = {Format::rgba32f, w, h, d, std::as_writable_bytes(std::span(data))};
  }
};

}  // namespace

TEST_CASE("nearest and texelFetch return the texel containing the coordinate", "[null][raster][sampling]") {
  HostImage img(5, 3, 1, [](std::uint32_t x, std::uint32_t y, std::uint32_t) { return static_cast<float>(10 * y + x); });
  for (std::uint32_t y = 0; y < 3; ++y)
    for (std::uint32_t x = 0; x < 5; ++x) {
      const float expect = static_cast<float>(10 * y + x);
      CHECK(texel_fetch(img.image, static_cast<std::int32_t>(x), static_cast<std::int32_t>(y))[0] == expect);
      // Anywhere inside the texel's square [x/W, (x+1)/W) x [y/H, (y+1)/H).
      for (const float fx : {0.01f, 0.5f, 0.99f})
        for (const float fy : {0.01f, 0.5f, 0.99f})
          CHECK(sample_nearest(img.image, (static_cast<float>(x) + fx) / 5.0f, (static_cast<float>(y) + fy) / 3.0f)[0] ==
                expect);
    }
  CHECK(texel_fetch(img.image, 5, 0)[0] == 0.0f);   // outside: zeros
  CHECK(texel_fetch(img.image, 0, -1)[3] == 0.0f);
}

TEST_CASE("bilinear filtering reproduces linear data exactly inside and clamps at the edges", "[null][raster][sampling]") {
  // f = 3x + 7y is linear in texel space, so GL's bilinear filter (texel centres at i + 0.5)
  // returns f(u*W - 0.5, v*H - 0.5) wherever all four taps lie inside.
  const auto f = [](double x, double y) { return 3.0 * x + 7.0 * y; };
  HostImage img(8, 6, 1, [&](std::uint32_t x, std::uint32_t y, std::uint32_t) { return static_cast<float>(f(x, y)); });
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 30; ++j) {
      const double u = (0.5 + 7.0 * i / 40.0) / 8, v = (0.5 + 5.0 * j / 30.0) / 6;  // all taps inside
      const double expect = f(u * 8 - 0.5, v * 6 - 0.5);
      CHECK(sample_bilinear(img.image, static_cast<float>(u), static_cast<float>(v))[0] == Approx(expect).margin(1e-4));
    }
  // At a texel centre: that texel exactly. Past the edge with clamp_to_edge: the edge texel.
  CHECK(sample_bilinear(img.image, 2.5f / 8, 3.5f / 6)[0] == static_cast<float>(f(2, 3)));
  CHECK(sample_bilinear(img.image, -0.3f, 0.5f / 6)[0] == static_cast<float>(f(0, 0)));
  CHECK(sample_bilinear(img.image, 1.7f, 5.5f / 6)[0] == static_cast<float>(f(7, 5)));
}

TEST_CASE("wrap modes map texel indices as GL 4.5 section 8.14.2 says", "[null][raster][sampling]") {
  // repeat: i mod W; mirrored_repeat: 0 1 2 3 | 3 2 1 0 | 0 1 ... (period 2W); clamp: [0, W-1].
  const std::int32_t w = 4;
  const std::int32_t mirrored[] = {0, 1, 2, 3, 3, 2, 1, 0, 0, 1, 2, 3};
  for (std::int32_t i = -8; i < 12; ++i) {
    CHECK(wrap_index(i, w, Wrap::repeat) == ((i % w) + w) % w);
    CHECK(wrap_index(i, w, Wrap::clamp_to_edge) == std::clamp(i, 0, w - 1));
    CHECK(wrap_index(i, w, Wrap::mirrored_repeat) == mirrored[(i + 8) % 8]);
  }
  HostImage img(4, 1, 1, [](std::uint32_t x, std::uint32_t, std::uint32_t) { return static_cast<float>(x); });
  // Between the last and first texel under repeat: halfway blends texel 3 and texel 0.
  CHECK(sample_bilinear(img.image, 1.0f, 0.5f, Wrap::repeat, Wrap::repeat)[0] == 1.5f);
  CHECK(sample_bilinear(img.image, 1.0f, 0.5f, Wrap::mirrored_repeat, Wrap::repeat)[0] == 3.0f);
  CHECK(sample_nearest(img.image, 1.3f, 0.5f, Wrap::repeat)[0] == 1.0f);
  CHECK(sample_nearest(img.image, -0.1f, 0.5f, Wrap::mirrored_repeat)[0] == 0.0f);
}

TEST_CASE("trilinear filtering of 3-D textures reproduces trilinear data", "[null][raster][sampling]") {
  const auto f = [](double x, double y, double z) { return 2.0 * x - 1.0 * y + 5.0 * z + 0.25 * x * y * z; };
  HostImage img(4, 5, 6, [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return static_cast<float>(f(x, y, z)); });
  // Inside a cell the filter is exactly the trilinear interpolant, and f is trilinear.
  for (const double u : {0.2, 0.4, 0.77})
    for (const double v : {0.15, 0.5, 0.85})
      for (const double w : {0.1, 0.45, 0.9}) {
        const double expect = f(u * 4 - 0.5, v * 5 - 0.5, w * 6 - 0.5);
        CHECK(sample_trilinear(img.image, static_cast<float>(u), static_cast<float>(v), static_cast<float>(w))[0] ==
              Approx(expect).margin(1e-4));
      }
  SamplerDesc nearest{.min_filter = Filter::nearest, .mag_filter = Filter::nearest};
  CHECK(sample_3d(img.image, nearest, 0.6f, 0.5f, 0.99f)[0] == static_cast<float>(f(2, 2, 5)));
}

TEST_CASE("a fragment kernel samples through the texture and sampler bound at its slot", "[null][raster][sampling]") {
  // Full-screen pass that copies a 4x4 texture through a nearest sampler: the output equals the
  // texture texel for texel (uv at pixel centres selects the same texel), and the full-screen
  // kernel's v_uv reaches (0,0) .. (1,1) across the viewport.
  auto dev = create_null_device({.record_trace = false});
  std::vector<float> texels(16 * 4);
  for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<float>(i);
  auto src = dev->create_texture({.name = "src", .format = Format::rgba32f, .width = 4, .height = 4});
  auto dst = dev->create_texture({.name = "dst", .format = Format::rgba32f, .width = 4, .height = 4,
                                  .usage = TextureUsage::render_target});
  REQUIRE((src.ok() && dst.ok()));
  REQUIRE(dev->update_texture(*src, {}, std::as_bytes(std::span(texels))).ok());
  auto smp = dev->create_sampler({.name = "nearest", .min_filter = Filter::nearest, .mag_filter = Filter::nearest});
  auto fb = dev->create_framebuffer({.name = "fb", .colors = {Attachment{*dst}}});
  auto shader = dev->create_shader({.name = "copy",
                                    .vertex = {test::kFakeVertexGlsl, {}},
                                    .fragment = {test::kFakeFragmentGlsl, {}},
                                    .cpu_raster = {.vertex = fullscreen_vertex_kernel(),
                                                   .fragment =
                                                       [](const KernelBindings& b, const FragmentInput& in, FragmentOutput& out) {
                                                         out.colors[0] = sample(b, 3, in.varyings[0][0], in.varyings[0][1]);
                                                       },
                                                   .varyings = 1}});
  REQUIRE((smp.ok() && fb.ok() && shader.ok()));
  auto pipe = dev->create_graphics_pipeline({.name = "copy", .shader = *shader});
  REQUIRE(pipe.ok());
  CommandList cl("copy");
  RenderPassDesc rp{.framebuffer = *fb};
  rp.colors[0].op = LoadOp::dont_care;
  cl.begin_render_pass(rp);
  cl.bind_pipeline(*pipe);
  cl.bind_texture(3, *src, *smp);
  cl.draw(3);
  cl.end_render_pass();
  REQUIRE(dev->submit(cl).ok());
  auto out = dev->read_texture(*dst);
  REQUIRE(out.ok());
  std::vector<float> got(out->size() / 4);
  std::memcpy(got.data(), out->data(), out->size());
  CHECK(got == texels);
}

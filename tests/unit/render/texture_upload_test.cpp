// Float tables and filled textures on the null device: what lands in each texel is the source
// channel it names (or 0 past the table's channels), sizes are checked, and the graph desc of an
// RHI texture carries its real format and dimension.
#include <catch2/catch.hpp>
#include <cstring>
#include <vector>

#include "brume/render/texture_upload.hpp"
#include "brume/rhi/null/null_device.hpp"

using namespace brume;

namespace {

// Distinct value per (texel, channel): any mix-up of texel order or channel shows as a mismatch.
std::vector<float> numbered(std::size_t texels, int channels) {
  std::vector<float> v(texels * static_cast<std::size_t>(channels));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i) + 0.25f;
  return v;
}

std::vector<float> read_floats(rhi::Device& dev, rhi::TextureHandle t) {
  auto bytes = dev.read_texture(t);
  REQUIRE(bytes.ok());
  std::vector<float> out(bytes->size() / sizeof(float));
  std::memcpy(out.data(), bytes->data(), bytes->size());
  return out;
}

}  // namespace

TEST_CASE("create_float_table uploads the named channels of every texel, zero past the table", "[null]") {
  auto dev = rhi::create_null_device();
  struct Case {
    rhi::TextureType type;
    std::uint32_t w, h, d;
    int channels, first, components;
    rhi::Format format;
  };
  const Case cases[] = {
      {rhi::TextureType::tex2d, 5, 3, 1, 8, 0, 4, rhi::Format::rgba32f},  // first half of an 8-channel table
      {rhi::TextureType::tex2d, 5, 3, 1, 8, 4, 4, rhi::Format::rgba32f},  // second half
      {rhi::TextureType::tex2d, 4, 4, 1, 2, 0, 4, rhi::Format::rgba32f},  // 2 channels padded with zeros
      {rhi::TextureType::tex2d, 1, 1, 1, 1, 0, 1, rhi::Format::r32f},     // degenerate 1x1, one channel
      {rhi::TextureType::tex3d, 3, 2, 4, 8, 4, 4, rhi::Format::rgba32f},
      {rhi::TextureType::tex3d, 2, 2, 2, 3, 1, 2, rhi::Format::rg32f},
      {rhi::TextureType::tex3d, 2, 3, 1, 1, 0, 1, rhi::Format::r32f},     // one slice
  };
  for (const Case& c : cases) {
    const std::size_t texels = std::size_t{c.w} * c.h * c.d;
    const auto src = numbered(texels, c.channels);
    auto t = render::create_float_table(*dev,
                                        {.name = "table",
                                         .type = c.type,
                                         .width = c.w,
                                         .height = c.h,
                                         .depth = c.d,
                                         .channels = c.channels,
                                         .first_channel = c.first,
                                         .components = c.components},
                                        src);
    REQUIRE(t.ok());
    const rhi::TextureInfo* info = dev->texture_info(*t);
    REQUIRE(info != nullptr);
    CHECK(info->format == c.format);
    CHECK(info->type == c.type);
    CHECK(info->depth_or_layers == c.d);
    const auto got = read_floats(*dev, *t);
    REQUIRE(got.size() == texels * static_cast<std::size_t>(c.components));
    for (std::size_t i = 0; i < texels; ++i)
      for (int k = 0; k < c.components; ++k) {
        const int ch = c.first + k;
        const float want = ch < c.channels ? src[i * static_cast<std::size_t>(c.channels) + static_cast<std::size_t>(ch)] : 0.0f;
        CHECK(got[i * static_cast<std::size_t>(c.components) + static_cast<std::size_t>(k)] == want);
      }
    CHECK(dev->destroy(*t).ok());
  }
}

TEST_CASE("create_float_table rejects bad layouts by name and creates nothing", "[null]") {
  auto dev = rhi::create_null_device();
  const std::vector<float> src(4 * 4 * 8, 1.0f);
  const auto error_of = [&](render::FloatTableDesc d, std::span<const float> data) {
    const std::size_t before = dev->trace().size();
    auto t = render::create_float_table(*dev, d, data);
    REQUIRE_FALSE(t.ok());
    CHECK(dev->trace().size() == before);  // no texture created and left behind
    return t.error().message;
  };
  const render::FloatTableDesc ok{.name = "airlight-h-lo", .width = 4, .height = 4, .channels = 8};
  REQUIRE(render::create_float_table(*dev, ok, src).ok());

  auto d = ok;
  d.width = 5;
  CHECK_THAT(error_of(d, src), Catch::Contains("airlight-h-lo") && Catch::Contains("128 floats given"));
  d = ok;
  d.height = 0;
  CHECK_THAT(error_of(d, {}), Catch::Contains("zero extent"));
  d = ok;
  d.first_channel = 8;
  CHECK_THAT(error_of(d, src), Catch::Contains("first channel 8"));
  d = ok;
  d.components = 3;
  CHECK_THAT(error_of(d, src), Catch::Contains("components must be 1, 2 or 4"));
  d = ok;
  d.depth = 2;
  CHECK_THAT(error_of(d, src), Catch::Contains("2-D table has depth 1"));
  d = ok;
  d.type = rhi::TextureType::cube;
  CHECK_THAT(error_of(d, src), Catch::Contains("only 2-D and 3-D"));
}

TEST_CASE("slice_channels packs the requested channels and pads past the table's end", "[null]") {
  const std::vector<float> src = {1, 2, 3, 10, 20, 30};  // two texels of three channels
  CHECK(render::slice_channels(src, 3, 0, 4) == std::vector<float>{1, 2, 3, 0, 10, 20, 30, 0});
  CHECK(render::slice_channels(src, 3, 2, 2) == std::vector<float>{3, 0, 30, 0});
  CHECK(render::slice_channels(src, 3, 1, 1) == std::vector<float>{2, 20});
  CHECK(render::slice_channels({}, 3, 0, 4).empty());
}

TEST_CASE("graph_desc_of keeps the texture's real format, dimension, size and mips", "[null]") {
  auto dev = rhi::create_null_device();
  const std::pair<rhi::Format, graph::TextureFormat> formats[] = {
      {rhi::Format::r8, graph::TextureFormat::kR8},           {rhi::Format::rg8, graph::TextureFormat::kRG8},
      {rhi::Format::rgba8, graph::TextureFormat::kRGBA8},     {rhi::Format::r16f, graph::TextureFormat::kR16F},
      {rhi::Format::rg16f, graph::TextureFormat::kRG16F},     {rhi::Format::rgba16f, graph::TextureFormat::kRGBA16F},
      {rhi::Format::r32f, graph::TextureFormat::kR32F},       {rhi::Format::rg32f, graph::TextureFormat::kRG32F},
      {rhi::Format::rgba32f, graph::TextureFormat::kRGBA32F}, {rhi::Format::r32ui, graph::TextureFormat::kR32Uint},
      {rhi::Format::depth32f, graph::TextureFormat::kDepth32F},
      {rhi::Format::depth24, graph::TextureFormat::kDepth24Stencil8},
  };
  for (const auto& [rf, gf] : formats) {
    const bool depth = rhi::is_depth(rf);
    auto t = dev->create_texture({.name = "t",
                                  .format = rf,
                                  .width = 7,
                                  .height = 3,
                                  .usage = depth ? rhi::TextureUsage::render_target : rhi::TextureUsage::sampled});
    REQUIRE(t.ok());
    auto d = render::graph_desc_of(*dev->texture_info(*t));
    REQUIRE(d.ok());
    CHECK(d->format == gf);
    CHECK(d->dimension == graph::TextureDimension::k2D);
    CHECK((d->width == 7 && d->height == 3 && d->depth == 1 && d->layers == 1));
    (void)dev->destroy(*t);
  }
  auto t3 = dev->create_texture(
      {.name = "lut", .type = rhi::TextureType::tex3d, .format = rhi::Format::r32f, .width = 4, .height = 5, .depth_or_layers = 6});
  REQUIRE(t3.ok());
  auto d3 = render::graph_desc_of(*dev->texture_info(*t3));
  REQUIRE(d3.ok());
  CHECK((d3->dimension == graph::TextureDimension::k3D && d3->depth == 6 && d3->layers == 1));
  auto ta = dev->create_texture({.name = "arr",
                                 .type = rhi::TextureType::tex2d_array,
                                 .format = rhi::Format::rgba8,
                                 .width = 2,
                                 .height = 2,
                                 .depth_or_layers = 3,
                                 .mip_levels = 2});
  REQUIRE(ta.ok());
  auto da = render::graph_desc_of(*dev->texture_info(*ta));
  REQUIRE(da.ok());
  CHECK((da->dimension == graph::TextureDimension::k2DArray && da->layers == 3 && da->depth == 1 && da->mip_levels == 2));

  rhi::TextureInfo undefined;
  undefined.name = "nothing";
  auto bad = render::graph_desc_of(undefined);
  REQUIRE_FALSE(bad.ok());
  CHECK_THAT(bad.error().message, Catch::Contains("nothing") && Catch::Contains("no frame-graph equivalent"));
}

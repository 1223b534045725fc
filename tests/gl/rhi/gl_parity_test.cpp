// Parity: the parity kernel run as GLSL on the GL device and as C++ on the null device gives the same numbers.
#include <bit>
#include <cmath>
#include <cstring>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/rhi/test/rhi_test_shaders.hpp"
#include "gl_rhi_test_util.hpp"
#include "rhi_test_constants.h"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::uint32_t kCount = BRUME_PARITY_GROUP_SIZE * BRUME_PARITY_GROUPS;

struct Params {
  std::uint32_t seed;
  float scale;
  std::uint32_t pad[2];
};
static_assert(sizeof(Params) == 16, "std140 block Params is 16 bytes");

// C++ twins of rhi_test_common.glsl.
std::uint32_t brume_hash(std::uint32_t x) {
  x = x * 747796405u + 2891336453u;
  const std::uint32_t w = ((x >> ((x >> 28u) + 4u)) ^ x) * 277803737u;
  return (w >> 22u) ^ w;
}
float brume_rational(float x) { return (x * x + 1.0f) / (x + 2.0f) + std::sqrt(x); }

void parity_kernel(const KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  const auto p = k.bindings.uniform<Params>(0);
  auto ints = k.bindings.storage<std::uint32_t>(0);
  auto floats = k.bindings.storage<float>(1);
  for (std::uint32_t i = begin; i < end; ++i) {
    ints[i] = brume_hash(i ^ p.seed);
    floats[i] = brume_rational(static_cast<float>(i) * p.scale);
  }
}

struct Output {
  std::vector<std::uint32_t> ints;
  std::vector<float> floats;
};

Output run(Device& dev) {
  const ShaderHandle sh = must(dev.create_shader({.name = "parity",
                                                  .compute = {test_shaders::parity_comp, test_shaders::parity_comp_files},
                                                  .local_size = {BRUME_PARITY_GROUP_SIZE, 1, 1},
                                                  .cpu_kernel = parity_kernel}));
  const PipelineHandle p = must(dev.create_compute_pipeline({.name = "parity", .shader = sh}));
  const BufferHandle bi = must(dev.create_buffer({.name = "ints", .size = kCount * 4, .usage = BufferUsage::storage}));
  const BufferHandle bf = must(dev.create_buffer({.name = "floats", .size = kCount * 4, .usage = BufferUsage::storage}));
  CommandList cl("parity");
  cl.bind_pipeline(p);
  cl.bind_storage_buffer(0, bi);
  cl.bind_storage_buffer(1, bf);
  cl.push_uniforms(0, Params{0x9e3779b9u, 1.0f / 64.0f, {0, 0}});
  cl.dispatch(BRUME_PARITY_GROUPS);
  must_submit(dev, cl);
  dev.finish();
  return {as_vector<std::uint32_t>(dev.read_buffer(bi)), as_vector<float>(dev.read_buffer(bf))};
}

// Distance in units in the last place between two finite floats of the same sign.
std::uint32_t ulp_distance(float a, float b) {
  const auto ia = std::bit_cast<std::int32_t>(a), ib = std::bit_cast<std::int32_t>(b);
  return static_cast<std::uint32_t>(ia > ib ? ia - ib : ib - ia);
}

}  // namespace

TEST_CASE("Parity: integer work is bit-exact and float work within 4 ULP between GL and the null device",
          "[gl][rhi]") {
  // ULP bound: GLSL 4.50 §4.7.1 allows a / b 2.5 ULP and sqrt 2.5 ULP (as inversesqrt-derived),
  // and a*b + c may be fused (0.5 ULP difference each). Worst case on the sum of the two terms
  // stays under 4 ULP of the result for x in [0, 16), where both terms are positive.
  auto gl_dev = make_gl_device();
  jobs::JobSystem js({.worker_threads = 1});
  auto null_dev = create_null_device({.jobs = &js});
  const Output g = run(*gl_dev);
  const Output c = run(*null_dev);
  REQUIRE(g.ints.size() == kCount);
  REQUIRE(c.ints.size() == kCount);
  std::size_t int_mismatch = 0;
  std::uint32_t worst_ulp = 0;
  for (std::uint32_t i = 0; i < kCount; ++i) {
    int_mismatch += g.ints[i] != c.ints[i];
    worst_ulp = std::max(worst_ulp, ulp_distance(g.floats[i], c.floats[i]));
  }
  CHECK(int_mismatch == 0);
  INFO("worst float difference: " << worst_ulp << " ULP");
  CHECK(worst_ulp <= 4);
  // Both agree with values computed outside this code: the hash of 0 ^ seed and 1 ^ seed by an
  // independent Python evaluation (0x9031965f, 0x1591135a), and x = 1 in closed form: 2/3 + 1
  // (float rounding of the division and the sum: within 2 ULP of 5/3, i.e. 2.4e-7).
  CHECK(g.ints[0] == 0x9031965fu);
  CHECK(g.ints[1] == 0x1591135au);
  CHECK(std::fabs(g.floats[64] - 5.0f / 3.0f) <= 2.4e-7f);
  WARN("GL vs null worst float difference: " << worst_ulp << " ULP");
}

namespace {

struct TexCase {
  TextureType type;
  Format format;
  std::uint32_t w, h, d, mips;
};

// Bytes of a deterministic pattern valid for the format: unorm/uint bytes anything; 16F/32F
// finite values; depth values in [0, 1].
std::vector<std::byte> pattern(Format f, std::size_t texels, std::uint32_t seed) {
  std::vector<std::byte> out(texels * texel_size(f));
  const std::uint32_t channels = channel_count(f);
  for (std::size_t i = 0; i < texels * channels; ++i) {
    const std::uint32_t h = brume_hash(static_cast<std::uint32_t>(i) ^ seed);
    if (f == Format::r8 || f == Format::rg8 || f == Format::rgba8) {
      out[i] = static_cast<std::byte>(h & 0xffu);
    } else if (is_float16(f)) {
      const std::uint16_t v = float_to_half(static_cast<float>(h % 2048u) / 64.0f - 16.0f);
      std::memcpy(out.data() + 2 * i, &v, 2);
    } else if (is_depth(f)) {
      const float v = static_cast<float>(h % 1025u) / 1024.0f;
      std::memcpy(out.data() + 4 * i, &v, 4);
    } else if (f == Format::r32ui) {
      std::memcpy(out.data() + 4 * i, &h, 4);
    } else {
      const float v = static_cast<float>(static_cast<std::int32_t>(h)) * 1e-6f;
      std::memcpy(out.data() + 4 * i, &v, 4);
    }
  }
  return out;
}

std::vector<std::vector<std::byte>> round_trip(Device& dev, const TexCase& c) {
  const TextureHandle t = must(dev.create_texture({.name = "rt", .type = c.type, .format = c.format, .width = c.w,
                                                   .height = c.h, .depth_or_layers = c.d, .mip_levels = c.mips,
                                                   .usage = TextureUsage::sampled | TextureUsage::render_target}));
  std::vector<std::vector<std::byte>> back;
  for (std::uint32_t m = 0; m < c.mips; ++m) {
    const std::uint32_t d = c.type == TextureType::tex3d ? mip_extent(c.d, m) : c.d;
    const std::size_t texels = std::size_t{mip_extent(c.w, m)} * mip_extent(c.h, m) * d;
    REQUIRE(dev.update_texture(t, {.mip = m}, pattern(c.format, texels, m * 977u)).ok());
  }
  // A sub-box of mip 0 overwritten after the full uploads (last layer/face/slice, 1 texel in).
  const std::uint32_t last = c.d - 1;
  REQUIRE(dev.update_texture(t, {.x = 1, .y = 1, .z = last, .width = 2, .height = 1, .depth = 1},
                             pattern(c.format, 2, 4242u))
              .ok());
  for (std::uint32_t m = 0; m < c.mips; ++m) back.push_back(must(dev.read_texture(t, {.mip = m})));
  return back;
}

}  // namespace

TEST_CASE("Uploads and readbacks of every texture type and format agree between GL and the null device",
          "[gl][rhi]") {
  // The null device's packing is the documented one (x, then y, then layer/slice), so equality
  // with GL proves GL's transfers use the same layout for 2-D, arrays, cubes (z = face) and 3-D
  // mips. Exact, except depth24: GL stores 24-bit unorm, so a value comes back within
  // 1 / (2^24 - 1) of what was written (plus float rounding of the conversion, < 2^-24).
  const TexCase cases[] = {
      {TextureType::tex2d, Format::rgba8, 8, 4, 1, 3},      {TextureType::tex2d, Format::rg16f, 8, 8, 1, 2},
      {TextureType::tex2d, Format::r32ui, 5, 3, 1, 1},      {TextureType::tex2d_array, Format::rgba16f, 4, 4, 3, 2},
      {TextureType::cube, Format::r32f, 4, 4, 6, 3},         {TextureType::tex3d, Format::rgba32f, 4, 4, 4, 3},
      {TextureType::tex3d, Format::r8, 8, 4, 2, 2},          {TextureType::tex2d, Format::depth32f, 4, 4, 1, 1},
      {TextureType::tex2d, Format::depth24, 4, 4, 1, 1},     {TextureType::tex2d, Format::rg32f, 3, 5, 1, 1},
  };
  auto gl_dev = make_gl_device();
  auto null_dev = create_null_device({});
  for (const TexCase& c : cases) {
    INFO("type " << static_cast<int>(c.type) << " format " << to_string(c.format));
    const auto g = round_trip(*gl_dev, c);
    const auto n = round_trip(*null_dev, c);
    REQUIRE(g.size() == n.size());
    for (std::size_t m = 0; m < g.size(); ++m) {
      INFO("mip " << m);
      REQUIRE(g[m].size() == n[m].size());
      if (c.format == Format::depth24) {
        std::vector<float> a(g[m].size() / 4), b(a.size());
        std::memcpy(a.data(), g[m].data(), g[m].size());
        std::memcpy(b.data(), n[m].data(), n[m].size());
        float worst = 0.0f;
        for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a[i] - b[i]));
        CHECK(worst <= 1.0f / 16777215.0f + 6e-8f);
      } else {
        CHECK(g[m] == n[m]);
      }
    }
  }
}

TEST_CASE("imageStore to RGBA16F rounds to nearest-even or toward zero; the null device to nearest-even",
          "[gl][rhi]") {
  // GL leaves the float -> binary16 rounding of image stores to the implementation. The null
  // device (KernelImage::store) rounds to nearest, ties to even; llvmpipe truncates toward zero.
  // So each GL result must be one of the two correctly rounded encodings of the input: RNE(x), or
  // RTZ(x), which is RNE(x) stepped one encoding toward zero when RNE(x) overshoots |x|. The
  // values sit at and next to binary16 ties, at the overflow boundary and in the subnormal range.
  const std::vector<float> in = {1.0f + 0x1p-11f, 1.0f + 3 * 0x1p-11f, 1.0f + 0x1p-11f + 0x1p-20f, 65519.0f,
                                 65520.0f,        0.1f,                -3.3f,                        1e-6f};
  auto dev = make_gl_device();
  const BufferHandle b = must(dev->create_buffer(
      {.name = "in", .size = in.size() * 4, .usage = BufferUsage::storage, .initial_data = bytes_of(in)}));
  const TextureHandle img = must(dev->create_texture(
      {.name = "h", .format = Format::rgba16f, .width = 2, .height = 1, .usage = TextureUsage::storage}));
  const ShaderHandle sh = must(dev->create_shader(
      {.name = "store16f",
       .compute = {"#version 450 core\nlayout(local_size_x = 2) in;\n"
                   "layout(std430, binding = 0) readonly buffer In { vec4 v[]; };\n"
                   "layout(rgba16f, binding = 0) uniform writeonly image2D img;\n"
                   "void main() { int i = int(gl_GlobalInvocationID.x); imageStore(img, ivec2(i, 0), v[i]); }\n",
                   {}}}));
  const PipelineHandle p = must(dev->create_compute_pipeline({.name = "store16f", .shader = sh}));
  CommandList cl("store16f");
  cl.bind_pipeline(p);
  cl.bind_storage_buffer(0, b);
  cl.bind_image(0, img, 0, ImageAccess::write_only);
  cl.dispatch(1);
  must_submit(*dev, cl);
  const auto got = as_vector<std::uint16_t>(dev->read_texture(img));
  REQUIRE(got.size() == in.size());
  std::vector<std::byte> mem(in.size() * 2);
  const KernelImage host{Format::rgba16f, 2, 1, 1, mem};
  host.store(0, 0, 0, {in[0], in[1], in[2], in[3]});
  host.store(1, 0, 0, {in[4], in[5], in[6], in[7]});
  std::vector<std::uint16_t> rne(in.size());
  std::memcpy(rne.data(), mem.data(), mem.size());
  std::size_t truncated = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    CHECK(rne[i] == float_to_half(in[i]));
    const std::uint16_t rtz =
        std::fabs(half_to_float(rne[i])) > std::fabs(in[i]) ? static_cast<std::uint16_t>(rne[i] - 1) : rne[i];
    INFO("value " << in[i] << ": GL 0x" << std::hex << got[i] << ", RNE 0x" << rne[i] << ", RTZ 0x" << rtz);
    CHECK((got[i] == rne[i] || got[i] == rtz));
    truncated += got[i] != rne[i];
  }
  WARN("RGBA16F imageStore: " << truncated << " of " << in.size() << " values rounded toward zero by this driver");
}

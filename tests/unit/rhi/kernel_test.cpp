// CPU compute kernels on the null device: the grid they produce matches closed forms, over the job system.
#include <cmath>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using test::as_vector;
using test::bytes_of;

namespace {

constexpr std::string_view kFill3d =
    "#version 450 core\nlayout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;\nvoid main() {}\n";

// Writes an integer hash of the global id into an r32ui 3-D image and counts invocations per group.
void fill_kernel(const KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  const KernelImage& img = k.bindings.image(0);
  for (std::uint32_t i = begin; i < end; ++i) {
    const Uint3 g = k.grid.global_id(i);
    img.write(g.x, g.y, g.z, g.x + 100u * g.y + 10000u * g.z);
  }
}

// One Jacobi step of du/dt = lap(u) with dt = 1/8 on the interior of an N^3 grid (6-neighbour Laplacian).
void diffuse_kernel(const KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  const KernelImage& src = k.bindings.texture(0);
  const KernelImage& dst = k.bindings.image(0);
  for (std::uint32_t i = begin; i < end; ++i) {
    const Uint3 g = k.grid.global_id(i);
    const float c = src.read<float>(g.x, g.y, g.z);
    if (g.x == 0 || g.y == 0 || g.z == 0 || g.x + 1 == src.width || g.y + 1 == src.height || g.z + 1 == src.depth) {
      dst.write(g.x, g.y, g.z, c);  // fixed boundary
      continue;
    }
    const float lap = src.read<float>(g.x - 1, g.y, g.z) + src.read<float>(g.x + 1, g.y, g.z) +
                      src.read<float>(g.x, g.y - 1, g.z) + src.read<float>(g.x, g.y + 1, g.z) +
                      src.read<float>(g.x, g.y, g.z - 1) + src.read<float>(g.x, g.y, g.z + 1) - 6.0f * c;
    dst.write(g.x, g.y, g.z, c + 0.125f * lap);
  }
}

}  // namespace

TEST_CASE("A 3-D CPU kernel writes every texel of its dispatch grid exactly once", "[null][rhi]") {
  jobs::JobSystem js({.worker_threads = 1});
  auto dev = create_null_device({.jobs = &js, .kernel_grain = 32});
  const TextureHandle img = *dev->create_texture({.name = "ids", .type = TextureType::tex3d, .format = Format::r32ui,
                                                  .width = 16, .height = 8, .depth_or_layers = 12,
                                                  .usage = TextureUsage::storage});
  const ShaderHandle s = *dev->create_shader({.name = "fill", .compute = {kFill3d, {}}, .cpu_kernel = fill_kernel});
  const PipelineHandle p = *dev->create_compute_pipeline({.name = "fill", .shader = s});
  CommandList cl("fill");
  cl.bind_pipeline(p);
  cl.bind_image(0, img);
  cl.dispatch(16 / 4, 8 / 4, 12 / 4);
  REQUIRE(dev->submit(cl).ok());
  CHECK(dev->dispatch_count() == 1);
  const auto out = as_vector<std::uint32_t>(*dev->read_texture(img));
  std::size_t wrong = 0;
  for (std::uint32_t z = 0; z < 12; ++z)
    for (std::uint32_t y = 0; y < 8; ++y)
      for (std::uint32_t x = 0; x < 16; ++x) wrong += out[(z * 8 + y) * 16 + x] != x + 100u * y + 10000u * z;
  CHECK(wrong == 0);
}

TEST_CASE("With execute_kernels off a dispatch is validated, counted and traced, and its kernel writes nothing", "[null][rhi]") {
  auto run = [](bool execute) {
    auto dev = create_null_device({.execute_kernels = execute});
    const TextureHandle img = *dev->create_texture({.name = "ids", .type = TextureType::tex3d, .format = Format::r32ui,
                                                    .width = 4, .height = 4, .depth_or_layers = 4,
                                                    .usage = TextureUsage::storage});
    const ShaderHandle s = *dev->create_shader({.name = "fill", .compute = {kFill3d, {}}, .cpu_kernel = fill_kernel});
    const PipelineHandle p = *dev->create_compute_pipeline({.name = "fill", .shader = s});
    CommandList cl("fill");
    cl.bind_pipeline(p);
    cl.bind_image(0, img);
    cl.dispatch(1, 1, 1);
    REQUIRE(dev->submit(cl).ok());
    CHECK(dev->dispatch_count() == 1);
    CHECK(dev->trace().find("dispatch 1x1x1") != std::string_view::npos);
    const auto out = as_vector<std::uint32_t>(*dev->read_texture(img));
    return out[(3 * 4 + 3) * 4 + 3];  // the last texel: 3 + 300 + 30000 once the kernel ran
  };
  CHECK(run(true) == 30303u);
  CHECK(run(false) == 0u);
}

TEST_CASE("KernelGrid splits flat ids into group and local ids", "[null][rhi]") {
  KernelGrid g{{3, 2, 1}, {4, 2, 2}, {12, 4, 2}, 96};
  // flat = x + 12 * (y + 4 * z): flat 61 -> x = 1, y = 1, z = 1.
  CHECK(g.global_id(61) == Uint3{1, 1, 1});
  CHECK(g.group_id(61) == Uint3{0, 0, 0});
  CHECK(g.local_id(61) == Uint3{1, 1, 1});
  // flat 95 is the last invocation (11, 3, 1): group (2, 1, 0), local (3, 1, 1).
  CHECK(g.global_id(95) == Uint3{11, 3, 1});
  CHECK(g.group_id(95) == Uint3{2, 1, 0});
  CHECK(g.local_id(95) == Uint3{3, 1, 1});
}

TEST_CASE("Diffusion of a linear field keeps it fixed; a point source spreads with conserved total", "[null][rhi]") {
  // The 6-neighbour Laplacian of u = a x + b y + c z is exactly 0, so a Jacobi step leaves a
  // linear field unchanged. With small dyadic values every float operation is exact, so the
  // comparison is exact. For a single interior spike of 1 (far from the boundary), one step
  // gives 1 - 6/8 at the centre and 1/8 at each neighbour: the sum stays 1.
  jobs::JobSystem js({.worker_threads = 1});
  auto dev = create_null_device({.jobs = &js});
  constexpr std::uint32_t n = 8;
  const TextureDesc vol{.type = TextureType::tex3d, .format = Format::r32f, .width = n, .height = n,
                        .depth_or_layers = n, .usage = TextureUsage::sampled | TextureUsage::storage};
  TextureDesc a_desc = vol, b_desc = vol;
  a_desc.name = "a";
  b_desc.name = "b";
  const TextureHandle a = *dev->create_texture(a_desc);
  const TextureHandle b = *dev->create_texture(b_desc);
  const SamplerHandle smp = *dev->create_sampler({.min_filter = Filter::nearest, .mag_filter = Filter::nearest});
  const ShaderHandle s = *dev->create_shader(
      {.name = "diffuse", .compute = {kFill3d, {}}, .cpu_kernel = diffuse_kernel});
  const PipelineHandle p = *dev->create_compute_pipeline({.name = "diffuse", .shader = s});
  auto step = [&] {
    CommandList cl("diffuse");
    cl.barrier(BarrierFlags::image);  // this step's stores into b follow the previous step's
    cl.bind_pipeline(p);
    cl.bind_texture(0, a, smp);
    cl.bind_image(0, b);
    cl.dispatch(n / 4, n / 4, n / 4);
    REQUIRE(dev->submit(cl).ok());
    return as_vector<float>(*dev->read_texture(b));
  };

  std::vector<float> linear(n * n * n);
  for (std::uint32_t z = 0; z < n; ++z)
    for (std::uint32_t y = 0; y < n; ++y)
      for (std::uint32_t x = 0; x < n; ++x)
        linear[(z * n + y) * n + x] = 0.5f * static_cast<float>(x) - 2.0f * static_cast<float>(y) + 0.25f * static_cast<float>(z);
  REQUIRE(dev->update_texture(a, {}, bytes_of(linear)).ok());
  CHECK(step() == linear);

  std::vector<float> spike(n * n * n, 0.0f);
  const auto at = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) { return (z * n + y) * n + x; };
  spike[at(4, 4, 4)] = 1.0f;
  REQUIRE(dev->update_texture(a, {}, bytes_of(spike)).ok());
  const auto out = step();
  CHECK(out[at(4, 4, 4)] == 0.25f);
  CHECK(out[at(3, 4, 4)] == 0.125f);
  CHECK(out[at(4, 4, 5)] == 0.125f);
  CHECK(out[at(2, 4, 4)] == 0.0f);
  double total = 0.0;
  for (float v : out) total += v;
  CHECK(total == 1.0);
}

TEST_CASE("A kernel reads pushed uniforms and bound uniform buffers", "[null][rhi]") {
  auto dev = create_null_device({});
  struct Params {
    std::uint32_t mul, add;
  };
  const BufferHandle out = *dev->create_buffer({.name = "out", .size = 64 * 4, .usage = BufferUsage::storage});
  const std::vector<std::uint32_t> base = {1000};
  const BufferHandle ubo = *dev->create_buffer(
      {.name = "ubo", .size = 4, .usage = BufferUsage::uniform, .initial_data = bytes_of(base)});
  const ShaderHandle s = *dev->create_shader(
      {.name = "affine",
       .compute = {"#version 450 core\nlayout(local_size_x = 64) in;\nvoid main() {}\n", {}},
       .cpu_kernel = [](const KernelContext& k, std::uint32_t b, std::uint32_t e) {
         const auto p = k.bindings.uniform<Params>(0);
         const auto c = k.bindings.uniform<std::uint32_t>(1);
         auto o = k.bindings.storage<std::uint32_t>(0);
         for (std::uint32_t i = b; i < e; ++i) o[i] = i * p.mul + p.add + c;
       }});
  const PipelineHandle p = *dev->create_compute_pipeline({.shader = s});
  CommandList cl("affine");
  cl.bind_pipeline(p);
  cl.bind_storage_buffer(0, out);
  cl.push_uniforms(0, Params{3, 7});
  cl.bind_uniform_buffer(1, ubo);
  cl.dispatch(1);
  REQUIRE(dev->submit(cl).ok());
  const auto v = as_vector<std::uint32_t>(*dev->read_buffer(out));
  for (std::uint32_t i = 0; i < 64; ++i) CHECK(v[i] == 3 * i + 7 + 1000);
}

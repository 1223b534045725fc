// Null-device host memory: what goes in by upload, command, copy or clear comes back out by readback, byte for byte.
#include <numeric>
#include <vector>

#include "brume/rhi/null/null_device.hpp"
#include "brume/rhi/timer_pool.hpp"
#include "rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using test::as_vector;
using test::bytes_of;

TEST_CASE("Buffer: initial data, immediate update, recorded update and copy round-trip exactly", "[null][rhi]") {
  auto dev = create_null_device({});
  std::vector<std::uint32_t> init(64);
  std::iota(init.begin(), init.end(), 100u);
  const BufferHandle a = *dev->create_buffer(
      {.name = "a", .size = 256, .usage = BufferUsage::storage, .initial_data = bytes_of(init)});
  const BufferHandle b = *dev->create_buffer({.name = "b", .size = 256, .usage = BufferUsage::storage});
  CHECK(as_vector<std::uint32_t>(*dev->read_buffer(a)) == init);
  CHECK(as_vector<std::uint32_t>(*dev->read_buffer(b)) == std::vector<std::uint32_t>(64, 0u));  // zero-filled

  const std::vector<std::uint32_t> patch = {7, 8, 9};
  REQUIRE(dev->update_buffer(a, 8, bytes_of(patch)).ok());
  CommandList cl("copy");
  cl.update_buffer(b, 0, bytes_of(patch));
  cl.copy_buffer(a, 0, b, 128, 64);
  REQUIRE(dev->submit(cl).ok());

  std::vector<std::uint32_t> want_a = init;
  want_a[2] = 7, want_a[3] = 8, want_a[4] = 9;
  CHECK(as_vector<std::uint32_t>(*dev->read_buffer(a)) == want_a);
  std::vector<std::uint32_t> want_b(64, 0u);
  want_b[0] = 7, want_b[1] = 8, want_b[2] = 9;
  for (int i = 0; i < 16; ++i) want_b[32 + i] = want_a[i];
  CHECK(as_vector<std::uint32_t>(*dev->read_buffer(b)) == want_b);
  CHECK(as_vector<std::uint32_t>(*dev->read_buffer(b, 128, 8)) == std::vector<std::uint32_t>{want_a[0], want_a[1]});
}

TEST_CASE("Texture: sub-region upload of a 3-D mip reads back in the documented packing", "[null][rhi]") {
  auto dev = create_null_device({});
  const TextureHandle t = *dev->create_texture({.name = "vol", .type = TextureType::tex3d, .format = Format::r32f,
                                                .width = 8, .height = 4, .depth_or_layers = 4, .mip_levels = 2});
  // Mip 1 is 4x2x2. Write a 2x2x2 box at (1,0,1) with value x + 10y + 100z of the box-local coords.
  std::vector<float> box;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) box.push_back(static_cast<float>(x + 10 * y + 100 * z));
  REQUIRE(dev->update_texture(t, {.mip = 1, .x = 1, .y = 0, .z = 1, .width = 2, .height = 2, .depth = 1},
                              std::span(bytes_of(box)).first(16))
              .ok());
  const auto whole = as_vector<float>(*dev->read_texture(t, {.mip = 1}));
  REQUIRE(whole.size() == 4 * 2 * 2);
  // Packing: index = (z * 2 + y) * 4 + x. The upload covered z = 1, y = 0..1, x = 1..2.
  std::vector<float> want(16, 0.0f);
  want[(1 * 2 + 0) * 4 + 1] = 0, want[(1 * 2 + 0) * 4 + 2] = 1;
  want[(1 * 2 + 1) * 4 + 1] = 10, want[(1 * 2 + 1) * 4 + 2] = 11;
  CHECK(whole == want);
  // Mip 0 was not touched.
  const auto mip0 = as_vector<float>(*dev->read_texture(t));
  CHECK(mip0 == std::vector<float>(8 * 4 * 4, 0.0f));
}

TEST_CASE("Texture copy and render-pass clears land in host memory", "[null][rhi]") {
  auto dev = create_null_device({});
  const TextureHandle src = *dev->create_texture({.name = "src", .format = Format::rgba32f, .width = 4, .height = 4,
                                                  .usage = TextureUsage::render_target | TextureUsage::sampled});
  const TextureHandle dst = *dev->create_texture({.name = "dst", .type = TextureType::tex2d_array,
                                                  .format = Format::rgba32f, .width = 8, .height = 8,
                                                  .depth_or_layers = 3});
  const TextureHandle depth = *dev->create_texture(
      {.name = "z", .format = Format::depth24, .width = 4, .height = 4, .usage = TextureUsage::render_target});
  FramebufferDesc fd{.name = "fb"};
  fd.colors[0] = {src};
  fd.depth = {depth};
  const FramebufferHandle fb = *dev->create_framebuffer(fd);
  CommandList cl("clear+copy");
  RenderPassDesc pass{.framebuffer = fb, .depth_op = LoadOp::clear, .clear_depth = 0.75f};
  pass.colors[0] = {LoadOp::clear, {0.5f, -1.0f, 2.0f, 1.0f}};  // float targets are not clamped
  cl.begin_render_pass(pass);
  cl.end_render_pass();
  cl.copy_texture(src, {.x = 1, .y = 1, .width = 2, .height = 2}, dst, 0, 5, 6, 2);
  REQUIRE(dev->submit(cl).ok());

  const auto s = as_vector<float>(*dev->read_texture(src));
  for (std::size_t i = 0; i < 16; ++i) {
    CHECK(s[4 * i + 0] == 0.5f);
    CHECK(s[4 * i + 1] == -1.0f);
    CHECK(s[4 * i + 2] == 2.0f);
    CHECK(s[4 * i + 3] == 1.0f);
  }
  CHECK(as_vector<float>(*dev->read_texture(depth)) == std::vector<float>(16, 0.75f));
  const auto layer2 = as_vector<float>(*dev->read_texture(dst, {.z = 2, .depth = 1}));
  for (std::uint32_t y = 0; y < 8; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) {
      const bool inside = x >= 5 && x < 7 && y >= 6 && y < 8;
      CHECK(layer2[(y * 8 + x) * 4 + 0] == (inside ? 0.5f : 0.0f));
    }
  const auto layer1 = as_vector<float>(*dev->read_texture(dst, {.z = 1, .depth = 1}));
  CHECK(layer1 == std::vector<float>(8 * 8 * 4, 0.0f));
}

TEST_CASE("Timers on the null device report zero GPU time once submitted", "[null][rhi]") {
  auto dev = create_null_device({});
  const TimerHandle t = *dev->create_timer("pass");
  CommandList cl("timed");
  cl.begin_timer(t);
  cl.end_timer(t);
  REQUIRE(dev->submit(cl).ok());
  auto r = dev->timer_result(t);
  REQUIRE(r.ok());
  REQUIRE(r->has_value());
  CHECK(**r == 0u);
}

TEST_CASE("TimerPool: frames of pass timers, recycled after read, errors for misuse", "[null][rhi]") {
  auto dev = create_null_device({});
  TimerPool pool(*dev);
  // Two frames in flight with 3 passes each need 6 timers; after both are read, a third frame
  // reuses them (no new timer).
  for (std::uint64_t frame : {10u, 11u})
    for (std::uint32_t p = 0; p < 3; ++p) {
      REQUIRE(pool.begin(frame, p).ok());
      REQUIRE(pool.end(frame, p).ok());
    }
  CHECK(pool.timers_created() == 6);
  std::vector<double> ms(3, -1.0);
  auto r = pool.read(10, ms);
  REQUIRE(r.ok());
  CHECK(*r);
  CHECK(ms == std::vector<double>(3, 0.0));  // the null device has no GPU time
  REQUIRE(pool.read(11, ms).ok());
  CHECK(pool.frames_pending() == 0);
  for (std::uint32_t p = 0; p < 3; ++p) {
    REQUIRE(pool.begin(12, p).ok());
    REQUIRE(pool.end(12, p).ok());
  }
  CHECK(pool.timers_created() == 6);
  CHECK(test::code_of(pool.end(12, 7)) == ErrorCode::cmd_timer_state);
  CHECK(test::code_of(pool.read(99, ms)) == ErrorCode::cmd_timer_state);
  REQUIRE(pool.begin(13, 0).ok());  // begun, never ended: read reports it instead of a stale value
  CHECK(test::code_of(pool.read(13, ms)) == ErrorCode::cmd_timer_state);
}

TEST_CASE("TimerPool reports unsupported when the device has no timer queries", "[null][rhi]") {
  auto dev = create_null_device({.capabilities = {.timer_queries = false}});
  TimerPool pool(*dev);
  CHECK(test::code_of(pool.begin(0, 0)) == ErrorCode::unsupported);
}

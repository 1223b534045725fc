// Missing barriers are validation errors: a shader store (storage image or storage buffer) is seen
// by a later command only after a barrier whose flags cover that command's kind of access.
//
// The facts checked are GL's memory-barrier rules (glMemoryBarrier, GL 4.5 section 7.13.2) as the
// RHI's BarrierFlags name them: for every kind of access and every single flag, exactly the
// matching flag makes the store visible; the rule holds across command lists because the state
// lives on the device; a rejected list changes nothing; read-only bindings store nothing.
#include <array>
#include <string>

#include "brume/rhi/null/null_device.hpp"
#include "rhi_test_util.hpp"

using namespace brume;
using namespace brume::rhi;
using namespace brume::rhi::test;

namespace {

constexpr std::string_view kCompute = "#version 450 core\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
constexpr std::string_view kVertex = "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n";
constexpr std::string_view kFragment = "#version 450 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n";

// Stores 7 into every texel's red channel of image 0 and into the first word of storage buffer 0.
void store_kernel(const KernelContext& k, std::uint32_t begin, std::uint32_t end) {
  for (std::uint32_t i = begin; i < end; ++i) {
    if (k.bindings.images[0].bound())
      for (std::uint32_t y = 0; y < k.bindings.images[0].height; ++y)
        for (std::uint32_t x = 0; x < k.bindings.images[0].width; ++x)
          k.bindings.images[0].store(x, y, 0, {7.0f, 0.0f, 0.0f, 1.0f});
    if (!k.bindings.storage_buffers[0].empty()) k.bindings.storage<std::uint32_t>(0)[0] = 7u;
  }
}
void noop_kernel(const KernelContext&, std::uint32_t, std::uint32_t) {}

// The single flags, each the one barrier bit of one kind of access.
constexpr std::array kFlags = {BarrierFlags::storage_buffer, BarrierFlags::image,       BarrierFlags::texture_fetch,
                               BarrierFlags::uniform,        BarrierFlags::vertex_index, BarrierFlags::framebuffer,
                               BarrierFlags::transfer};

struct Fixture {
  std::unique_ptr<NullDevice> dev = create_null_device();
  TextureHandle stored, other, rt;
  BufferHandle buf, buf_copy;
  SamplerHandle smp;
  PipelineHandle store_pipe, read_pipe, gpipe, gpipe_vb;
  FramebufferHandle fb_stored, fb_rt;

  Fixture() {
    stored = *dev->create_texture({.name = "stored", .format = Format::rgba32f, .width = 4, .height = 4,
                                   .usage = TextureUsage::storage | TextureUsage::sampled |
                                            TextureUsage::render_target});
    other = *dev->create_texture({.name = "other", .format = Format::rgba32f, .width = 4, .height = 4,
                                  .usage = TextureUsage::sampled | TextureUsage::storage});
    rt = *dev->create_texture({.name = "rt", .format = Format::rgba8, .width = 4, .height = 4,
                               .usage = TextureUsage::render_target});
    buf = *dev->create_buffer({.name = "buf", .size = 256,
                               .usage = BufferUsage::storage | BufferUsage::uniform | BufferUsage::vertex |
                                        BufferUsage::index});
    buf_copy = *dev->create_buffer({.name = "buf_copy", .size = 256, .usage = BufferUsage::storage});
    smp = *dev->create_sampler({.name = "nearest", .min_filter = Filter::nearest, .mag_filter = Filter::nearest});
    const ShaderHandle cs = *dev->create_shader({.name = "store", .compute = {kCompute, {}}, .cpu_kernel = store_kernel});
    const ShaderHandle rs = *dev->create_shader({.name = "read", .compute = {kCompute, {}}, .cpu_kernel = noop_kernel});
    store_pipe = *dev->create_compute_pipeline({.name = "store", .shader = cs});
    read_pipe = *dev->create_compute_pipeline({.name = "read", .shader = rs});
    const ShaderHandle gfx = *dev->create_shader({.name = "gfx", .vertex = {kVertex, {}}, .fragment = {kFragment, {}}});
    gpipe = *dev->create_graphics_pipeline({.name = "gpipe", .shader = gfx});
    GraphicsPipelineDesc vb{.name = "gpipe_vb", .shader = gfx};
    vb.vertex_layout.attributes[0] = {VertexFormat::float4, 0, 0};
    vb.vertex_layout.buffers[0] = {16, false};
    gpipe_vb = *dev->create_graphics_pipeline(vb);
    FramebufferDesc a{.name = "fb_stored"};
    a.colors[0] = {stored};
    fb_stored = *dev->create_framebuffer(a);
    FramebufferDesc b{.name = "fb_rt"};
    b.colors[0] = {rt};
    fb_rt = *dev->create_framebuffer(b);
  }

  // A dispatch that stores into `stored` (image) and `buf` (storage buffer).
  CommandList store_list(std::string_view name = "writer") const {
    CommandList cl(name);
    cl.bind_pipeline(store_pipe);
    cl.bind_image(0, stored, 0, StorageAccess::write_only);
    cl.bind_storage_buffer(0, buf);
    cl.dispatch(1);
    return cl;
  }
};

// One kind of later access to what store_list wrote, and the flag GL requires for it.
struct Access {
  std::string_view name;
  BarrierFlags needs;
  void (*record)(const Fixture&, CommandList&);
};

const std::array kAccesses = {
    Access{"sampling in a dispatch", BarrierFlags::texture_fetch,
           [](const Fixture& f, CommandList& cl) {
             cl.bind_pipeline(f.read_pipe);
             cl.bind_texture(0, f.stored, f.smp);
             cl.dispatch(1);
           }},
    Access{"sampling in a draw", BarrierFlags::texture_fetch,
           [](const Fixture& f, CommandList& cl) {
             cl.begin_render_pass({.framebuffer = f.fb_rt});
             cl.bind_pipeline(f.gpipe);
             cl.bind_texture(0, f.stored, f.smp);
             cl.draw(3);
             cl.end_render_pass();
           }},
    Access{"image load in a dispatch", BarrierFlags::image,
           [](const Fixture& f, CommandList& cl) {
             cl.bind_pipeline(f.read_pipe);
             cl.bind_image(0, f.stored, 0, StorageAccess::read_only);
             cl.dispatch(1);
           }},
    Access{"storage-buffer read in a dispatch", BarrierFlags::storage_buffer,
           [](const Fixture& f, CommandList& cl) {
             cl.bind_pipeline(f.read_pipe);
             cl.bind_storage_buffer(0, f.buf, 0, 0, StorageAccess::read_only);
             cl.dispatch(1);
           }},
    Access{"uniform read in a dispatch", BarrierFlags::uniform,
           [](const Fixture& f, CommandList& cl) {
             cl.bind_pipeline(f.read_pipe);
             cl.bind_uniform_buffer(0, f.buf);
             cl.dispatch(1);
           }},
    Access{"vertex fetch in a draw", BarrierFlags::vertex_index,
           [](const Fixture& f, CommandList& cl) {
             cl.begin_render_pass({.framebuffer = f.fb_rt});
             cl.bind_pipeline(f.gpipe_vb);
             cl.bind_vertex_buffer(0, f.buf);
             cl.draw(3);
             cl.end_render_pass();
           }},
    Access{"index fetch in a draw", BarrierFlags::vertex_index,
           [](const Fixture& f, CommandList& cl) {
             cl.begin_render_pass({.framebuffer = f.fb_rt});
             cl.bind_pipeline(f.gpipe);
             cl.bind_index_buffer(f.buf, IndexType::uint32);
             cl.draw_indexed(3);
             cl.end_render_pass();
           }},
    Access{"render-target use", BarrierFlags::framebuffer,
           [](const Fixture& f, CommandList& cl) {
             cl.begin_render_pass({.framebuffer = f.fb_stored});
             cl.end_render_pass();
           }},
    Access{"buffer copy source", BarrierFlags::transfer,
           [](const Fixture& f, CommandList& cl) { cl.copy_buffer(f.buf, 0, f.buf_copy, 0, 16); }},
    Access{"buffer copy destination", BarrierFlags::transfer,
           [](const Fixture& f, CommandList& cl) { cl.copy_buffer(f.buf_copy, 0, f.buf, 0, 16); }},
    Access{"buffer update", BarrierFlags::transfer,
           [](const Fixture& f, CommandList& cl) {
             const std::array<std::byte, 4> four{};
             cl.update_buffer(f.buf, 0, four);
           }},
    Access{"texture copy source", BarrierFlags::transfer,
           [](const Fixture& f, CommandList& cl) { cl.copy_texture(f.stored, {}, f.other); }},
    Access{"texture copy destination", BarrierFlags::transfer,
           [](const Fixture& f, CommandList& cl) { cl.copy_texture(f.other, {}, f.stored); }},
};

ErrorCode store_then(Fixture& f, const Access& a, BarrierFlags barrier) {
  REQUIRE(f.dev->submit(f.store_list()).ok());
  CommandList cl("reader");
  if (any(barrier)) cl.barrier(barrier);
  a.record(f, cl);
  return code_of(f.dev->submit(cl));
}

}  // namespace

BRUME_RHI_ERROR_TEST(missing_barrier, "missing_barrier: every access after a shader store needs its own barrier flag",
                     "[null][rhi]") {
  for (const Access& a : kAccesses) {
    INFO(a.name);
    {
      Fixture f;
      CHECK(store_then(f, a, BarrierFlags::none) == ErrorCode::missing_barrier);
    }
    for (BarrierFlags flag : kFlags) {
      INFO("barrier " << static_cast<std::uint32_t>(flag));
      Fixture f;
      const ErrorCode expected = flag == a.needs ? ErrorCode{0} : ErrorCode::missing_barrier;
      CHECK(store_then(f, a, flag) == expected);
    }
    Fixture f;
    CHECK(store_then(f, a, BarrierFlags::all) == ErrorCode{0});
  }
}

TEST_CASE("missing_barrier names the resource, the storing list and command, and the access", "[null][rhi]") {
  Fixture f;
  REQUIRE(f.dev->submit(f.store_list("lpv-inject")).ok());
  CommandList cl("lpv-resolve");
  cl.bind_pipeline(f.read_pipe);
  cl.bind_texture(2, f.stored, f.smp);
  cl.dispatch(1);
  const Status s = f.dev->submit(cl);
  REQUIRE(!s.ok());
  CHECK(s.error().message ==
        "lpv-resolve[2] dispatch: texture sampling of texture 'stored' (texture slot 2) does not see the store by "
        "'lpv-inject'[3] dispatch; needs barrier(texture_fetch) in between [rhi.missing_barrier]");
}

TEST_CASE("compute -> compute through an image: a barrier with image in an earlier list counts", "[null][rhi]") {
  Fixture f;
  CommandList writer = f.store_list();
  writer.barrier(BarrierFlags::image);
  REQUIRE(f.dev->submit(writer).ok());
  CommandList reader("reader");
  reader.bind_pipeline(f.read_pipe);
  reader.bind_image(0, f.stored, 0, StorageAccess::read_only);
  reader.dispatch(1);
  CHECK(code_of(f.dev->submit(reader)) == ErrorCode{0});
  // The barrier covered image access only: sampling still needs its own flag.
  CommandList sampler("sampler");
  sampler.bind_pipeline(f.read_pipe);
  sampler.bind_texture(0, f.stored, f.smp);
  sampler.dispatch(1);
  CHECK(code_of(f.dev->submit(sampler)) == ErrorCode::missing_barrier);
}

TEST_CASE("A store after a barrier needs a new barrier; the same list's barrier between store and use counts",
          "[null][rhi]") {
  Fixture f;
  CommandList cl = f.store_list();
  cl.barrier(BarrierFlags::all);
  cl.bind_image(0, f.stored, 0, StorageAccess::write_only);
  cl.dispatch(1);  // stores again
  cl.bind_texture(0, f.stored, f.smp);
  cl.dispatch(1);  // samples (and stores: image 0 is still bound write-only)
  CHECK(code_of(f.dev->submit(cl)) == ErrorCode::missing_barrier);

  CommandList ok("ok");
  ok.bind_pipeline(f.store_pipe);
  ok.bind_image(0, f.stored, 0, StorageAccess::write_only);
  ok.dispatch(1);
  ok.barrier(BarrierFlags::texture_fetch);
  ok.bind_pipeline(f.read_pipe);
  ok.bind_image(0, f.other, 0, StorageAccess::read_only);  // replaces the store binding
  ok.bind_texture(0, f.stored, f.smp);
  ok.dispatch(1);
  CHECK(code_of(f.dev->submit(ok)) == ErrorCode{0});
}

TEST_CASE("A binding left in place is used by every later dispatch of the list", "[null][rhi]") {
  // No shader reflection: the RHI cannot know the second shader ignores image slot 0, so the
  // store binding still in place is an image access that the texture_fetch barrier does not cover.
  Fixture f;
  CommandList cl("leftover");
  cl.bind_pipeline(f.store_pipe);
  cl.bind_image(0, f.stored, 0, StorageAccess::write_only);
  cl.dispatch(1);
  cl.barrier(BarrierFlags::texture_fetch);
  cl.bind_pipeline(f.read_pipe);
  cl.bind_texture(0, f.stored, f.smp);
  cl.dispatch(1);
  const Status s = f.dev->submit(cl);
  REQUIRE(!s.ok());
  CHECK(s.error().message.find("(image slot 0)") != std::string::npos);
}

TEST_CASE("Draws store through storage bindings made inside their pass, not through earlier ones", "[null][rhi]") {
  Fixture f;
  CommandList cl("frame");
  cl.bind_pipeline(f.store_pipe);
  cl.bind_storage_buffer(0, f.buf);
  cl.dispatch(1);
  cl.barrier(BarrierFlags::storage_buffer | BarrierFlags::image);
  cl.begin_render_pass({.framebuffer = f.fb_rt});
  cl.bind_pipeline(f.gpipe);
  cl.draw(3);  // uses buf (storage_buffer flag given), does not store through it
  cl.end_render_pass();
  REQUIRE(code_of(f.dev->submit(cl)) == ErrorCode{0});
  // The dispatch's store is behind the storage_buffer barrier; a store by the draw would not be.
  CommandList next("next");
  next.bind_pipeline(f.read_pipe);
  next.bind_storage_buffer(0, f.buf, 0, 0, StorageAccess::read_only);
  next.dispatch(1);
  CHECK(code_of(f.dev->submit(next)) == ErrorCode{0});
  // The same draw with the binding made inside the pass does store.
  CommandList inside("inside");
  inside.begin_render_pass({.framebuffer = f.fb_rt});
  inside.bind_pipeline(f.gpipe);
  inside.bind_storage_buffer(0, f.buf);
  inside.draw(3);
  inside.end_render_pass();
  REQUIRE(code_of(f.dev->submit(inside)) == ErrorCode{0});
  CHECK(code_of(f.dev->submit(next)) == ErrorCode::missing_barrier);
}

TEST_CASE("A rejected list leaves the barrier state as it was", "[null][rhi]") {
  Fixture f;
  REQUIRE(f.dev->submit(f.store_list()).ok());
  CommandList bad("bad");
  bad.barrier(BarrierFlags::all);
  bad.bind_pipeline(f.read_pipe);
  bad.dispatch(0);  // cmd_dispatch_size: the barrier before it must not count either
  CHECK(code_of(f.dev->submit(bad)) == ErrorCode::cmd_dispatch_size);
  CommandList use("use");
  use.copy_buffer(f.buf, 0, f.buf_copy, 0, 16);
  CHECK(code_of(f.dev->submit(use)) == ErrorCode::missing_barrier);
}

TEST_CASE("Read-only storage bindings store nothing; read-write and write-only ones do", "[null][rhi]") {
  const auto bind_and_dispatch = [](Fixture& f, StorageAccess access) {
    CommandList cl("reads");
    cl.bind_pipeline(f.read_pipe);
    cl.bind_storage_buffer(0, f.buf, 0, 0, access);
    cl.bind_image(0, f.other, 0, access);
    cl.dispatch(1);
    REQUIRE(f.dev->submit(cl).ok());
    CommandList use("use");
    use.copy_buffer(f.buf, 0, f.buf_copy, 0, 16);
    use.copy_texture(f.other, {}, f.stored);
    return code_of(f.dev->submit(use));
  };
  {
    Fixture f;
    CHECK(bind_and_dispatch(f, StorageAccess::read_only) == ErrorCode{0});
  }
  {
    Fixture f;
    CHECK(bind_and_dispatch(f, StorageAccess::read_write) == ErrorCode::missing_barrier);
  }
  {
    Fixture f;
    CHECK(bind_and_dispatch(f, StorageAccess::write_only) == ErrorCode::missing_barrier);
  }
}

TEST_CASE("A draw with a writable image bound stores through it (fragment-stage image stores)", "[null][rhi]") {
  Fixture f;
  CommandList draw("draw");
  draw.begin_render_pass({.framebuffer = f.fb_rt});
  draw.bind_pipeline(f.gpipe);
  draw.bind_image(0, f.other, 0, StorageAccess::read_write);
  draw.draw(3);
  draw.end_render_pass();
  REQUIRE(f.dev->submit(draw).ok());
  CommandList sample("sample");
  sample.bind_pipeline(f.read_pipe);
  sample.bind_texture(0, f.other, f.smp);
  sample.dispatch(1);
  CHECK(code_of(f.dev->submit(sample)) == ErrorCode::missing_barrier);
  CommandList fixed("fixed");
  fixed.barrier(BarrierFlags::texture_fetch);
  CHECK(f.dev->submit(fixed).ok());
  CHECK(code_of(f.dev->submit(sample)) == ErrorCode{0});
}

TEST_CASE("Readbacks and immediate transfers need no barrier: the device orders them after submitted lists",
          "[null][rhi]") {
  // Device::read_buffer/read_texture/update_* are documented as ordered after every submitted
  // list (the GL device issues the barrier itself), so the store is visible without one.
  Fixture f;
  REQUIRE(f.dev->submit(f.store_list()).ok());
  const auto words = as_vector<std::uint32_t>(*f.dev->read_buffer(f.buf, 0, 4));
  CHECK(words == std::vector<std::uint32_t>{7u});
  const auto texels = as_vector<float>(*f.dev->read_texture(f.stored, {.width = 1, .height = 1}));
  CHECK(texels == std::vector<float>{7.0f, 0.0f, 0.0f, 1.0f});
  const std::array<std::byte, 4> four{};
  CHECK(f.dev->update_buffer(f.buf, 0, four).ok());
}

TEST_CASE("Destroying a stored-to resource forgets its store; the slot's next occupant starts clean", "[null][rhi]") {
  Fixture f;
  REQUIRE(f.dev->submit(f.store_list()).ok());
  REQUIRE(f.dev->destroy(f.buf).ok());
  const BufferHandle fresh = *f.dev->create_buffer({.name = "fresh", .size = 256, .usage = BufferUsage::storage});
  REQUIRE(fresh.index == f.buf.index);  // the slot is reused
  CommandList use("use");
  use.copy_buffer(fresh, 0, f.buf_copy, 0, 16);
  CHECK(code_of(f.dev->submit(use)) == ErrorCode{0});
}

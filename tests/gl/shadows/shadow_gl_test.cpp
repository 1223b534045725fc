// Shadow maps on llvmpipe: GL's depth comparison vs rhi::sample_compare, GL maps vs the null device's, GLSL lookup vs ray casting.
//
// Tolerances, and why:
//  * Comparison filtering: the definition (GL 4.5 8.23.1) leaves the linear blend's precision to
//    the implementation; llvmpipe weighs in float like sample_compare, so results agree to a few
//    float ulps (bound 1e-5); nearest is exact (0 or 1, references never equal a stored depth).
//  * Map texels: both rasterisers snap to 1/256 pixel with a top-left rule but compute window
//    positions in different float order, so a texel centre within ~1/256 texel of a silhouette
//    may be covered by the other triangle there: such texels are counted, must lie on a
//    silhouette (window depth is affine across a plane, so a second difference above 1e-4 within
//    the texel's 3x3 neighbourhood, in either map, marks one) and stay under 1% of the covered
//    texels. Elsewhere depth agrees to 1e-5 (float interpolation order, measured below).
//  * Visibility: the GLSL lookup on GL's maps, thresholded at 1/2, against the ray cast: as the
//    null suite, mismatches only within 3 texels of a shadow edge, under 3% of the receivers.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/render/shader_bindings.h"
#include "brume/rhi/cpu_sampling.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/shadow_test/probe_shaders.hpp"
#include "shadow_test_scene.hpp"

using namespace brume;
using namespace brume::shadow_test;

namespace {

template <class T>
std::span<const std::byte> bytes_of(const std::vector<T>& v) {
  return std::as_bytes(std::span<const T>(v));
}

// Runs `comp` (one of the probe shaders) over `count` items with the depth array and optional
// records bound, returning the floats it wrote.
std::vector<float> run_probe(rhi::Device& dev, rhi::StageSource comp, std::span<const std::byte> inputs,
                             std::uint32_t count, const std::vector<float>& depth, std::uint32_t size,
                             std::uint32_t layers, std::span<const std::byte> records, int shadow_index,
                             const rhi::SamplerDesc& sampler_desc) {
  auto tex = dev.create_texture({.name = "probe-maps",
                                 .type = rhi::TextureType::tex2d_array,
                                 .format = rhi::Format::depth32f,
                                 .width = size,
                                 .height = size,
                                 .depth_or_layers = layers,
                                 .usage = rhi::TextureUsage::sampled});
  REQUIRE(tex.ok());
  REQUIRE(dev.update_texture(*tex, {}, bytes_of(depth)).ok());
  auto in = dev.create_buffer({.name = "probe-in", .size = inputs.size(), .usage = rhi::BufferUsage::storage, .initial_data = inputs});
  REQUIRE(in.ok());
  auto out = dev.create_buffer({.name = "probe-out", .size = count * sizeof(float), .usage = rhi::BufferUsage::storage});
  REQUIRE(out.ok());
  const std::vector<std::byte> one_record(sizeof(render::ShadowRecord));
  const std::span<const std::byte> rec = records.empty() ? std::span<const std::byte>(one_record) : records;
  auto recs = dev.create_buffer({.name = "probe-records", .size = rec.size(), .usage = rhi::BufferUsage::storage, .initial_data = rec});
  REQUIRE(recs.ok());
  auto samp = dev.create_sampler(sampler_desc);
  REQUIRE(samp.ok());
  auto sh = dev.create_shader({.name = "shadow-probe", .compute = comp});
  INFO((sh.ok() ? std::string() : sh.error().message));
  REQUIRE(sh.ok());
  auto pipe = dev.create_compute_pipeline({.name = "shadow-probe", .shader = *sh});
  REQUIRE(pipe.ok());
  rhi::CommandList cl("shadow-probe");
  cl.bind_pipeline(*pipe);
  cl.bind_storage_buffer(0, *in, 0, 0, rhi::StorageAccess::read_only);
  cl.bind_storage_buffer(1, *out, 0, 0, rhi::StorageAccess::write_only);
  cl.bind_storage_buffer(BRUME_SSBO_SHADOW_RECORDS, *recs, 0, 0, rhi::StorageAccess::read_only);
  cl.bind_texture(BRUME_TEX_SHADOW_MAPS, *tex, *samp);
  cl.push_uniforms(BRUME_UBO_PASS, glm::ivec4(static_cast<int>(count), shadow_index, 0, 0));
  cl.dispatch((count + 63) / 64);
  cl.barrier(rhi::BarrierFlags::transfer);
  const Status st = dev.submit(cl);
  INFO((st.ok() ? std::string() : st.error().message));
  REQUIRE(st.ok());
  auto bytes = dev.read_buffer(*out);
  REQUIRE(bytes.ok());
  std::vector<float> r(count);
  std::memcpy(r.data(), bytes->data(), count * sizeof(float));
  (void)dev.destroy(*pipe);
  (void)dev.destroy(*sh);
  (void)dev.destroy(*samp);
  (void)dev.destroy(*recs);
  (void)dev.destroy(*out);
  (void)dev.destroy(*in);
  (void)dev.destroy(*tex);
  return r;
}

rhi::StageSource stage(std::string_view s, std::span<const std::string_view> files) { return {s, files}; }

struct GlRig {
  std::unique_ptr<rhi::Device> gl;
  jobs::JobSystem jobs{{.worker_threads = 2}};
  std::unique_ptr<rhi::Device> null;
  scene::SceneData data = scene_data();
  render::GpuScene gl_scene, null_scene;
  GlRig() {
    auto d = rhi::create_gl_device({});
    REQUIRE(d.ok());
    gl = std::move(*d);
    null = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
    REQUIRE(gl_scene.upload(*gl, data).ok());
    REQUIRE(null_scene.upload(*null, data).ok());
  }
  ~GlRig() {
    gl_scene.release(*gl);
    null_scene.release(*null);
  }
};

struct Case {
  const char* name;
  render::FrameView view;
};
std::vector<Case> light_cases() {
  std::vector<Case> cases;
  cases.push_back({"point", frame_view()});
  add_point(cases.back().view, {1.0f, 5.0f, 1.5f}, 512);
  cases.push_back({"spot", frame_view()});
  add_spot(cases.back().view, {-2.0f, 6.0f, 3.0f}, {0.25f, -1.0f, -0.4f}, 0.8f, 512);
  cases.push_back({"wide spot (cube)", frame_view()});
  add_spot(cases.back().view, {0.5f, 4.0f, -0.5f}, {0.0f, -1.0f, 0.0f}, 1.3f, 256);
  cases.push_back({"directional", frame_view()});
  add_directional(cases.back().view, {0.45f, -1.0f, -0.3f}, 1024);
  // All four at four resolutions in one frame: the smaller faces are tiles of shared layers.
  cases.push_back({"four lights, tiled", frame_view()});
  add_point(cases.back().view, {1.0f, 5.0f, 1.5f}, 256);
  add_spot(cases.back().view, {-2.0f, 6.0f, 3.0f}, {0.25f, -1.0f, -0.4f}, 0.8f, 512);
  add_spot(cases.back().view, {0.5f, 4.0f, -0.5f}, {0.0f, -1.0f, 0.0f}, 1.3f, 128);
  add_directional(cases.back().view, {0.45f, -1.0f, -0.3f}, 1024);
  return cases;
}

}  // namespace

TEST_CASE("llvmpipe's sampler2DArrayShadow equals rhi::sample_compare (nearest and 2x2 linear PCF)", "[gl][shadow]") {
  GlRig rig;
  // A 16x8x3 depth array of random depths; lookups anywhere in and slightly past [0, 1]^2, every
  // layer, references drawn independently (never exactly a stored value).
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f), uv(-0.1f, 1.1f);
  const std::uint32_t w = 16, layers = 3;
  std::vector<float> depth(std::size_t{w} * w * layers);
  for (float& d : depth) d = u01(rng);
  std::vector<glm::vec4> lookups;
  for (int i = 0; i < 4096; ++i)
    lookups.emplace_back(uv(rng), uv(rng), static_cast<float>(i % 3), u01(rng));
  for (const rhi::Filter filter : {rhi::Filter::nearest, rhi::Filter::linear}) {
    const rhi::SamplerDesc sd{.name = "cmp", .min_filter = filter, .mag_filter = filter, .compare = true,
                              .compare_op = rhi::CompareOp::less_equal};
    const std::vector<float> gl = run_probe(*rig.gl, stage(shaders::compare_probe_comp, shaders::compare_probe_comp_files),
                                            bytes_of(lookups), static_cast<std::uint32_t>(lookups.size()), depth, w,
                                            layers, {}, 0, sd);
    const rhi::KernelImage img{rhi::Format::depth32f, w, w, layers,
                               std::as_writable_bytes(std::span(depth))};
    double worst = 0.0;
    for (std::size_t i = 0; i < lookups.size(); ++i) {
      const glm::vec4 l = lookups[i];
      const float cpu = rhi::sample_compare(img, sd, l.x, l.y, static_cast<std::uint32_t>(l.z), l.w);
      worst = std::max(worst, static_cast<double>(std::abs(cpu - gl[i])));
    }
    INFO((filter == rhi::Filter::nearest ? "nearest" : "linear") << ": worst |GL - sample_compare| = " << worst);
    CHECK(worst <= (filter == rhi::Filter::nearest ? 0.0 : 1e-5));
  }
}

TEST_CASE("GL and null-device shadow maps hold the same depths, except texels on silhouettes", "[gl][shadow]") {
  GlRig rig;
  for (Case& c : light_cases()) {
    const ShadowFrame g = render_shadows(*rig.gl, nullptr, rig.gl_scene, c.view);
    const ShadowFrame n = render_shadows(*rig.null, &rig.jobs, rig.null_scene, c.view);
    REQUIRE(g.depth.size() == n.depth.size());
    REQUIRE(!g.depth.empty());
    const auto at = [&](const std::vector<float>& d, std::uint32_t layer, std::int64_t x, std::int64_t y) {
      x = std::clamp<std::int64_t>(x, 0, g.size - 1);
      y = std::clamp<std::int64_t>(y, 0, g.size - 1);
      return d[(std::size_t{layer} * g.size + static_cast<std::size_t>(y)) * g.size + static_cast<std::size_t>(x)];
    };
    std::size_t covered = 0, differing = 0, off_silhouette = 0;
    double worst_interior = 0.0;
    for (std::uint32_t layer = 0; layer < g.layers; ++layer)
      for (std::uint32_t y = 0; y < g.size; ++y)
        for (std::uint32_t x = 0; x < g.size; ++x) {
          const float a = at(g.depth, layer, x, y), b = at(n.depth, layer, x, y);
          covered += (a < 1.0f || b < 1.0f) ? 1 : 0;
          const double diff = std::abs(static_cast<double>(a) - b);
          if (diff <= 1e-5) continue;
          // Window depth is affine in window x, y across one plane, so its second differences
          // vanish inside a surface and not where the texel's neighbours see another one.
          const auto bend = [&](const std::vector<float>& d, std::int64_t cx, std::int64_t cy) {
            return std::max(std::abs(at(d, layer, cx - 1, cy) + at(d, layer, cx + 1, cy) - 2.0f * at(d, layer, cx, cy)),
                            std::abs(at(d, layer, cx, cy - 1) + at(d, layer, cx, cy + 1) - 2.0f * at(d, layer, cx, cy)));
          };
          bool silhouette = false;
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
              silhouette |= std::max(bend(g.depth, x + dx, y + dy), bend(n.depth, x + dx, y + dy)) > 1e-4f;
          if (silhouette) {
            ++differing;
          } else {
            ++off_silhouette;
            worst_interior = std::max(worst_interior, diff);
          }
        }
    INFO(c.name << ": " << covered << " covered texels, " << differing << " differ on silhouettes ("
                << 100.0 * static_cast<double>(differing) / static_cast<double>(std::max<std::size_t>(covered, 1))
                << "%), " << off_silhouette << " elsewhere (worst " << worst_interior << ")");
    CHECK(covered > 1000);
    CHECK(off_silhouette == 0);
    CHECK(static_cast<double>(differing) < 0.01 * static_cast<double>(covered));
    WARN(c.name << ": GL vs null maps: " << differing << " of " << covered << " covered texels differ, all on silhouettes");
  }
}

TEST_CASE("the GLSL lookup on llvmpipe's maps agrees with ray casting, except near shadow edges", "[gl][shadow]") {
  GlRig rig;
  const RayCaster rc(rig.data, frame_view());
  const std::vector<Receiver> rs = receivers();
  std::vector<glm::vec4> probes;
  for (const Receiver& x : rs) {
    probes.emplace_back(x.p, 1.0f);
    probes.emplace_back(x.n, 0.0f);
  }
  for (Case& c : light_cases()) {
    ShadowFrame f = render_shadows(*rig.gl, nullptr, rig.gl_scene, c.view);
    REQUIRE(!f.records.empty());
    for (int k = 0; k < static_cast<int>(f.records.size()); ++k) {
      const std::vector<float> gl =
          run_probe(*rig.gl, stage(shaders::shadow_probe_comp, shaders::shadow_probe_comp_files), bytes_of(probes),
                    static_cast<std::uint32_t>(rs.size()), f.depth, f.size, f.layers, bytes_of(f.records), k,
                    compare_sampler());
      const Agreement a = agreement(f, rc, k, rs, gl, 3.0f);
      // The C++ twin on the same maps: the same formulas, so the same answer up to float rounding
      // where a reference lands within rounding of a stored depth.
      const std::vector<float> cpu = cpu_visibility(f, k, rs);
      std::size_t twin_differs = 0;
      for (std::size_t i = 0; i < rs.size(); ++i) twin_differs += std::abs(gl[i] - cpu[i]) > 1e-4f ? 1 : 0;
      INFO(c.name << " shadow " << k << ": " << a.samples << " receivers, " << a.shadowed << " shadowed by ray cast, " << a.mismatches
                  << " mismatches, " << a.outside_band << " outside the 3-texel edge band; GLSL vs C++ twin differ at "
                  << twin_differs);
      CHECK(a.samples > 5000);
      CHECK(a.shadowed > 200);
      CHECK(a.outside_band == 0);
      CHECK(static_cast<double>(a.mismatches) < 0.03 * static_cast<double>(a.samples));
      CHECK(static_cast<double>(twin_differs) < 0.002 * static_cast<double>(rs.size()));
      WARN(c.name << " shadow " << k << ": GLSL lookup on GL maps: " << a.mismatches << " of " << a.samples
                  << " receivers differ from the ray cast (all within 3 texels of an edge); GLSL vs C++ twin differ at "
                  << twin_differs);
    }
  }
}

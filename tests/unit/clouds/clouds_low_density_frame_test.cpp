// The low-density segments in the frame (clouds.low_density, the cube field): the null device's
// clouds-gather against the CPU gather's per-pixel viewing cubes, a thin conservative cloud in a
// uniform sky (furnace), thread-count independence, a cloud without thin voxels, the parameter.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <catch2/catch.hpp>

#include "brume/clouds/cloud_cube_field.hpp"
#include "brume/clouds/cloud_gather.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "clouds_module_test_frame.hpp"

using namespace brume;
using test::CloudFrame;
using test::CloudFrameSpec;
using test::kCloudH;
using test::kCloudW;

namespace {

std::size_t at(std::uint32_t x, std::uint32_t y, std::size_t c) { return (std::size_t{y} * kCloudW + x) * 4 + c; }

clouds::CloudsModuleDesc with_segments(bool on) {
  clouds::CloudsModuleDesc d;
  d.low_density = on;
  return d;
}

}  // namespace

TEST_CASE("Low-density frame: the null clouds-gather against the CPU gather's per-pixel viewing cubes", "[clouds][module]") {
  // The reference is the CPU gather's own low-density path (gather_ray with segment_convolutions
  // and segment_source: a 2 x 2-ray cube rendered at every segment's centre, 12 x 12 phase
  // quadrature, the Poisson orders to the tail) on every 8th pixel, red channel, the sky behind
  // from the frame without the cloud. The frame's field (the module's defaults): probes every 2
  // voxels, 1 x 1 rays per bin, SH to band 4, interpolated. Also the frame without the segments, against the same
  // reference: what the segments bring.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const CloudFrameSpec spec;  // the soft sphere: dense core, thin rims
  CloudFrame on(*device, jobs, spec, true, with_segments(true));
  CloudFrame off(*device, jobs, spec, true, with_segments(false));
  CloudFrameSpec clear = spec;
  clear.cloud = false;
  CloudFrame sky_only(*device, jobs, clear, false);
  const std::vector<float> a = on.render_baked();
  const std::vector<float> b = off.render_baked();
  const std::vector<float> sky = sky_only.render();
  const auto bake = on.module().current_bake();
  REQUIRE(bake != nullptr);
  REQUIRE_FALSE(bake->cube_field.empty());
  CHECK(off.module().current_bake()->cube_field.empty());
  const clouds::GatherFields f = bake->fields();
  clouds::GatherSettings s;
  s.low_density = true;
  double sq_on = 0.0, sq_off = 0.0, worst_on = 0.0;
  std::size_t n = 0, segments = 0;
  for (std::uint32_t y = 4; y < kCloudH; y += 8)
    for (std::uint32_t x = 4; x < kCloudW; x += 8) {
      const glm::dvec3 dir = on.pixel_dir(x, y);
      const auto segs = clouds::low_density_segments(*f.medium, glm::dvec3(0.0), dir, 1e12, s);
      if (segs.empty()) continue;
      std::vector<clouds::SegmentSource> sources;
      for (const clouds::LowDensitySegment& seg : segs) {
        auto conv = clouds::segment_convolutions(f, bake->lighting[0], seg, dir, s);
        REQUIRE(conv.ok());
        sources.push_back({clouds::segment_source(f, seg, dir, *conv), 0.0, 0.0});
      }
      const clouds::RayGather r = clouds::gather_ray(f, glm::dvec3(0.0), dir, 1e12, s, sources);
      if (r.transmittance > 0.999) continue;
      const double ref = r.radiance[0] + r.transmittance * sky[at(x, y, 0)];
      const double e_on = (a[at(x, y, 0)] - ref) / ref, e_off = (b[at(x, y, 0)] - ref) / ref;
      sq_on += e_on * e_on;
      sq_off += e_off * e_off;
      worst_on = std::max(worst_on, std::abs(e_on));
      segments += segs.size();
      ++n;
    }
  REQUIRE(n > 30);
  const double rms_on = std::sqrt(sq_on / double(n)), rms_off = std::sqrt(sq_off / double(n));
  std::printf("low-density frame (null, 160x90, every 8th pixel: %zu cloud pixels, %zu segments; field %ux%ux%u probes, %llu "
              "rendered, L %d) against per-pixel cubes: relative RMS %.3e, worst %.3e; without the segments RMS %.3e\n",
              n, segments, bake->cube_field.size[0], bake->cube_field.size[1], bake->cube_field.size[2],
              static_cast<unsigned long long>(bake->cube_field.probes_rendered), bake->cube_field.bands, rms_on, worst_on, rms_off);
  // Bounds a little above the measurement (see the printout); the frame must keep most of what
  // the segments add.
  CHECK(rms_on < 0.25 * rms_off);
  CHECK(rms_on < 0.03);
  CHECK(worst_on < 0.1);
}

TEST_CASE("Low-density frame: a thin conservative cloud in a uniform sky looks like the sky through the null path", "[clouds][module]") {
  // Albedo 1, no sun, sky radiance 1 from every direction: the exact radiance is 1 along every
  // ray, cloud or not. Voxels of optical depth 0.08 (kappa 0.032 / m over 2.5 m) are below the
  // bake's clear-air threshold: without the segments only single scattering of the sky is left.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.shape = test::CloudShape::uniform;
  spec.extinction_per_m = 0.032f;
  spec.albedo = 1.0f;
  spec.sun_irradiance = glm::vec3(0.0f);
  spec.sky_zenith = spec.sky_horizon = glm::vec3(1.0f);
  CloudFrame on(*device, jobs, spec, true, with_segments(true));
  CloudFrame off(*device, jobs, spec, true, with_segments(false));
  const std::vector<float> a = on.render_baked();
  const std::vector<float> b = off.render_baked();
  double worst_on = 0.0, worst_off = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (i % 4 == 3) continue;
    worst_on = std::max(worst_on, std::abs(1.0 - double(a[i])));
    worst_off = std::max(worst_off, std::abs(1.0 - double(b[i])));
    n += std::abs(1.0 - double(b[i])) > 1e-3;
  }
  // The CPU gather's per-pixel cubes on every 8th pixel: how far the segment model itself is
  // from 1 on this cloud (longer chords than a few voxels: D up to ~1.3).
  const auto bake = on.module().current_bake();
  const clouds::GatherFields f = bake->fields();
  clouds::GatherSettings s;
  s.low_density = true;
  double worst_ref = 0.0, worst_sampled = 0.0;
  for (std::uint32_t y = 4; y < kCloudH; y += 8)
    for (std::uint32_t x = 4; x < kCloudW; x += 8) {
      const glm::dvec3 dir = on.pixel_dir(x, y);
      std::vector<clouds::SegmentSource> sources;
      for (const clouds::LowDensitySegment& seg : clouds::low_density_segments(*f.medium, glm::dvec3(0.0), dir, 1e12, s)) {
        auto conv = clouds::segment_convolutions(f, bake->lighting[0], seg, dir, s);
        REQUIRE(conv.ok());
        sources.push_back({clouds::segment_source(f, seg, dir, *conv), 0.0, 0.0});
      }
      if (sources.empty()) continue;
      const clouds::RayGather r = clouds::gather_ray(f, glm::dvec3(0.0), dir, 1e12, s, sources);
      worst_ref = std::max(worst_ref, std::abs(1.0 - (r.radiance[0] + r.transmittance)));
      worst_sampled = std::max(worst_sampled, std::abs(1.0 - double(a[at(x, y, 0)])));
    }
  std::printf("low-density frame furnace (null, 160x90, voxel optical depth 0.08, albedo 1): worst |L - 1| %.4e without the "
              "segments, %.4e with them (%zu channel values through the cloud); on every 8th pixel %.4e, the CPU gather's "
              "per-pixel cubes there %.4e\n",
              worst_off, worst_on, n, worst_sampled, worst_ref);
  REQUIRE(n > 1000);
  // Measured 0.250 without, 0.058 with (the per-pixel cubes 0.05 on the sampled pixels): the
  // field adds little to the segment model's own error here.
  CHECK(worst_on < 0.07);
  CHECK(worst_on < 0.25 * worst_off);
  CHECK(worst_sampled < worst_ref + 0.02);
}

TEST_CASE("Low-density frame: the null frame is bit-identical for 1 and 3 worker threads", "[clouds][module]") {
  const CloudFrameSpec spec;
  jobs::JobSystem one({.worker_threads = 1});
  jobs::JobSystem three({.worker_threads = 3});
  auto d1 = rhi::create_null_device({.jobs = &one});
  auto d3 = rhi::create_null_device({.jobs = &three});
  CloudFrame a(*d1, one, spec, true, with_segments(true));
  CloudFrame b(*d3, three, spec, true, with_segments(true));
  const std::vector<float> ia = a.render_baked();
  const std::vector<float> ib = b.render_baked();
  CHECK(a.module().current_bake()->cube_field.coefficients == b.module().current_bake()->cube_field.coefficients);
  CHECK(ia == ib);
}

TEST_CASE("Low-density frame: a cloud without thin voxels renders bit for bit as without the segments", "[clouds][module]") {
  // kappa 0.5 / m over 2.5 m voxels: 1.25 optical depths each, above the band (0.5): no segment.
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrameSpec spec;
  spec.shape = test::CloudShape::uniform;
  spec.extinction_per_m = 0.5f;
  CloudFrame on(*device, jobs, spec, true, with_segments(true));
  CloudFrame off(*device, jobs, spec, true, with_segments(false));
  const std::vector<float> a = on.render_baked();
  const std::vector<float> b = off.render_baked();
  CHECK(on.module().current_bake()->cube_field.probes_rendered == 0);
  CHECK(a == b);
}

TEST_CASE("Low-density frame: clouds.low_density reads back, re-bakes and changes the thin parts only", "[clouds][module]") {
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  CloudFrame frame(*device, jobs, CloudFrameSpec{});
  CHECK(frame.module().parameter_value("clouds.low_density") == "true");
  const std::vector<float> a = frame.render_baked();
  REQUIRE(frame.module().set_parameter("clouds.low_density", "false").ok());
  CHECK(frame.module().parameter_value("clouds.low_density") == "false");
  (void)frame.render(2);
  frame.module().wait_for_bake();
  const std::vector<float> b = frame.render(3);
  CHECK(frame.module().bake_state().bakes_done == 2);
  CHECK(frame.module().current_bake()->cube_field.empty());
  std::size_t changed = 0;
  for (std::size_t i = 0; i < a.size(); ++i) changed += a[i] != b[i];
  CHECK(changed > 0);
  CHECK_FALSE(frame.module().set_parameter("clouds.low_density", "maybe").ok());
}

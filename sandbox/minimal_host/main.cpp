// brume-minimal-host: a host engine in one file, embedding Brume through its installed package.
//
// It keeps its scene in its own entity store (HostWorld), owns its device (a headless EGL context
// or the null device) and its threads, and each frame fills Brume's FrameView from its store. It
// checks what an embedding must give: the host-fed frame equals the registry-fed one (byte hash on
// null, pixels within a tolerance on GL), and the fog is in the frame (it differs from fog off).
// With --host-targets (GL) it also draws the pavilion with its own forward renderer into its own
// textures and lets Brume composite the fog (and god rays) into them: Brume's G-buffer and lighting
// do not run, the radiance has no NaN or Inf, the fog and god rays change the frame, and the frame
// is compared with Brume's whole frame of the same scene (the sandbox's path).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <brume/brume.hpp>
#include <brume/scene/pavilion.hpp>

#include "host_world.hpp"
#if BRUME_WITH_GL
#include "host_forward_renderer.hpp"
#include "host_target_frames.hpp"
#endif

namespace {

using namespace brume;

constexpr int kSkip = 77;  // ctest's "skipped": no GL context here

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

struct Diff {
  double mean = 0.0;      // mean |a - b| over every RGB channel, in 8-bit steps
  int max = 0;            // largest |a - b|
  double changed = 0.0;   // fraction of pixels with any channel different
};

Diff diff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Diff d;
  std::size_t pixels = a.size() / 4, changed = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    bool any = false;
    for (std::size_t c = 0; c < 3; ++c) {
      const int e = std::abs(int{a[4 * p + c]} - int{b[4 * p + c]});
      d.mean += e;
      d.max = std::max(d.max, e);
      any = any || e != 0;
    }
    changed += any ? 1 : 0;
  }
  d.mean /= static_cast<double>(pixels * 3);
  d.changed = static_cast<double>(changed) / static_cast<double>(pixels);
  return d;
}

// The fraction of pixels whose every RGB channel is within `tolerance` 8-bit steps.
double within(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int tolerance) {
  std::size_t pixels = a.size() / 4, ok = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, std::abs(int{a[4 * p + c]} - int{b[4 * p + c]}));
    ok += worst <= tolerance ? 1 : 0;
  }
  return static_cast<double>(ok) / static_cast<double>(pixels);
}

bool write_ppm(const std::string& path, const std::vector<std::uint8_t>& rgba, std::uint32_t w, std::uint32_t h) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  std::fprintf(f, "P6\n%u %u\n255\n", w, h);
  for (std::size_t p = 0; p < std::size_t{w} * h; ++p) std::fwrite(&rgba[4 * p], 1, 3, f);
  return std::fclose(f) == 0;
}

int fail(const char* what, const Status& s) {
  std::fprintf(stderr, "minimal host: %s: %s\n", what, s.ok() ? "failed" : s.error().message.c_str());
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string device_name = "null", out;
  bool god_rays = false, host_targets = false, with_clouds = false;
  std::string out_host;
  std::uint32_t width = 64, height = 36;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--device" && i + 1 < argc) {
      device_name = argv[++i];
    } else if (a == "--god-rays") {
      god_rays = true;
    } else if (a == "--host-targets") {
      host_targets = true;
    } else if (a == "--clouds") {
      with_clouds = true;
    } else if (a == "--out-host" && i + 1 < argc) {
      out_host = argv[++i];
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--size" && i + 2 < argc) {
      width = static_cast<std::uint32_t>(std::stoul(argv[++i]));
      height = static_cast<std::uint32_t>(std::stoul(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: brume-minimal-host [--device null|gl] [--size W H] [--god-rays] [--clouds] [--host-targets] [--out frame.ppm] "
                           "[--out-host frame.ppm]\n");
      return 2;
    }
  }
  (void)host_targets;
  if (device_name != "null" && device_name != "gl") {
    std::fprintf(stderr, "minimal host: --device %s: expected null or gl\n", device_name.c_str());
    return 2;
  }

  int log_lines = 0;
  const LogSink previous = set_log_sink([&](LogLevel, std::string_view) { ++log_lines; });

  // The host's context comes first: Brume wraps whatever is current.
  jobs::JobSystem jobs({.worker_threads = 1});
  std::unique_ptr<rhi::Device> device;
#if BRUME_WITH_GL
  std::unique_ptr<gl::HeadlessContext> context;
  if (device_name == "gl") {
    auto ctx = gl::HeadlessContext::create({.debug = true});
    if (!ctx) {
      std::fprintf(stderr, "minimal host: no GL context (%s): skipped\n", ctx.error().message.c_str());
      return kSkip;
    }
    context = std::move(*ctx);
    auto dev = rhi::create_gl_device();
    if (!dev) return fail("create_gl_device", dev.error());
    device = std::move(*dev);
  }
#else
  if (device_name == "gl") {
    std::fprintf(stderr, "minimal host: this Brume package has no GL backend: skipped\n");
    return kSkip;
  }
#endif
  if (device == nullptr) device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});

  // The host's assets: Brume's pavilion as plain data, loaded into the host's own entity store.
  scene::SceneData assets = scene::build_pavilion(1);
  // --clouds: a low moon and a cloud bank ahead of the camera and above the roof, 20-36 m away.
  if (with_clouds) minimal_host::add_cloud_bank(assets);
  const minimal_host::HostWorld world = minimal_host::host_world_from(assets);
  const std::int32_t camera = minimal_host::first_camera(world);
  if (camera < 0) return fail("the scene has no camera", Status{});
  render::GpuScene gpu;
  if (Status s = gpu.upload(*device, assets); !s) return fail("GpuScene::upload", s);
  auto created = render::Renderer::create(*device, jobs, gpu, {.width = width, .height = height, .max_shadow_resolution = 64});
  if (!created) return fail("Renderer::create", created.error());
  render::Renderer& renderer = **created;
  // Small airlight tables: this checks the embedding, not the tables' accuracy.
  if (Status s = renderer.add_module(std::make_unique<airlight::AirlightModule>(
          airlight::AirlightModuleDesc{.h_size_a = 16, .h_size_b = 16, .j_size_a = 8, .j_size_b = 8, .j_layers = 3}));
      !s)
    return fail("add_module(airlight)", s);
  // God rays: the light-volume module takes the in-scatter of the shadowed lanterns from the airlight.
  if (god_rays)
    if (Status s = renderer.add_module(std::make_unique<light_volumes::LightVolumesModule>(
            light_volumes::LightVolumesModuleDesc{.h_size_a = 64, .h_size_b = 128}));
        !s)
      return fail("add_module(light-volumes)", s);

  // The airlight and light volumes read only the FrameView; the clouds module reads its CloudVolume
  // and DensityGrid from a registry: the host keeps those few components in one of its own.
  ecs::Registry no_components;
  if (with_clouds) {
    if (Status s = minimal_host::add_cloud_components(assets, no_components); !s) return fail("cloud components", s);
    if (Status s = renderer.add_module(std::make_unique<clouds::CloudsModule>()); !s) return fail("add_module(clouds)", s);
  }
  render::FrameView view;
  const auto frame = [&](const ecs::Registry& reg, const render::FrameView& v) -> std::vector<std::uint8_t> {
    if (Status s = renderer.render(reg, v); !s) {
      (void)fail("render", s);
      return {};
    }
    auto px = renderer.read_output_rgba8();
    return px ? *px : std::vector<std::uint8_t>{};
  };

  minimal_host::fill_frame_view(world, camera, width, height, 0, view);
  if (with_clouds) {
    // The first frame starts the cloud's bake on the job system; every frame after it draws the cloud.
    if (frame(no_components, view).empty()) return 1;
    static_cast<clouds::CloudsModule*>(renderer.module("clouds"))->wait_for_bake();
  }
  const std::vector<std::uint8_t> host_fed = frame(no_components, view);
  if (host_fed.empty()) return 1;
  std::string passes;
  for (std::uint32_t i : renderer.graph().execution_order()) passes += std::string(renderer.graph().pass(i).name) + " ";

  // Fog off: the same view in clear air, so no media module adds a pass.
  render::FrameView clear_air = view;
  clear_air.medium = {};
  const std::vector<std::uint8_t> fog_off = frame(no_components, clear_air);
  if (fog_off.empty()) return 1;
  std::vector<std::uint8_t> rays_off;
  if (god_rays) {
    renderer.set_module_enabled("light-volumes", false);
    rays_off = frame(no_components, view);
    renderer.set_module_enabled("light-volumes", true);
    if (rays_off.empty()) return 1;
  }

  // The same scene through a Brume registry, as the sandbox drives it.
  ecs::Registry registry;
  auto inst = render::spawn_scene(assets, registry);
  if (!inst) return fail("spawn_scene", inst.error());
  if (Status s = render::update_world_transforms(registry); !s) return fail("update_world_transforms", s);
  render::FrameView extracted;
  if (Status s = render::extract_frame(registry, {inst->camera, width, height, 0, 0.0}, extracted); !s)
    return fail("extract_frame", s);
  const std::vector<std::uint8_t> registry_fed = frame(registry, extracted);
  if (registry_fed.empty()) return 1;

  int rc = 0;
#if BRUME_WITH_GL
  if (host_targets && device_name == "gl") {
    std::string error;
    auto forward = minimal_host::HostForwardRenderer::create(assets, width, height, error);
    if (!forward) {
      std::fprintf(stderr, "minimal host: its forward renderer: %s\n", error.c_str());
      return 1;
    }
    auto targets = minimal_host::import_host_targets(*device, *forward);
    if (!targets) return fail("import_host_targets", targets.error());
    const auto host_frame = [&](const render::FrameView& v) {
      return minimal_host::render_host_target_frame(*device, renderer, *forward, *targets, world, no_components, v);
    };
    auto fogged = host_frame(view);
    if (!fogged) return fail("host-target frame", fogged.error());
    std::string ht_passes;
    for (std::uint32_t i : renderer.graph().execution_order()) ht_passes += std::string(renderer.graph().pass(i).name) + " ";
    auto clear = host_frame(clear_air);
    if (!clear) return fail("host-target frame, clear air", clear.error());
    std::vector<std::uint8_t> ht_rays_off, ht_clouds_off;
    if (with_clouds) {
      renderer.set_module_enabled("clouds", false);
      auto r = host_frame(view);
      renderer.set_module_enabled("clouds", true);
      if (!r) return fail("host-target frame, clouds off", r.error());
      ht_clouds_off = std::move(r->output);
    }
    if (god_rays) {
      renderer.set_module_enabled("light-volumes", false);
      auto r = host_frame(view);
      renderer.set_module_enabled("light-volumes", true);
      if (!r) return fail("host-target frame, god rays off", r.error());
      ht_rays_off = std::move(r->output);
    }
    std::size_t nonfinite = 0;
    for (float x : fogged->radiance) nonfinite += std::isfinite(x) ? 0 : 1;
    const Diff ht_fog = diff(fogged->output, clear->output);
    const Diff vs_whole = diff(fogged->output, registry_fed);
    const double close = within(fogged->output, registry_fed, 2);
    std::printf("host targets: passes %s\n", ht_passes.c_str());
    std::printf("host targets: %zu NaN/Inf values; fog vs clear air: mean %.3f of 255, max %d, %.1f%% of pixels changed\n",
                nonfinite, ht_fog.mean, ht_fog.max, 100.0 * ht_fog.changed);
    std::printf("host targets vs Brume's whole frame: mean %.3f of 255, max %d, %.1f%% of pixels within 2 of 255\n",
                vs_whole.mean, vs_whole.max, 100.0 * close);
    if (ht_passes.find("scene-gbuffer ") != std::string::npos || ht_passes.find("scene-lighting ") != std::string::npos ||
        ht_passes.find("airlight-resolve") == std::string::npos || ht_passes.find("scene-host-composite") == std::string::npos) {
      std::fprintf(stderr, "minimal host: host-target mode ran Brume's own surfaces or no fog\n");
      rc = 1;
    }
    if (nonfinite != 0) {
      std::fprintf(stderr, "minimal host: NaN or Inf in the composed radiance\n");
      rc = 1;
    }
    if (!(ht_fog.changed > 0.25 && ht_fog.mean > 0.5)) {
      std::fprintf(stderr, "minimal host: host targets: the fog is not in the frame\n");
      rc = 1;
    }
    if (god_rays) {
      const Diff ht_rays = diff(fogged->output, ht_rays_off);
      std::printf("host targets: god rays on vs off: mean %.3f of 255, max %d, %.1f%% of pixels changed\n", ht_rays.mean,
                  ht_rays.max, 100.0 * ht_rays.changed);
      if (!(ht_rays.changed > 0.2 && ht_rays.mean > 0.2)) {
        std::fprintf(stderr, "minimal host: host targets: the god rays are not in the frame\n");
        rc = 1;
      }
    }
    if (with_clouds) {
      const Diff ht_clouds = diff(fogged->output, ht_clouds_off);
      std::printf("host targets: clouds on vs off: mean %.3f of 255, max %d, %.1f%% of pixels changed\n", ht_clouds.mean,
                  ht_clouds.max, 100.0 * ht_clouds.changed);
      if (ht_passes.find("clouds-gather") == std::string::npos || !(ht_clouds.changed > 0.05 && ht_clouds.mean > 0.1)) {
        std::fprintf(stderr, "minimal host: host targets: the cloud is not in the frame\n");
        rc = 1;
      }
    }
    // The host's Lambert lacks Brume's shadows and specular: the frames differ on those surfaces;
    // in the fog and the sky they agree (91% of the pixels within 2 of 255 at 160x90 on llvmpipe).
    if (!(close > 0.8)) {
      std::fprintf(stderr, "minimal host: host targets: fewer than 80%% of pixels within 2 of 255 of the whole frame\n");
      rc = 1;
    }
    if (!out_host.empty() && !write_ppm(out_host, fogged->output, width, height)) {
      std::fprintf(stderr, "minimal host: cannot write %s\n", out_host.c_str());
      return 1;
    }
    (void)device->destroy(targets->color);
    (void)device->destroy(targets->depth);
  }
#endif
  set_log_sink(previous);
  const Diff same = diff(host_fed, registry_fed);
  const Diff fog = diff(host_fed, fog_off);
  std::printf("minimal host on %s, %ux%u: passes %s\n", device->backend_name().data(), width, height, passes.c_str());
  std::printf("host-fed hash %016llx, registry-fed hash %016llx; host vs registry: mean %.4f max %d\n",
              static_cast<unsigned long long>(fnv1a(host_fed)), static_cast<unsigned long long>(fnv1a(registry_fed)),
              same.mean, same.max);
  std::printf("fog vs clear air: mean |diff| %.3f of 255, max %d, %.1f%% of pixels changed; %d log lines in the host's sink\n",
              fog.mean, fog.max, 100.0 * fog.changed, log_lines);
  Diff rays;
  if (god_rays) {
    rays = diff(host_fed, rays_off);
    std::printf("god rays on vs off: mean |diff| %.3f of 255, max %d, %.1f%% of pixels changed\n", rays.mean, rays.max,
                100.0 * rays.changed);
  }
  if (!out.empty() && !write_ppm(out, host_fed, width, height)) {
    std::fprintf(stderr, "minimal host: cannot write %s\n", out.c_str());
    return 1;
  }
  if (passes.find("airlight-resolve") == std::string::npos) {
    std::fprintf(stderr, "minimal host: the frame has no airlight-resolve pass\n");
    rc = 1;
  }
  // Null is deterministic: the two fillings must give the same bytes. A GL driver may rasterise the
  // same inputs the same way too, but only a tolerance is promised there.
  const bool same_ok = device_name == "null" ? host_fed == registry_fed : same.max <= 2;
  if (!same_ok) {
    std::fprintf(stderr, "minimal host: the host-fed frame differs from the registry-fed one\n");
    rc = 1;
  }
  // The pavilion stands in fog: clear air changes 47% (with god rays) to 78% (without) of the pixels
  // on null and GL at 64x36 and 160x90.
  if (!(fog.changed > 0.25 && fog.mean > 0.5)) {
    std::fprintf(stderr, "minimal host: the fog is not in the frame\n");
    rc = 1;
  }
#if BRUME_WITH_GL
  if (gl::debug_error_count() != 0) {
    std::fprintf(stderr, "minimal host: %llu KHR_debug errors\n", static_cast<unsigned long long>(gl::debug_error_count()));
    rc = 1;
  }
#endif
  // The light volumes take the shadowed lanterns' in-scatter: without them those lanterns have none.
  if (god_rays && !(rays.changed > 0.2 && rays.mean > 0.2)) {
    std::fprintf(stderr, "minimal host: the god rays are not in the frame\n");
    rc = 1;
  }
  if (log_lines == 0) {
    std::fprintf(stderr, "minimal host: nothing reached the host's log sink\n");
    rc = 1;
  }
  return rc;
}

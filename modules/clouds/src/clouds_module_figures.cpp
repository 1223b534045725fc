// brume-clouds-frame-figures: the cloudscape through the whole frame (the CloudsModule on GL, or
// on the null device), from the camera path's first keyframe on the ground: the gather's full
// result, single scattering only and the diffusion's in-scattering only, one bake, one exposure.
//
//   brume-clouds-frame-figures --out docs/clouds [--size 480x270] [--backend gl|null] [--exposure 0.01]
//                              [--substeps N]
//
// Writes cloudscape_frame_{full,single_scattering,diffusion}.png and prints the bake report.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "brume/clouds/clouds_module.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/cloudscape.hpp"

using namespace brume;

namespace {

int fail(const std::string& m, int code) {
  std::fprintf(stderr, "brume-clouds-frame-figures: %s\n", m.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, backend = "gl";
  unsigned w = 480, h = 270;
  float exposure = 0.01f;
  std::string substeps = "4";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--out" && has) {
      out = argv[++i];
    } else if (a == "--backend" && has) {
      backend = argv[++i];
    } else if (a == "--size" && has) {
      if (std::sscanf(argv[++i], "%ux%u", &w, &h) != 2 || w < 16 || h < 16 || w > 4096 || h > 4096)
        return fail(std::string("--size: '") + argv[i] + "' (expected WxH, 16..4096 each)", 2);
    } else if (a == "--substeps" && has) {
      substeps = argv[++i];
    } else if (a == "--exposure" && has) {
      exposure = std::strtof(argv[++i], nullptr);
      if (!(exposure > 0.0f)) return fail("--exposure: must be > 0", 2);
    } else {
      return fail("usage: brume-clouds-frame-figures --out DIR [--size WxH] [--backend gl|null] [--exposure E] [--substeps N]", 2);
    }
  }
  if (out.empty()) return fail("--out DIR is required", 2);
  if (backend != "gl" && backend != "null") return fail("--backend: '" + backend + "' (gl or null)", 2);

  jobs::JobSystem jobs({.worker_threads = 1});
  std::unique_ptr<gl::HeadlessContext> ctx;
  std::unique_ptr<rhi::Device> device;
  if (backend == "gl") {
    auto c = gl::HeadlessContext::create({.debug = false});
    if (!c) return fail(c.error().message, 1);
    ctx = std::move(c).value();
    auto d = rhi::create_gl_device({});
    if (!d) return fail(d.error().message, 1);
    device = std::move(d).value();
  } else {
    device = rhi::create_null_device({.jobs = &jobs});
  }
  const scene::SceneData scene = scene::build_cloudscape(1);
  render::GpuScene gpu;
  if (auto s = gpu.upload(*device, scene); !s) return fail(s.error().message, 1);
  ecs::Registry registry;
  auto inst = render::spawn_scene(scene, registry);
  if (!inst) return fail(inst.error().message, 1);
  auto r = render::Renderer::create(*device, jobs, gpu, {.width = w, .height = h, .exposure = exposure});
  if (!r) return fail(r.error().message, 1);
  std::unique_ptr<render::Renderer> renderer = std::move(r).value();
  clouds::CloudsModuleDesc desc;
  desc.density_grids = [&scene](std::int32_t g) -> const scene::DensityGrid* {
    return g >= 0 && static_cast<std::size_t>(g) < scene.grids.size() ? &scene.grids[static_cast<std::size_t>(g)] : nullptr;
  };
  desc.on_progress = [last = -1](std::string_view stage, double f) mutable {
    const int pct = static_cast<int>(f * 100.0);
    if (pct / 10 != last / 10) std::fprintf(stderr, "bake: %.*s %d%%\n", static_cast<int>(stage.size()), stage.data(), pct);
    last = pct;
  };
  auto m = std::make_unique<clouds::CloudsModule>(std::move(desc));
  clouds::CloudsModule* module = m.get();
  if (auto s = renderer->add_module(std::move(m)); !s) return fail(s.error().message, 1);
  if (auto s = module->set_parameter("clouds.substeps", substeps); !s) return fail(s.error().message, 2);
  const scene::CameraPath path = scene::cloudscape_camera_path();
  const auto sample = scene::CameraPathSampler(path).sample(path.start_time_s());
  auto& tr = registry.get<scene::Transform>(inst->camera);
  tr.translation_m = glm::vec3(sample.position_m);
  tr.rotation = glm::quat(sample.orientation);
  render::FrameView view;
  std::uint64_t frame = 0;
  auto render_frame = [&]() -> Status {
    BRUME_TRY(render::update_world_transforms(registry));
    BRUME_TRY(render::extract_frame(registry, {inst->camera, w, h, frame++, 0.0}, view));
    return renderer->render(registry, view);
  };
  if (auto s = render_frame(); !s) return fail(s.error().message, 1);
  module->wait_for_bake();
  const clouds::CloudsBakeState st = module->bake_state();
  if (!st.last_error.empty()) return fail(st.last_error, 1);
  const clouds::CloudsBakeReport& b = st.last;
  std::printf("{\"size\": [%u, %u, %u], \"incident_ms\": %.1f, \"assemble_ms\": %.1f, \"solve_ms\": %.1f, \"total_ms\": %.1f, "
              "\"cycles\": [%u, %u, %u]}\n",
              b.size[0], b.size[1], b.size[2], b.incident_ms, b.assemble_ms, b.solve_ms, b.total_ms, b.cycles[0], b.cycles[1],
              b.cycles[2]);
  for (const char* v : {"full", "single-scattering", "diffusion"}) {
    if (auto s = module->set_parameter("clouds.view", v); !s) return fail(s.error().message, 1);
    if (auto s = render_frame(); !s) return fail(s.error().message, 1);
    auto px = renderer->read_output_rgba8();
    if (!px) return fail(px.error().message, 1);
    std::string name = v;
    for (char& c : name)
      if (c == '-') c = '_';
    const std::string file = out + "/cloudscape_frame_" + name + ".png";
    if (auto s = figure_kit::write_png_rgba8(file, static_cast<int>(w), static_cast<int>(h), px->data()); !s)
      return fail(s.error().message, 1);
    std::printf("wrote %s\n", file.c_str());
  }
  return 0;
}

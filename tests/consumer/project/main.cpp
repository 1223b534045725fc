// A host engine's first contact with Brume: its own log sink, a scene, the airlight module, one frame.
#include <brume/airlight/airlight_module.hpp>
#include <brume/base/log.hpp>
#include <brume/jobs/job_system.hpp>
#include <brume/render/extract.hpp>
#include <brume/render/renderer.hpp>
#include <brume/render/scene_instance.hpp>
#include <brume/rhi/null/null_device.hpp>
#include <brume/scene/pavilion.hpp>

#include <cstdio>
#include <memory>
#include <string>

int main() {
  using namespace brume;
  int lines = 0;
  set_log_sink([&](LogLevel, std::string_view) { ++lines; });
  jobs::JobSystem jobs({.worker_threads = 1});
  auto device = rhi::create_null_device({.jobs = &jobs});
  const scene::SceneData scene = scene::build_pavilion(1);
  render::GpuScene gpu;
  ecs::Registry registry;
  auto inst = render::spawn_scene(scene, registry);
  if (!gpu.upload(*device, scene) || !inst) return 1;
  auto renderer = render::Renderer::create(*device, jobs, gpu, {.width = 64, .height = 36});
  if (!renderer) return 2;
  auto module = std::make_unique<airlight::AirlightModule>(
      airlight::AirlightModuleDesc{.h_size_a = 8, .h_size_b = 8, .j_size_a = 4, .j_size_b = 4, .j_layers = 2});
  if (!(*renderer)->add_module(std::move(module))) return 3;
  render::FrameView view;
  if (!render::update_world_transforms(registry) ||
      !render::extract_frame(registry, {inst->camera, 64, 36, 0, 0.0}, view) || !(*renderer)->render(registry, view))
    return 4;
  std::string passes;
  for (std::uint32_t i : (*renderer)->graph().execution_order())
    passes += std::string((*renderer)->graph().pass(i).name) + " ";
  // The fogged pavilion must have gone through the airlight module's pass.
  if (passes.find("airlight-resolve") == std::string::npos) return 5;
  std::printf("consumer rendered a frame: %s(%d log lines through the host's sink)\n", passes.c_str(), lines);
  return lines > 0 ? 0 : 6;
}

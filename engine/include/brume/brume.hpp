// brume.hpp: the one header a host engine includes to embed Brume (CMake: Brume::brume).
//
// The embedding contract, in the order a host meets it (docs/embedding.md has every column):
//
// 1. A device. Brume draws through an rhi::Device. On GL, the host makes its own GL 4.5 core
//    context current on the thread that will call Brume, then calls rhi::create_gl_device(): Brume
//    wraps that context and creates no window of its own, because the host owns the window, the
//    swap and the context's lifetime. A host with no window gets a context from
//    gl::HeadlessContext::create() (EGL, surfaceless on Mesa). rhi::create_null_device() runs every
//    pass on the CPU, deterministically, for the host's tests. Every Device call must come from
//    the thread whose context is current.
// 2. Threads. Brume's jobs run on a jobs::JobSystem. Built from JobSystemDesc it starts its own
//    workers; built from a jobs::HostScheduler it starts none and hands ready tasks to the host's
//    threads, so Brume never competes with the host's own pool for cores. The image does not
//    depend on which, nor on the thread count.
// 3. A renderer. render::Renderer::create(device, jobs, gpu_scene, desc) with the GpuScene the host
//    uploaded its meshes and materials into; then add_module() for each technique it wants
//    (AirlightModule, LightVolumesModule, SslpvModule, CloudsModule, TranslucentBrdfModule). A
//    renderer holds no global state: two side by side share nothing but the device and jobs
//    they borrow. A module whose components are absent from a frame adds no pass to it.
// 4. Each frame, a FrameView. Either Brume fills it from a Brume registry (update_world_transforms
//    then extract_frame), or the host fills its columns from its own ECS (render/frame_view.hpp:
//    camera, lights of each type, sky, medium, draws). Renderer::render validates a host-filled
//    view with the same checks and messages extract gives the components, naming the column and
//    row, and renders nothing when one fails. The modules' own inputs (LpvVolume, CloudVolume with
//    its DensityGrid) are read from the registry passed to render(), so a host with its own ECS
//    keeps those few components in a Brume registry of their own.
// 5. Render targets. render(registry, view) draws the whole frame into Brume's own targets. A host
//    that draws and lights its own geometry calls render(registry, view, HostTargets{colour, depth})
//    instead (render/host_targets.hpp): Brume reads the host's depth, skips its G-buffer and scene
//    lighting, and composites the media and clouds stages into the host's colour texture (linear
//    HDR). On GL the host wraps its own texture names with rhi::gl::import_texture(); after its own
//    GL calls it calls Device::invalidate_state_cache() before handing the frame to Brume.
// 6. Results. read_output_rgba8() or output() (the tone-mapped RGBA8 texture), graph() (the
//    compiled frame graph: passes, resources, execution order) and timings(frame) (CPU per pass
//    at once, GPU a few frames later).
// 7. Logging. set_log_sink() routes Brume's log to the host's logger and returns the previous sink.
#pragma once

#include "brume/base/error.hpp"
#include "brume/base/log.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/host_scheduler.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/frame_view_validation.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/host_targets.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/device.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/scene_data.hpp"
#include "brume/scene/sky.hpp"
#include "brume/scene/spot_light.hpp"
#include "brume/scene/transform.hpp"

#include "brume/airlight/airlight_module.hpp"
#include "brume/clouds/clouds_module.hpp"
#include "brume/light_volumes/light_volumes_module.hpp"
#include "brume/sslpv/sslpv_module.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"

// Brume::brume defines BRUME_WITH_GL to 1 when the package was built with its OpenGL backend.
#if defined(BRUME_WITH_GL) && BRUME_WITH_GL
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/debug_output.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/rhi/gl/texture_import.hpp"
#endif

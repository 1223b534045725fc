// CloudsModule: change detection, the asynchronous bake, the 3-D texture upload, the clouds-gather pass.
#include "brume/clouds/clouds_module.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>

#include <glm/geometric.hpp>

#include "brume/base/log.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/clouds_passes_shaders.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/deferred_pass.hpp"
#include "brume/render/texture_upload.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"
#include "clouds_gather_kernel.hpp"

namespace brume::clouds {

namespace {

constexpr std::string_view kView = "clouds.view";
constexpr std::string_view kSubsteps = "clouds.substeps";
constexpr std::string_view kRays = "clouds.rays_per_voxel";

// Everything a bake depends on: the bake is redone when any of it differs.
struct BakeKey {
  scene::CloudVolume volume;
  std::uint32_t size[3] = {0, 0, 0};
  std::vector<float> values;  // the grid's densities
  glm::vec3 sun_travel{0.0f, -1.0f, 0.0f};
  glm::vec3 sun_irradiance{0.0f};
  glm::vec3 sky_zenith{0.0f}, sky_horizon{0.0f};
  double rays_per_voxel = 2.0;

  // Everything but the densities.
  [[nodiscard]] bool same_parameters(const BakeKey& o) const {
    const scene::CloudVolume& a = volume;
    const scene::CloudVolume& b = o.volume;
    return a.bounds_min_m == b.bounds_min_m && a.bounds_max_m == b.bounds_max_m && a.extinction_per_m == b.extinction_per_m &&
           a.albedo == b.albedo && a.g == b.g && size[0] == o.size[0] && size[1] == o.size[1] && size[2] == o.size[2] &&
           sun_travel == o.sun_travel && sun_irradiance == o.sun_irradiance &&
           sky_zenith == o.sky_zenith && sky_horizon == o.sky_horizon && rays_per_voxel == o.rays_per_voxel;
  }
};

// A bake in flight: written by the job, read by the module after `done`.
struct BakeJob {
  std::atomic<bool> done{false};
  std::atomic<double> fraction{0.0};
  std::optional<Result<CloudsFrameBake>> result;
  jobs::JobHandle handle;
};

}  // namespace

struct CloudsModule::Impl {
  CloudsModuleDesc desc;
  rhi::Device* device = nullptr;
  jobs::JobSystem* jobs = nullptr;
  render::DeferredPass pass;
  std::shared_ptr<CloudsKernelData> kernel_data = std::make_shared<CloudsKernelData>();
  std::array<rhi::TextureHandle, kFrameTextures> textures{};
  bool uploaded = false;  // textures hold kernel_data->bake

  // This frame's inputs (extract).
  bool present = false;
  std::optional<BakeKey> wanted;      // what the frame asks for
  std::optional<BakeKey> in_flight;   // what the running bake was started with
  std::optional<BakeKey> drawn;       // what kernel_data->bake was made with
  std::shared_ptr<BakeJob> job;
  std::uint64_t bakes_done = 0;
  std::string last_error;
  bool warned_no_grid = false;

  ~Impl() {
    collect(true);
    if (device != nullptr)
      for (auto t : textures) (void)device->destroy(t);
  }

  void start_bake(const BakeKey& key, CloudMedium medium, std::array<CloudLighting, 3> lighting) {
    auto j = std::make_shared<BakeJob>();
    CloudBakeSettings settings = desc.bake;
    settings.progress = nullptr;
    settings.incident.rays_per_voxel = key.rays_per_voxel;
    CloudsBakeProgress user = desc.on_progress;
    jobs::JobSystem* js = jobs;
    auto fn = [j, settings, user, js, medium = std::move(medium), lighting]() {
      const CloudsBakeProgress progress = [&](std::string_view stage, double f) {
        j->fraction.store(f);
        if (user) user(stage, f);
      };
      try {
        j->result.emplace(bake_cloud_frame(medium, lighting, settings, js, progress));
      } catch (const std::exception& e) {
        j->result.emplace(make_error(code(CloudsErrc::invalid_settings), "clouds: the bake threw: {}", e.what()));
      }
      j->done.store(true);
    };
    in_flight = key;
    job = j;
    // Serial job systems run it inside submit(): the first frame then already has its bake.
    j->handle = jobs->submit(std::move(fn));
  }

  // Takes a finished bake (or waits for it when `block`): it becomes the drawn one.
  void collect(bool block) {
    if (!job) return;
    if (!block && !job->done.load()) return;
    jobs->wait(job->handle);
    std::shared_ptr<BakeJob> j = std::move(job);
    job.reset();
    ++bakes_done;
    if (j->result && j->result->ok()) {
      kernel_data->bake = std::make_shared<const CloudsFrameBake>(std::move(j->result->value()));
      drawn = std::move(in_flight);
      uploaded = false;
      last_error.clear();
      const CloudsBakeReport& r = kernel_data->bake->report;
      BRUME_LOG_INFO("clouds: baked {}x{}x{} in {:.0f} ms (incident {:.0f}, solve {:.0f}; cycles {} {} {})", r.size[0],
                     r.size[1], r.size[2], r.total_ms, r.incident_ms, r.solve_ms, r.cycles[0], r.cycles[1], r.cycles[2]);
    } else {
      last_error = j->result ? j->result->error().message : std::string("clouds: the bake produced nothing");
      BRUME_LOG_WARN("clouds: bake failed: {}", last_error);
      // Not retried until the inputs change again.
      drawn = std::move(in_flight);
    }
    in_flight.reset();
  }

  Status upload() {
    const CloudsFrameBake& b = *kernel_data->bake;
    const std::vector<float> texels = b.texels();
    std::array<rhi::TextureHandle, kFrameTextures> fresh{};
    static constexpr std::string_view kNames[kFrameTextures] = {"clouds-medium", "clouds-i0", "clouds-sky-r", "clouds-sky-g",
                                                                "clouds-sky-b"};
    for (int i = 0; i < kFrameTextures; ++i) {
      auto t = render::create_float_table(*device,
                                          {.name = kNames[i],
                                           .type = rhi::TextureType::tex3d,
                                           .width = b.medium.size[0],
                                           .height = b.medium.size[1],
                                           .depth = b.medium.size[2],
                                           .channels = kFrameTexelFloats,
                                           .first_channel = 4 * i},
                                          texels);
      if (!t.ok()) {
        for (auto h : fresh) (void)device->destroy(h);
        return t.error();
      }
      fresh[static_cast<std::size_t>(i)] = *t;
    }
    for (auto t : textures) (void)device->destroy(t);
    textures = fresh;
    uploaded = true;
    return {};
  }
};

CloudsModule::CloudsModule(CloudsModuleDesc desc) : impl_(std::make_unique<Impl>()) { impl_->desc = std::move(desc); }
CloudsModule::~CloudsModule() = default;

Status CloudsModule::init(render::ModuleContext& ctx) {
  if (impl_->desc.substeps < 1 || impl_->desc.substeps > 64)
    return make_error(code(CloudsErrc::invalid_settings), "CloudsModuleDesc.substeps: {} (must be in [1, 64])", impl_->desc.substeps);
  BRUME_TRY(validate(impl_->desc.bake));
  impl_->device = &ctx.device;
  impl_->jobs = &ctx.jobs;
  render::DeferredPassDesc d;
  d.name = "clouds-gather";
  d.fragment = rhi::StageSource{shaders::clouds_gather_frag, shaders::clouds_gather_frag_files};
  d.cpu_fragment = clouds_gather_kernel(impl_->kernel_data);
  d.compose = render::DeferredCompose::over_scene_color;
  d.output_name = "clouds-scene-color";
  d.output_format = graph::TextureFormat::kRGBA32F;
  auto pass = render::DeferredPass::create(ctx.device, d);
  BRUME_TRY(pass);
  impl_->pass = std::move(*pass);
  return {};
}

Status CloudsModule::extract(const ecs::Registry& registry, const render::FrameView& view) {
  Impl& s = *impl_;
  s.present = false;
  s.wanted.reset();
  const scene::CloudVolume* volume = nullptr;
  const scene::DensityGrid* grid = nullptr;
  // The first volume in registry order (one cloud per frame).
  registry.view<const scene::CloudVolume>().each([&](ecs::Entity e, const scene::CloudVolume& v) {
    if (volume != nullptr) return;
    volume = &v;
    grid = registry.try_get<scene::DensityGrid>(e);
  });
  if (volume == nullptr) return {};
  if (grid == nullptr && s.desc.density_grids) grid = s.desc.density_grids(volume->density_grid);
  if (grid == nullptr) {
    if (!s.warned_no_grid)
      BRUME_LOG_WARN("clouds: the CloudVolume's density grid {} is not reachable (no DensityGrid component, no "
                     "CloudsModuleDesc::density_grids): the cloud is not drawn",
                     volume->density_grid);
    s.warned_no_grid = true;
    return {};
  }
  BakeKey key;
  key.volume = *volume;
  std::copy(std::begin(grid->size), std::end(grid->size), key.size);
  if (!view.directional_lights.direction.empty()) {
    key.sun_travel = view.directional_lights.direction[0];
    key.sun_irradiance = view.directional_lights.irradiance_w_per_m2[0];
  }
  if (view.sky.present) {
    key.sky_zenith = view.sky.zenith_radiance_w_per_m2_sr;
    key.sky_horizon = view.sky.horizon_radiance_w_per_m2_sr;
  }
  key.rays_per_voxel = s.desc.bake.incident.rays_per_voxel;
  // Compare before copying the densities (the common frame: nothing changed).
  const auto same_as = [&](const std::optional<BakeKey>& k) {
    return k && key.same_parameters(*k) && grid->values == k->values;
  };
  s.present = true;
  if (same_as(s.in_flight) || (!s.in_flight && same_as(s.drawn))) {
    s.collect(false);
    return {};
  }
  key.values = grid->values;
  s.wanted = std::move(key);
  return {};
}

Status CloudsModule::add_passes(graph::FrameGraph& graph, const render::FrameView& view, render::ModuleContext& ctx,
                                render::Stage stage) {
  Impl& s = *impl_;
  if (stage != render::Stage::clouds || !s.present) return {};
  s.collect(false);
  if (s.wanted && !s.in_flight) {
    const BakeKey& key = *s.wanted;
    auto medium = medium_from_scene(key.volume, [&] {
      scene::DensityGrid g;
      std::copy(std::begin(key.size), std::end(key.size), g.size);
      g.values = key.values;
      return g;
    }());
    BRUME_TRY(medium);
    std::array<CloudLighting, 3> lighting;
    const glm::dvec3 travel = glm::normalize(glm::dvec3(key.sun_travel));
    for (int c = 0; c < 3; ++c) {
      CloudLighting& l = lighting[static_cast<std::size_t>(c)];
      l.sun_travel = travel;
      l.sun_irradiance = key.sun_irradiance[c];
      l.sky_zenith = key.sky_zenith[c];
      l.sky_horizon = key.sky_horizon[c];
      BRUME_TRY(validate(l));
    }
    s.start_bake(key, std::move(*medium), lighting);
    s.wanted.reset();
    s.collect(false);
  }
  if (!s.kernel_data->bake) return {};
  if (!s.uploaded) BRUME_TRY(s.upload());
  const CloudsFrameBake& b = *s.kernel_data->bake;
  CloudsPassBlock block{};
  block.origin_albedo = glm::vec4(glm::vec3(b.medium.origin_m), static_cast<float>(b.medium.albedo));
  block.spacing_g = glm::vec4(glm::vec3(b.medium.spacing_m), static_cast<float>(b.medium.g));
  block.size_substeps = glm::ivec4(static_cast<int>(b.medium.size[0]), static_cast<int>(b.medium.size[1]),
                                   static_cast<int>(b.medium.size[2]), static_cast<int>(s.desc.substeps));
  block.sun_travel = glm::vec4(glm::vec3(b.lighting[0].sun_travel), 0.0f);
  block.sun_irradiance = glm::vec4(static_cast<float>(b.lighting[0].sun_irradiance), static_cast<float>(b.lighting[1].sun_irradiance),
                                   static_cast<float>(b.lighting[2].sun_irradiance), 0.0f);
  block.terms = glm::vec4(s.desc.view != CloudsView::diffusion ? 1.0f : 0.0f,
                          s.desc.view != CloudsView::single_scattering ? 1.0f : 0.0f, 0.0f, 0.0f);
  // The media stage attenuated everything behind the fog; the cloud's own light is attenuated
  // by the fog between the eye and the cloud (none when no media module ran: clear air).
  if (ctx.media_active && view.medium.present) block.fog_kt = glm::vec4(view.medium.medium.extinction_per_m, 0.0f);
  // Trilinear between voxel centres, clamped at the edges: the stencil of gather_ray (the shader
  // reads kappa per voxel with texelFetch).
  const render::DeferredInput inputs[] = {{"clouds-medium", s.textures[0], ctx.linear_clamp},
                                          {"clouds-i0", s.textures[1], ctx.linear_clamp},
                                          {"clouds-sky-r", s.textures[2], ctx.linear_clamp},
                                          {"clouds-sky-g", s.textures[3], ctx.linear_clamp},
                                          {"clouds-sky-b", s.textures[4], ctx.linear_clamp}};
  auto out = s.pass.add(graph, view, ctx, inputs, block);
  BRUME_TRY(out);
  return {};
}

CloudsBakeState CloudsModule::bake_state() const {
  const Impl& s = *impl_;
  CloudsBakeState st;
  st.baking = s.job != nullptr;
  st.fraction = s.job ? s.job->fraction.load() : 1.0;
  st.bakes_done = s.bakes_done;
  st.have_bake = s.kernel_data->bake != nullptr;
  if (st.have_bake) st.last = s.kernel_data->bake->report;
  st.last_error = s.last_error;
  return st;
}

void CloudsModule::wait_for_bake() { impl_->collect(true); }

std::shared_ptr<const CloudsFrameBake> CloudsModule::current_bake() const { return impl_->kernel_data->bake; }

std::vector<render::ParameterInfo> CloudsModule::parameter_infos() const {
  using Kind = render::ParameterInfo::Kind;
  return {
      {std::string(kView), Kind::choice, 0, 0, {"full", "single-scattering", "diffusion"},
       "the gather's terms: single scattering of sun and sky plus the diffusion's in-scattering, or one of them"},
      {std::string(kSubsteps), Kind::integer, 1, 64, {}, "pieces per voxel segment of the view ray (source at each midpoint)"},
      {std::string(kRays), Kind::number, 1.5, 8.0, {}, "incident-radiance rays per smallest voxel edge (a change re-bakes)"},
  };
}

std::string CloudsModule::parameter_value(std::string_view name) const {
  const CloudsModuleDesc& d = impl_->desc;
  if (name == kView) return d.view == CloudsView::full ? "full" : (d.view == CloudsView::single_scattering ? "single-scattering" : "diffusion");
  if (name == kSubsteps) return std::to_string(d.substeps);
  if (name == kRays) return render::format_number_parameter(d.bake.incident.rays_per_voxel);
  return {};
}

Status CloudsModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr)
    return make_error(code(CloudsErrc::invalid_settings), "{}: no such clouds parameter (known: {}, {}, {})", name, kView, kSubsteps, kRays);
  CloudsModuleDesc& d = impl_->desc;
  if (name == kView) {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    d.view = static_cast<CloudsView>(*i);
  } else if (name == kSubsteps) {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    d.substeps = static_cast<std::uint32_t>(*n);
  } else {
    auto x = render::parse_number_parameter(*info, value);
    BRUME_TRY(x);
    d.bake.incident.rays_per_voxel = *x;
  }
  return {};
}

}  // namespace brume::clouds

// CloudsModule: change detection, the asynchronous bake, the 3-D texture upload, the clouds-gather pass.
#include "brume/clouds/clouds_module.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <optional>

#include <glm/geometric.hpp>

#include "brume/base/log.hpp"
#include "brume/clouds/clouds_error.hpp"
#include "brume/clouds/clouds_passes_shaders.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"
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
constexpr std::string_view kSun = "clouds.sun";
constexpr std::string_view kAzimuth = "clouds.sun_azimuth_deg";
constexpr std::string_view kElevation = "clouds.sun_elevation_deg";
constexpr std::string_view kDensityScale = "clouds.density_scale";
constexpr std::string_view kAlbedo = "clouds.albedo";
constexpr std::string_view kG = "clouds.g";
constexpr std::string_view kClearAir = "clouds.clear_air_iterations";
constexpr std::string_view kTolerance = "clouds.tolerance";
constexpr std::string_view kLowDensity = "clouds.low_density";
constexpr std::size_t kMaxRecords = 256;
constexpr double kDegrees = 180.0 / std::numbers::pi;
// Below half a degree the sun's ray through the grid is nearly horizontal everywhere.
constexpr double kMinElevationDeg = 0.5, kMaxElevationDeg = 90.0;

// y up: towards the sun = (cos e sin az, sin e, cos e cos az); the light travels the other way.
glm::dvec3 travel_from_angles(double azimuth_deg, double elevation_deg) {
  const double az = azimuth_deg / kDegrees, el = elevation_deg / kDegrees;
  return -glm::dvec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}
double azimuth_deg_of(const glm::dvec3& travel) {
  const double az = std::atan2(-travel.x, -travel.z) * kDegrees;
  return az < 0.0 ? az + 360.0 : az;
}
double elevation_deg_of(const glm::dvec3& travel) { return std::asin(std::clamp(-travel.y, -1.0, 1.0)) * kDegrees; }

// Everything a bake depends on: the bake is redone when any of it differs.
struct BakeKey {
  scene::CloudVolume volume;
  std::uint32_t size[3] = {0, 0, 0};
  std::vector<float> values;  // the grid's densities
  glm::vec3 sun_travel{0.0f, -1.0f, 0.0f};
  glm::vec3 sun_irradiance{0.0f};
  glm::vec3 sky_zenith{0.0f}, sky_horizon{0.0f};
  double rays_per_voxel = 2.0;
  std::uint32_t clear_air_iterations = 0;
  double tolerance = 1e-8;
  bool low_density = false;  // the bake builds the cube field

  // Everything but the densities.
  [[nodiscard]] bool same_parameters(const BakeKey& o) const {
    const scene::CloudVolume& a = volume;
    const scene::CloudVolume& b = o.volume;
    return a.bounds_min_m == b.bounds_min_m && a.bounds_max_m == b.bounds_max_m && a.extinction_per_m == b.extinction_per_m &&
           a.albedo == b.albedo && a.g == b.g && size[0] == o.size[0] && size[1] == o.size[1] && size[2] == o.size[2] &&
           sun_travel == o.sun_travel && sun_irradiance == o.sun_irradiance &&
           sky_zenith == o.sky_zenith && sky_horizon == o.sky_horizon && rays_per_voxel == o.rays_per_voxel &&
           clear_air_iterations == o.clear_air_iterations && tolerance == o.tolerance && low_density == o.low_density;
  }
};

// What differs between the bake before and this one, for the bake report.
std::string describe_change(const std::optional<BakeKey>& before, const BakeKey& k) {
  if (!before) return "first bake";
  const BakeKey& b = *before;
  std::string out;
  const auto add = [&](bool differs, std::string_view what) {
    if (!differs) return;
    if (!out.empty()) out += ", ";
    out += what;
  };
  add(b.sun_travel != k.sun_travel, "sun direction");
  add(b.sun_irradiance != k.sun_irradiance, "sun irradiance");
  add(b.sky_zenith != k.sky_zenith || b.sky_horizon != k.sky_horizon, "sky");
  add(b.volume.bounds_min_m != k.volume.bounds_min_m || b.volume.bounds_max_m != k.volume.bounds_max_m, "cloud box");
  add(b.size[0] != k.size[0] || b.size[1] != k.size[1] || b.size[2] != k.size[2] || b.values != k.values, "density grid");
  add(b.volume.extinction_per_m != k.volume.extinction_per_m, "extinction");
  add(b.volume.albedo != k.volume.albedo, "albedo");
  add(b.volume.g != k.volume.g, "g");
  add(b.rays_per_voxel != k.rays_per_voxel, "rays per voxel");
  add(b.clear_air_iterations != k.clear_air_iterations, "clear-air iterations");
  add(b.tolerance != k.tolerance, "solver tolerance");
  add(b.low_density != k.low_density, "low-density segments");
  return out.empty() ? "retry" : out;
}

constexpr std::string_view kStages[] = {"", "incident", "solve", "clear-air", "cube-field"};
// The cube field's share of the progress bar when the bake builds one (measured: about as long as
// the rest of a small cloud's bake).
constexpr double kCubeFieldShare = 0.5;
int stage_index(std::string_view stage) {
  for (int i = 1; i < 5; ++i)
    if (kStages[i] == stage) return i;
  return 0;
}

// A bake in flight: written by the job, read by the module after `done`.
struct BakeJob {
  std::atomic<bool> done{false};
  std::atomic<double> fraction{0.0};
  std::atomic<int> stage{0};  // index into kStages
  std::optional<Result<CloudsFrameBake>> result;
  jobs::JobHandle handle;
  std::uint64_t started_frame = 0;
  std::string trigger;
  double wall_ms = 0.0;  // the whole job: bake_cloud_frame and the cube field
};

}  // namespace

struct CloudsModule::Impl {
  CloudsModuleDesc desc;
  rhi::Device* device = nullptr;
  jobs::JobSystem* jobs = nullptr;
  render::DeferredPass pass;
  std::shared_ptr<CloudsKernelData> kernel_data = std::make_shared<CloudsKernelData>();
  std::array<rhi::TextureHandle, kFrameTextures> textures{};
  rhi::TextureHandle field_texture{};  // the bake's cube field (one zero texel without it)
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
  std::uint64_t frame = 0;                    // this frame's FrameView::frame
  std::optional<CloudsBakeRecord> unshown;    // the drawn bake's record until its upload
  std::vector<CloudsBakeRecord> records;      // finished, oldest first

  // The panel's overrides of the scene.
  bool sun_from_angles = false;
  double azimuth_deg = 0.0, elevation_deg = 45.0;
  double density_scale = 1.0;
  std::optional<double> albedo, g;
  glm::dvec3 scene_sun_travel{0.0, -1.0, 0.0};  // the frame's sun, for reading the angles back
  std::optional<scene::CloudVolume> scene_volume;

  void keep(CloudsBakeRecord r) {
    records.push_back(std::move(r));
    if (records.size() > kMaxRecords) records.erase(records.begin());
  }

  ~Impl() {
    collect(true);
    if (device != nullptr)
      for (auto t : textures) (void)device->destroy(t);
    if (device != nullptr) (void)device->destroy(field_texture);
  }

  void start_bake(const BakeKey& key, CloudMedium medium, std::array<CloudLighting, 3> lighting) {
    auto j = std::make_shared<BakeJob>();
    CloudBakeSettings settings = desc.bake;
    settings.progress = nullptr;
    settings.incident.rays_per_voxel = key.rays_per_voxel;
    settings.clear_air_iterations = key.clear_air_iterations;
    settings.solver.solve.tolerance = key.tolerance;
    j->started_frame = frame;
    j->trigger = describe_change(drawn, key);
    CloudsBakeProgress user = desc.on_progress;
    jobs::JobSystem* js = jobs;
    // The cube field's cubes march as the frame's gather does.
    std::optional<CubeFieldSettings> field;
    if (key.low_density) field = desc.cube_field;
    GatherSettings field_gather;
    field_gather.substeps = desc.substeps;
    auto fn = [j, settings, user, js, field, field_gather, medium = std::move(medium), lighting]() {
      const auto t0 = std::chrono::steady_clock::now();
      const double bake_share = field ? 1.0 - kCubeFieldShare : 1.0;
      const CloudsBakeProgress progress = [&](std::string_view stage, double f) {
        j->fraction.store(bake_share * f);
        j->stage.store(stage_index(stage));
        if (user) user(stage, bake_share * f);
      };
      try {
        j->result.emplace(bake_cloud_frame(medium, lighting, settings, js, progress));
        if (field && j->result->ok()) {
          progress("cube-field", 1.0);
          CloudsFrameBake& b = j->result->value();
          auto f = build_cube_field(b.fields(), b.lighting, field_gather, *field, js ? jobs::ParallelFor(*js) : jobs::ParallelFor());
          if (f.ok()) b.cube_field = std::move(*f);
          else j->result.emplace(f.error());
          j->fraction.store(1.0);
          if (user) user("cube-field", 1.0);
        }
      } catch (const std::exception& e) {
        j->result.emplace(make_error(code(CloudsErrc::invalid_settings), "clouds: the bake threw: {}", e.what()));
      }
      j->wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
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
    // A bake collected before its predecessor was ever drawn: that one is kept unshown.
    if (unshown) keep(std::move(*unshown));
    unshown.reset();
    CloudsBakeRecord record;
    record.started_frame = j->started_frame;
    record.trigger = j->trigger;
    record.bake_ms = j->wall_ms;
    if (j->result && j->result->ok()) {
      kernel_data->bake = std::make_shared<const CloudsFrameBake>(std::move(j->result->value()));
      drawn = std::move(in_flight);
      uploaded = false;
      last_error.clear();
      const CloudsBakeReport& r = kernel_data->bake->report;
      record.report = r;
      record.cube_field_ms = kernel_data->bake->cube_field.build_ms;
      unshown = std::move(record);
      BRUME_LOG_INFO("clouds: baked {}x{}x{} in {:.0f} ms (incident {:.0f}, solve {:.0f}; cycles {} {} {})", r.size[0],
                     r.size[1], r.size[2], r.total_ms, r.incident_ms, r.solve_ms, r.cycles[0], r.cycles[1], r.cycles[2]);
    } else {
      last_error = j->result ? j->result->error().message : std::string("clouds: the bake produced nothing");
      BRUME_LOG_WARN("clouds: bake failed: {}", last_error);
      record.error = last_error;
      keep(std::move(record));
      // Not retried until the inputs change again.
      drawn = std::move(in_flight);
    }
    in_flight.reset();
  }

  Status upload() {
    const auto t0 = std::chrono::steady_clock::now();
    BRUME_TRY(upload_textures());
    if (unshown) {
      unshown->upload_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      unshown->shown_frame = frame;
      keep(std::move(*unshown));
      unshown.reset();
    }
    return {};
  }

  Status upload_textures() {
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
    const auto field_size = cube_field_texture_size(b.cube_field);
    auto field = render::create_float_table(*device,
                                            {.name = "clouds-cube-field",
                                             .type = rhi::TextureType::tex3d,
                                             .width = field_size[0],
                                             .height = field_size[1],
                                             .depth = field_size[2],
                                             .channels = 4,
                                             .first_channel = 0},
                                            cube_field_texels(b.cube_field));
    if (!field.ok()) {
      for (auto h : fresh) (void)device->destroy(h);
      return field.error();
    }
    for (auto t : textures) (void)device->destroy(t);
    (void)device->destroy(field_texture);
    textures = fresh;
    field_texture = *field;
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
  BRUME_TRY(validate(impl_->desc.cube_field));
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
  s.frame = view.frame;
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
  s.scene_volume = *volume;
  key.volume = *volume;
  key.volume.extinction_per_m = static_cast<float>(volume->extinction_per_m * s.density_scale);
  if (s.albedo) key.volume.albedo = static_cast<float>(*s.albedo);
  if (s.g) key.volume.g = static_cast<float>(*s.g);
  std::copy(std::begin(grid->size), std::end(grid->size), key.size);
  if (!view.directional_lights.direction.empty()) {
    key.sun_travel = view.directional_lights.direction[0];
    key.sun_irradiance = view.directional_lights.irradiance_w_per_m2[0];
    s.scene_sun_travel = glm::normalize(glm::dvec3(key.sun_travel));
  }
  if (s.sun_from_angles) key.sun_travel = glm::vec3(travel_from_angles(s.azimuth_deg, s.elevation_deg));
  if (view.sky.present) {
    key.sky_zenith = view.sky.zenith_radiance_w_per_m2_sr;
    key.sky_horizon = view.sky.horizon_radiance_w_per_m2_sr;
  }
  key.rays_per_voxel = s.desc.bake.incident.rays_per_voxel;
  key.clear_air_iterations = s.desc.bake.clear_air_iterations;
  key.tolerance = s.desc.bake.solver.solve.tolerance;
  key.low_density = s.desc.low_density;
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
  // The segments need the field; until a bake with it is drawn the frame has none.
  const CubeField& field = b.cube_field;
  if (s.desc.low_density && !field.empty()) {
    const GatherSettings band{};
    const double h_min = std::min({b.medium.spacing_m.x, b.medium.spacing_m.y, b.medium.spacing_m.z});
    block.low_density = glm::vec4(1.0f, static_cast<float>(band.low_density_below), static_cast<float>(band.low_density_blend),
                                  static_cast<float>(h_min));
    block.field_size = glm::ivec4(static_cast<int>(field.size[0]), static_cast<int>(field.size[1]), static_cast<int>(field.size[2]),
                                  field.bands);
    block.field_spacing = glm::vec4(glm::vec3(field.spacing_m), 0.0f);
  }
  // Trilinear between voxel centres, clamped at the edges: the stencil of gather_ray (the shader
  // reads kappa per voxel with texelFetch).
  const render::DeferredInput inputs[] = {{"clouds-medium", s.textures[0], ctx.linear_clamp},
                                          {"clouds-i0", s.textures[1], ctx.linear_clamp},
                                          {"clouds-sky-r", s.textures[2], ctx.linear_clamp},
                                          {"clouds-sky-g", s.textures[3], ctx.linear_clamp},
                                          {"clouds-sky-b", s.textures[4], ctx.linear_clamp},
                                          {"clouds-cube-field", s.field_texture, ctx.linear_clamp}};
  auto out = s.pass.add(graph, view, ctx, inputs, block);
  BRUME_TRY(out);
  return {};
}

CloudsBakeState CloudsModule::bake_state() const {
  const Impl& s = *impl_;
  CloudsBakeState st;
  st.baking = s.job != nullptr;
  st.fraction = s.job ? s.job->fraction.load() : 1.0;
  if (s.job) {
    st.stage = std::string(kStages[s.job->stage.load()]);
    st.finished = s.job->done.load();
  }
  st.bakes_done = s.bakes_done;
  st.have_bake = s.kernel_data->bake != nullptr;
  if (st.have_bake) st.last = s.kernel_data->bake->report;
  st.last_error = s.last_error;
  return st;
}

void CloudsModule::wait_for_bake() { impl_->collect(true); }

std::shared_ptr<const CloudsFrameBake> CloudsModule::current_bake() const { return impl_->kernel_data->bake; }

std::vector<CloudsBakeRecord> CloudsModule::bake_records() const { return impl_->records; }

std::optional<glm::dvec3> CloudsModule::sun_travel_override() const {
  if (!impl_->sun_from_angles) return std::nullopt;
  return travel_from_angles(impl_->azimuth_deg, impl_->elevation_deg);
}

std::vector<render::ParameterInfo> CloudsModule::parameter_infos() const {
  using Kind = render::ParameterInfo::Kind;
  return {
      {std::string(kView), Kind::choice, 0, 0, {"full", "single-scattering", "diffusion"},
       "the gather's terms: single scattering of sun and sky plus the diffusion's in-scattering, or one of them"},
      {std::string(kSubsteps), Kind::integer, 1, 64, {}, "pieces per voxel segment of the view ray (source at each midpoint)"},
      {std::string(kRays), Kind::number, 1.5, 8.0, {}, "incident-radiance rays per smallest voxel edge (a change re-bakes)"},
      {std::string(kSun), Kind::choice, 0, 0, {"scene", "angles"},
       "the cloud's sun direction: the scene's sun, or clouds.sun_azimuth_deg / clouds.sun_elevation_deg (re-bakes)"},
      {std::string(kAzimuth), Kind::number, 0.0, 360.0, {},
       "degrees, towards the sun (cos e sin az, sin e, cos e cos az), y up; sets clouds.sun to angles (re-bakes)"},
      {std::string(kElevation), Kind::number, kMinElevationDeg, kMaxElevationDeg, {},
       "degrees above the horizon; sets clouds.sun to angles (re-bakes)"},
      {std::string(kDensityScale), Kind::number, 0.05, 20.0, {}, "times the CloudVolume's extinction (re-bakes)"},
      {std::string(kAlbedo), Kind::number, 0.0, 1.0, {}, "single-scattering albedo, replaces the CloudVolume's (re-bakes)"},
      {std::string(kG), Kind::number, -0.9, 0.95, {}, "Henyey-Greenstein g, replaces the CloudVolume's (re-bakes)"},
      {std::string(kClearAir), Kind::integer, 0, 2, {},
       "clear-air iterations: the border voxels' viewing cubes fed back, re-solved (costly on big clouds; re-bakes)"},
      {std::string(kTolerance), Kind::number, 1e-10, 1e-3, {}, "the multigrid's relative residual to stop at (re-bakes)"},
      {std::string(kLowDensity), Kind::boolean, 0, 1, {},
       "the low-density segments: thin voxels' multiple scattering from a field of viewing cubes (re-bakes)"},
  };
}

std::string CloudsModule::parameter_value(std::string_view name) const {
  const Impl& s = *impl_;
  const CloudsModuleDesc& d = s.desc;
  const auto number = [](double x) { return render::format_number_parameter(x); };
  if (name == kView) return d.view == CloudsView::full ? "full" : (d.view == CloudsView::single_scattering ? "single-scattering" : "diffusion");
  if (name == kSubsteps) return std::to_string(d.substeps);
  if (name == kRays) return number(d.bake.incident.rays_per_voxel);
  if (name == kSun) return s.sun_from_angles ? "angles" : "scene";
  if (name == kAzimuth) return number(s.sun_from_angles ? s.azimuth_deg : azimuth_deg_of(s.scene_sun_travel));
  if (name == kElevation) return number(s.sun_from_angles ? s.elevation_deg : elevation_deg_of(s.scene_sun_travel));
  if (name == kDensityScale) return number(s.density_scale);
  if (name == kAlbedo) return number(s.albedo ? *s.albedo : (s.scene_volume ? s.scene_volume->albedo : scene::CloudVolume{}.albedo));
  if (name == kG) return number(s.g ? *s.g : (s.scene_volume ? s.scene_volume->g : scene::CloudVolume{}.g));
  if (name == kClearAir) return std::to_string(d.bake.clear_air_iterations);
  if (name == kTolerance) return number(d.bake.solver.solve.tolerance);
  if (name == kLowDensity) return render::format_boolean_parameter(d.low_density);
  return {};
}

Status CloudsModule::set_parameter(std::string_view name, std::string_view value) {
  const auto infos = parameter_infos();
  const render::ParameterInfo* info = render::find_parameter(infos, name);
  if (info == nullptr) {
    std::string known;
    for (const auto& i : infos) known += (known.empty() ? "" : ", ") + i.name;
    return make_error(code(CloudsErrc::invalid_settings), "{}: no such clouds parameter (known: {})", name, known);
  }
  Impl& s = *impl_;
  CloudsModuleDesc& d = s.desc;
  if (info->kind == render::ParameterInfo::Kind::boolean) {
    auto b = render::parse_boolean_parameter(*info, value);
    BRUME_TRY(b);
    d.low_density = *b;
    return {};
  }
  if (info->kind == render::ParameterInfo::Kind::choice) {
    auto i = render::parse_choice_parameter(*info, value);
    BRUME_TRY(i);
    if (name == kView) d.view = static_cast<CloudsView>(*i);
    else if (*i == 1 && !s.sun_from_angles) {
      // Start from the frame's sun, so switching alone does not move it.
      s.azimuth_deg = azimuth_deg_of(s.scene_sun_travel);
      s.elevation_deg = std::clamp(elevation_deg_of(s.scene_sun_travel), kMinElevationDeg, kMaxElevationDeg);
      s.sun_from_angles = true;
    } else {
      s.sun_from_angles = *i == 1;
    }
    return {};
  }
  if (info->kind == render::ParameterInfo::Kind::integer) {
    auto n = render::parse_integer_parameter(*info, value);
    BRUME_TRY(n);
    if (name == kSubsteps) d.substeps = static_cast<std::uint32_t>(*n);
    else d.bake.clear_air_iterations = static_cast<std::uint32_t>(*n);
    return {};
  }
  auto x = render::parse_number_parameter(*info, value);
  BRUME_TRY(x);
  if (name == kRays) {
    d.bake.incident.rays_per_voxel = *x;
  } else if (name == kAzimuth || name == kElevation) {
    if (!s.sun_from_angles) {
      s.azimuth_deg = azimuth_deg_of(s.scene_sun_travel);
      s.elevation_deg = std::clamp(elevation_deg_of(s.scene_sun_travel), kMinElevationDeg, kMaxElevationDeg);
      s.sun_from_angles = true;
    }
    (name == kAzimuth ? s.azimuth_deg : s.elevation_deg) = *x;
  } else if (name == kDensityScale) {
    s.density_scale = *x;
  } else if (name == kAlbedo) {
    s.albedo = *x;
  } else if (name == kG) {
    s.g = *x;
  } else {
    d.bake.solver.solve.tolerance = *x;
  }
  return {};
}

}  // namespace brume::clouds

// SandboxSession: scene set-up and the per-frame simulate -> transforms -> extract -> render sequence.
#include "sandbox_session.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "brume/base/log.hpp"
#include "brume/clouds/clouds_module.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/render/extract.hpp"
#include "brume/scene/camera_path_json.hpp"
#include "brume/scene/procedural_scenes.hpp"
#include "module_setup.hpp"
#include "sandbox_parameters.hpp"
#include "scene_catalog.hpp"

namespace brume::sandbox {

Result<std::unique_ptr<SandboxSession>> SandboxSession::create(const CliOptions& o, rhi::Device& device,
                                                              jobs::JobSystem& jobs) {
  return create(o, device, jobs, make_sandbox_modules());
}

Result<std::unique_ptr<SandboxSession>> SandboxSession::create(
    const CliOptions& o, rhi::Device& device, jobs::JobSystem& jobs,
    std::vector<std::unique_ptr<render::RenderModule>> modules) {
  auto s = std::unique_ptr<SandboxSession>(new SandboxSession());
  s->options_ = o;
  s->device_ = &device;
  if (const auto e = default_exposure(o.scene)) s->settings_.exposure = *e;
  auto scene_data = load_scene(o.scene, 1);
  BRUME_TRY(scene_data);
  s->scene_ = std::move(scene_data).value();
  Result<scene::CameraPath> path =
      o.camera_path.empty() ? default_camera_path(o.scene, s->scene_) : scene::load_camera_path(o.camera_path);
  BRUME_TRY(path);
  s->sampler_ = std::make_unique<scene::CameraPathSampler>(*path);
  if (scene::find_procedural_scene(o.scene) != nullptr) {
    auto animation = scene::procedural_scene_animation(o.scene, s->scene_, 1);  // load_scene's seed
    BRUME_TRY(animation);
    s->animation_ = std::move(animation).value();
  }
  BRUME_TRY(s->gpu_.upload(device, s->scene_));
  auto inst = render::spawn_scene(s->scene_, s->registry_);
  BRUME_TRY(inst);
  s->instance_ = std::move(inst).value();
  auto renderer = render::Renderer::create(device, jobs, s->gpu_,
                                           {.width = o.width,
                                            .height = o.height,
                                            .exposure = s->settings_.exposure,
                                            .max_shadow_resolution = o.max_shadow_resolution});
  BRUME_TRY(renderer);
  s->renderer_ = std::move(renderer).value();
  std::vector<render::RenderModule*> module_list;
  for (auto& m : modules) {
    module_list.push_back(m.get());
    BRUME_TRY(s->renderer_->add_module(std::move(m)));
  }
  SandboxSession* self = s.get();
  auto catalog = make_sandbox_catalog(s->settings_, [self] { return self->medium(); }, o.scene, module_list);
  BRUME_TRY(catalog);
  s->parameters_ = std::move(catalog).value();
  BRUME_TRY(s->parameters_.apply(o.sets));
  return s;
}

SandboxSession::~SandboxSession() {
  renderer_.reset();
  if (device_ != nullptr) gpu_.release(*device_);
}

double SandboxSession::path_duration_s() const {
  return sampler_->path().end_time_s() - sampler_->path().start_time_s();
}

scene::ParticipatingMedium* SandboxSession::medium() {
  // instance_.media also holds the scene's LPV and cloud volumes.
  for (ecs::Entity e : instance_.media)
    if (auto* m = registry_.try_get<scene::ParticipatingMedium>(e)) return m;
  return nullptr;
}

void SandboxSession::apply_cloud_sun() {
  const auto* clouds = dynamic_cast<const clouds::CloudsModule*>(renderer_->module("clouds"));
  const std::optional<glm::dvec3> travel = clouds != nullptr ? clouds->sun_travel_override() : std::nullopt;
  if (!travel) return;
  // The whole frame (shadows, fog, surfaces) then sees the sun the cloud is baked for. The light
  // shines along its node's -Z; the rotation taking -Z to `travel` (the sun is a root node in
  // every procedural scene, so its local rotation is its world rotation).
  const glm::dvec3 from(0.0, 0.0, -1.0);
  const double c = glm::dot(from, *travel);
  const glm::dquat q = c < -1.0 + 1e-12 ? glm::dquat(0.0, 0.0, 1.0, 0.0)
                                        : glm::normalize(glm::dquat(1.0 + c, glm::cross(from, *travel)));
  bool done = false;
  registry_.view<const scene::DirectionalLight>().each([&](ecs::Entity e, const scene::DirectionalLight&) {
    if (done) return;
    if (auto* tr = registry_.try_get<scene::Transform>(e)) tr->rotation = glm::quat(q);
    done = true;
  });
}

Status SandboxSession::apply_animation(double time_s) {
  for (const scene::NodeTranslationTrack& t : animation_.translations)
    registry_.get<scene::Transform>(instance_.nodes[static_cast<std::size_t>(t.node)]).translation_m = scene::translation_at(t, time_s);
  for (const scene::NodeRotationTrack& r : animation_.rotations)
    registry_.get<scene::Transform>(instance_.nodes[static_cast<std::size_t>(r.node)]).rotation = r.rotation(time_s);
  for (const scene::SlimeMeshTrack& m : animation_.slimes)
    BRUME_TRY(gpu_.replace_mesh(*device_, static_cast<std::size_t>(m.mesh), scene::slime_mesh_at(m, time_s)));
  return {};
}

CameraPose SandboxSession::path_pose(double time_s) const {
  const scene::CameraSample s = sampler_->sample(time_s);
  return {s.position_m, s.orientation, s.vertical_fov_rad};
}

Status SandboxSession::render_frame(std::uint64_t index, double time_s, const std::optional<CameraPose>& pose) {
  // Simulate: the camera path (or the free-fly controller) writes the camera's components.
  const CameraPose p = pose ? *pose : path_pose(time_s);
  const ecs::Entity camera = instance_.camera;
  auto& tr = registry_.get<scene::Transform>(camera);
  tr.translation_m = glm::vec3(p.position_m);
  tr.rotation = glm::quat(p.orientation);
  registry_.get<scene::Camera>(camera).vertical_fov_rad = static_cast<float>(p.vertical_fov_rad);
  renderer_->set_exposure(settings_.exposure);
  renderer_->set_wireframe(settings_.wireframe);
  for (const ModuleSwitch& m : settings_.modules) renderer_->set_module_enabled(m.module, m.enabled);
  apply_cloud_sun();
  BRUME_TRY(apply_animation(time_s));
  BRUME_TRY(render::update_world_transforms(registry_));
  BRUME_TRY(render::extract_frame(registry_, {camera, renderer_->width(), renderer_->height(), index, time_s}, view_));
  return renderer_->render(registry_, view_);
}

}  // namespace brume::sandbox

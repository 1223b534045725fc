#include "figure_frame.hpp"

#include <cstring>

#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/scene/camera.hpp"
#include "brume/scene/transform.hpp"
#include "brume/translucent_brdf/translucent_brdf_error.hpp"

namespace brume::figures {

Result<std::unique_ptr<FigureFrame>> FigureFrame::create(rhi::Device& device, jobs::JobSystem& jobs, const scene::SceneData& scene,
                                                         const render::RendererDesc& desc,
                                                         std::vector<std::unique_ptr<render::RenderModule>> modules) {
  std::unique_ptr<FigureFrame> f(new FigureFrame(device));
  BRUME_TRY(f->gpu_.upload(device, scene));
  auto inst = render::spawn_scene(scene, f->registry_);
  BRUME_TRY(inst);
  f->inst_ = std::move(inst).value();
  auto r = render::Renderer::create(device, jobs, f->gpu_, desc);
  BRUME_TRY(r);
  f->renderer_ = std::move(r).value();
  for (auto& m : modules) BRUME_TRY(f->renderer_->add_module(std::move(m)));
  return f;
}

FigureFrame::~FigureFrame() {
  renderer_.reset();  // its resources go before the meshes it drew
  gpu_.release(device_);
}

Status FigureFrame::render(const FigureCamera& camera) {
  auto& tr = registry_.get<scene::Transform>(inst_.camera);
  tr.translation_m = glm::vec3(camera.eye);
  tr.rotation = glm::quat(camera.orientation);
  registry_.get<scene::Camera>(inst_.camera).vertical_fov_rad = static_cast<float>(camera.vertical_fov_rad);
  BRUME_TRY(render::update_world_transforms(registry_));
  render::FrameView view;
  BRUME_TRY(render::extract_frame(registry_, {inst_.camera, renderer_->width(), renderer_->height(), frame_, 0.0}, view));
  ++frame_;
  return renderer_->render(registry_, view);
}

Result<std::vector<float>> FigureFrame::scene_color() const {
  const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
  if (color == nullptr) return make_error(translucent_brdf::TranslucentBrdfErrc::tool_input, "figure frame: no SceneColor on the blackboard");
  auto bytes = device_.read_texture(render::texture_of(renderer_->graph().resource(color->color).backend_id));
  BRUME_TRY(bytes);
  const std::size_t texels = std::size_t{renderer_->width()} * renderer_->height();
  if (bytes->size() != texels * 16)
    return make_error(translucent_brdf::TranslucentBrdfErrc::tool_input,
                      "figure frame: SceneColor holds {} bytes, not the {} of rgba32f", bytes->size(), texels * 16);
  std::vector<float> px(texels * 4);
  std::memcpy(px.data(), bytes->data(), bytes->size());
  return px;
}

}  // namespace brume::figures

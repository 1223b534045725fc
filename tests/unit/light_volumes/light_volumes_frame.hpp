// The light-volume test frame, shared by the null-device suite and the GL suite: a floor under a
// slatted roof of three boxes, one shadowed light (point, spot or directional) in fog, sky above the
// horizon, rendered through the whole Renderer with LightVolumesModule alone; and its CPU reference
// per pixel, built from the frame's own shadow map read back here (never in the module): the
// light-volume mesh of every face (build_light_volume_mesh, double), the ray's lit intervals to
// the pixel's scene depth (lit_intervals), cut to the spot's cone or the cascade's view-depth slab
// (spot_cone_interval in double), and Σ La over them in double (point_inscatter /
// directional_inscatter, exact HG).
#pragma once

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <memory>
#include <vector>

#include "brume/airlight/airlight_module.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/light_volumes/directional_inscatter.hpp"
#include "brume/light_volumes/light_volume_draw.hpp"
#include "brume/light_volumes/light_volume_mesh.hpp"
#include "brume/light_volumes/light_volumes_module.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/light_volumes/shadow_face.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/render/shadow_maps.hpp"
#include "brume/scene/camera_path.hpp"

namespace brume::light_volumes::test {

inline constexpr std::uint32_t kFrameW = 160, kFrameH = 90;
inline constexpr std::uint32_t kShadowRes = 64;

enum class LightKind { point, spot, directional };

struct FrameCase {
  const char* name;
  LightKind kind;
  float g;
  glm::dvec3 eye;
  glm::dvec3 target;
};

// The eye outside every volume (spot, from the side) and inside one (point: the eye is lit; spot:
// under the lamp inside its cone; directional: in the sunlit air), g across the range.
inline const FrameCase kFrameCases[] = {
    {"point, eye in its lit volume, g = 0.5", LightKind::point, 0.5f, {0.0, 1.5, 2.0}, {0.0, 2.5, -8.0}},
    {"point, g = 0", LightKind::point, 0.0f, {0.0, 1.5, 2.0}, {0.0, 2.5, -8.0}},
    {"spot, eye outside, g = 0.9", LightKind::spot, 0.9f, {7.0, 1.5, 0.0}, {0.0, 2.0, -8.0}},
    {"spot, eye inside its cone, g = -0.5", LightKind::spot, -0.5f, {0.3, 1.2, -7.0}, {0.0, 0.5, -14.0}},
    {"directional, eye in sunlit air, g = 0.5", LightKind::directional, 0.5f, {0.0, 1.5, 4.0}, {0.0, 2.0, -8.0}},
};

inline constexpr glm::vec3 kLampPos{0.0f, 5.0f, -8.0f};
inline constexpr float kKt = 0.06f;

inline void add_box(scene::SceneData& s, glm::vec3 lo, glm::vec3 hi) {
  scene::Primitive p;
  p.positions = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                 {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  p.normals.assign(8, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  p.material = 0;
  s.meshes.push_back({"box", {p}});
  scene::Node n;
  n.name = "box";
  n.mesh = static_cast<std::int32_t>(s.meshes.size() - 1);
  s.nodes.push_back(n);
}

inline scene::SceneData frame_scene(LightKind kind, bool shadowed = true) {
  scene::SceneData s;
  scene::Material m;
  m.name = "grey";
  m.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  s.materials.push_back(m);
  scene::Primitive floor;
  floor.positions = {{-30, 0, -40}, {30, 0, -40}, {30, 0, 20}, {-30, 0, 20}};
  floor.normals.assign(4, glm::vec3(0, 1, 0));
  floor.indices = {0, 2, 1, 0, 3, 2};
  s.meshes.push_back({"floor", {floor}});
  scene::Node fn;
  fn.name = "floor";
  fn.mesh = 0;
  s.nodes.push_back(fn);
  // Three slats 3.2 m up, 0.5 m wide with 0.5 m gaps: shafts below the lamp.
  for (int i = -1; i <= 1; ++i) {
    const auto x = static_cast<float>(i);
    add_box(s, {x - 0.25f, 3.1f, -10.0f}, {x + 0.25f, 3.3f, -6.0f});
  }
  scene::LightShadow shadow{shadowed, kShadowRes};
  scene::Node ln;
  ln.name = "light";
  ln.light = 0;
  if (kind == LightKind::point) {
    s.lights.push_back({"lamp", scene::PointLight{glm::vec3(40.0f), 0.0f, shadow}});
    ln.local.translation_m = kLampPos;
  } else if (kind == LightKind::spot) {
    s.lights.push_back({"spot", scene::SpotLight{glm::vec3(60.0f), 0.0f, 0.3f, 0.6f, shadow}});
    ln.local.translation_m = kLampPos;
    ln.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(kLampPos), {0.3, 0.0, -8.5}));
  } else {
    s.lights.push_back({"sun", scene::DirectionalLight{glm::vec3(2.0f), 0.0f, shadow}});
    ln.local.rotation = glm::quat(scene::look_at_rotation({0.0, 0.0, 0.0}, {0.35, -1.0, 0.25}));
  }
  s.nodes.push_back(ln);
  s.cameras.push_back(scene::Camera{});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  scene::ParticipatingMedium medium;
  medium.extinction_per_m = glm::vec3(kKt);
  medium.phase_mode = scene::PhaseMode::exact;
  s.media.push_back(medium);
  return s;
}

// What a frame leaves for the reference: the in-scatter target, the G-buffer depth, the shadow maps.
struct FrameResult {
  std::vector<float> inscatter;  // rgba per pixel, rows from the bottom
  std::vector<float> depth;      // window depth per pixel
  std::vector<float> shadow;     // the depth array, layer after layer
  render::ShadowMaps maps;
  render::CameraView camera;
  int faces = 0;
};

class LightVolumesFrame {
 public:
  struct Options {
    LightVolumesModuleDesc desc{};
    bool shadowed = true;        // the light casts a shadow (a map on the blackboard)
    bool light_volumes = true;   // LightVolumesModule added
    bool airlight = false;       // AirlightModule added before it, with small tables (its values are not checked here)
  };
  LightVolumesFrame(rhi::Device& device, jobs::JobSystem& jobs, LightKind kind) : LightVolumesFrame(device, jobs, kind, Options{}) {}
  LightVolumesFrame(rhi::Device& device, jobs::JobSystem& jobs, LightKind kind, const Options& o)
      : device_(device), scene_(frame_scene(kind, o.shadowed)) {
    REQUIRE(gpu_.upload(device, scene_).ok());
    auto inst = render::spawn_scene(scene_, registry_);
    REQUIRE(inst.ok());
    inst_ = *inst;
    auto r = render::Renderer::create(device, jobs, gpu_,
                                      {.width = kFrameW, .height = kFrameH, .max_shadow_resolution = kShadowRes});
    REQUIRE(r.ok());
    renderer_ = std::move(*r);
    if (o.airlight) {
      airlight::AirlightModuleDesc ad;
      ad.h_size_a = 32, ad.h_size_b = 64, ad.j_size_a = 8, ad.j_size_b = 16, ad.j_layers = 2;
      REQUIRE(renderer_->add_module(std::make_unique<airlight::AirlightModule>(ad)).ok());
    }
    if (o.light_volumes) REQUIRE(renderer_->add_module(std::make_unique<LightVolumesModule>(o.desc)).ok());
  }

  template <class T>
  std::vector<T> read(graph::TextureHandle h) {
    const std::uint64_t id = renderer_->graph().resource(h).backend_id;
    auto bytes = device_.read_texture(render::texture_of(id));
    REQUIRE(bytes.ok());
    std::vector<T> out(bytes->size() / sizeof(T));
    std::memcpy(out.data(), bytes->data(), out.size() * sizeof(T));
    return out;
  }

  // Renders `c` (the medium's g, the camera) through the whole Renderer.
  void draw(const FrameCase& c) {
    auto& m = registry_.get<scene::ParticipatingMedium>(inst_.media.front());
    m.g = c.g;
    auto& tr = registry_.get<scene::Transform>(inst_.camera);
    tr.translation_m = glm::vec3(c.eye);
    tr.rotation = glm::quat(scene::look_at_rotation(c.eye, c.target));
    REQUIRE(render::update_world_transforms(registry_).ok());
    REQUIRE(render::extract_frame(registry_, {inst_.camera, kFrameW, kFrameH, 0, 0.0}, view_).ok());
    const Status s = renderer_->render(registry_, view_);
    INFO((s.ok() ? std::string() : s.error().message));
    REQUIRE(s.ok());
  }

  // draw(), then the in-scatter target, the G-buffer depth and the shadow maps read back.
  FrameResult render(const FrameCase& c) {
    draw(c);
    const auto& bb = renderer_->graph().blackboard();
    const auto* lv = bb.find<LightVolumesInscatter>();
    REQUIRE(lv != nullptr);
    const auto* gb = bb.find<render::SceneGBuffer>();
    const auto* maps = bb.find<render::ShadowMaps>();
    REQUIRE(gb != nullptr);
    FrameResult r;
    r.inscatter = read<float>(lv->color);
    r.depth = read<float>(gb->depth);
    if (maps != nullptr) {
      r.shadow = read<float>(maps->depth);
      r.maps = *maps;
    }
    r.camera = view_.camera;
    r.faces = lv->faces;
    REQUIRE(r.inscatter.size() == std::size_t{kFrameW} * kFrameH * 4);
    REQUIRE(r.depth.size() == std::size_t{kFrameW} * kFrameH);
    return r;
  }

  [[nodiscard]] const render::FrameView& view() const { return view_; }
  [[nodiscard]] const render::Renderer& renderer() const { return *renderer_; }
  // The last frame's SceneColor, rgba32f.
  std::vector<float> scene_color() {
    const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
    REQUIRE(color != nullptr);
    return read<float>(color->color);
  }

 private:
  rhi::Device& device_;
  scene::SceneData scene_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  render::FrameView view_;
};

// The CPU reference of one frame: per face its mesh, the clamp, the light.
class FrameReference {
 public:
  FrameReference(const FrameResult& r, const render::FrameView& view, float g) : r_(r), g_(g) {
    inv_ = glm::inverse(glm::dmat4(r.camera.view_proj));
    eye_ = glm::dvec3(r.camera.position_m);
    const glm::mat4& v = r.camera.view;
    forward_ = glm::normalize(glm::dvec3(-v[0][2], -v[1][2], -v[2][2]));
    for (const render::ShadowRecord& rec : r.maps.records_host) {
      const auto li = static_cast<std::size_t>(rec.info.x);
      for (int f = 0; f < rec.info.z; ++f) {
        auto face = shadow_face_from_record(rec, f, r.shadow, r.maps.size, "test face");
        REQUIRE(face.ok());
        Face out{build_light_volume_mesh(*face), rec.info.y};
        if (rec.info.y == BRUME_SHADOW_POINT) {
          out.light = glm::dvec3(view.point_lights.position_m[li]);
          out.intensity = view.point_lights.intensity_w_per_sr[li].x;
        } else if (rec.info.y == BRUME_SHADOW_SPOT) {
          out.light = glm::dvec3(view.spot_lights.position_m[li]);
          out.intensity = view.spot_lights.intensity_w_per_sr[li].x;
          out.axis = glm::normalize(glm::dvec3(view.spot_lights.direction[li]));
          out.cos_outer = view.spot_lights.cos_outer[li];
        } else {
          out.travel = glm::normalize(glm::dvec3(view.directional_lights.direction[li]));
          out.intensity = view.directional_lights.irradiance_w_per_m2[li].x;
          const glm::dvec4 e = face->inv_view_proj * glm::dvec4(0.0, 0.0, -1.0, 1.0);
          out.entry = glm::dvec3(e) / e.w;
          out.slab_lo = f == 0 ? 0.0 : rec.splits[f - 1];
          out.slab_hi = rec.splits[f];
        }
        faces_.push_back(std::move(out));
      }
    }
  }

  [[nodiscard]] std::size_t faces() const { return faces_.size(); }

  // La through pixel (x, y) of an unshadowed spot light: the ray's one interval in its cone, to the scene depth.
  [[nodiscard]] double unshadowed_spot_la(std::uint32_t x, std::uint32_t y, const render::FrameView& view) const {
    glm::dvec3 dir;
    double d_vp = 0.0;
    ray(x, y, dir, d_vp);
    const glm::dvec3 light(view.spot_lights.position_m[0]);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(view.spot_lights.direction[0]));
    double lo = 0.0, hi = 0.0;
    if (!spot_cone_interval(eye_, dir, light, axis, static_cast<double>(view.spot_lights.cos_outer[0]), lo, hi)) return 0.0;
    hi = std::min(hi, d_vp);
    if (!(hi > lo)) return 0.0;
    const LitInterval lit[] = {{lo, hi}};
    const PointLightRay ray{eye_, dir, light, kKt, view.spot_lights.intensity_w_per_sr[0].x};
    return point_inscatter(ray, exact_hg(g_), lit);
  }

  // The ray through pixel (x, y)'s centre and its scene depth (inf: sky), as the frame's G-buffer has it.
  void ray(std::uint32_t x, std::uint32_t y, glm::dvec3& dir, double& d_vp) const {
    const glm::dvec2 ndc((x + 0.5) / kFrameW * 2.0 - 1.0, (y + 0.5) / kFrameH * 2.0 - 1.0);
    const glm::dvec4 far = inv_ * glm::dvec4(ndc, 1.0, 1.0);
    dir = glm::normalize(glm::dvec3(far) / far.w - eye_);
    const double depth = r_.depth[std::size_t{y} * kFrameW + x];
    d_vp = std::numeric_limits<double>::infinity();
    if (depth < 1.0) {
      const glm::dvec4 p = inv_ * glm::dvec4(ndc, depth * 2.0 - 1.0, 1.0);
      d_vp = glm::length(glm::dvec3(p) / p.w - eye_);
    }
  }

  // La through pixel (x, y), every face: the lit intervals by the mesh, cut to the clamp, in double.
  [[nodiscard]] double la(std::uint32_t x, std::uint32_t y) const {
    glm::dvec3 dir;
    double d_vp = 0.0;
    ray(x, y, dir, d_vp);
    double sum = 0.0;
    for (const Face& f : faces_) {
      std::vector<LitInterval> lit = lit_intervals(f.mesh, eye_, dir, d_vp);
      double lo = 0.0, hi = std::numeric_limits<double>::infinity();
      if (f.type == BRUME_SHADOW_SPOT && !spot_cone_interval(eye_, dir, f.light, f.axis, f.cos_outer, lo, hi)) continue;
      if (f.type == BRUME_SHADOW_DIRECTIONAL) {
        const double df = glm::dot(dir, forward_);
        if (!(df > 0.0)) continue;
        lo = f.slab_lo / df;
        hi = f.slab_hi / df;
      }
      std::vector<LitInterval> cut;
      for (const LitInterval& i : lit) {
        const double a = std::max(i.a, lo), b = std::min(i.b, hi);
        if (b > a) cut.push_back({a, b});
      }
      if (cut.empty()) continue;
      if (f.type == BRUME_SHADOW_DIRECTIONAL) {
        const DirectionalLightRay ray{eye_, dir, f.travel, f.entry, kKt, f.intensity};
        sum += directional_inscatter(ray, exact_hg(g_), cut);
      } else {
        const PointLightRay ray{eye_, dir, f.light, kKt, f.intensity};
        sum += point_inscatter(ray, exact_hg(g_), cut);
      }
    }
    return sum;
  }

 private:
  struct Face {
    LightVolumeMesh mesh;
    int type = 0;
    glm::dvec3 light{0.0}, axis{0.0}, travel{0.0}, entry{0.0};
    double intensity = 0.0, cos_outer = 0.0, slab_lo = 0.0, slab_hi = 0.0;
  };
  const FrameResult& r_;
  double g_;
  glm::dmat4 inv_{1.0};
  glm::dvec3 eye_{0.0}, forward_{0.0};
  std::vector<Face> faces_;
};

}  // namespace brume::light_volumes::test

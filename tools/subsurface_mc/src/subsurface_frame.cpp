// Readout: each frame's pixel centres are cast as double rays through the frame's own inverse
// view-projection onto the analytic object (the mesh is a 96 x 192 UV sphere, within 5 um of it);
// a pixel counts when the G-buffer calls it translucent and its view direction is within the
// cases' exit cone (45 deg) of the normal, so that pi L is compared with the Monte Carlo's pi L
// over the same cone (SphereResult::exitance_cone), not with an exitance that assumes a
// Lambertian exit.
#include "subsurface_frame.hpp"

#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>

#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/render_error.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/format.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/sslpv/sslpv_module.hpp"
#include "brume/translucent_brdf/translucent_brdf_module.hpp"
#include "brume/scene/translucent_presets.hpp"
#include "subsurface_cases.hpp"

namespace brume::subsurface_cases {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMm = 1e-3;
constexpr double kEyeDistance = 0.5;  // metres: a near-orthographic view

scene::Primitive uv_sphere(float r, int rings, int segments) {
  scene::Primitive p;
  for (int i = 0; i <= rings; ++i) {
    const float th = 3.14159265f * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j <= segments; ++j) {
      const float ph = 6.2831853f * static_cast<float>(j) / static_cast<float>(segments);
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      p.positions.push_back(n * r);
      p.normals.push_back(n);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rings); ++i)
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
      const std::uint32_t a = i * row + j, b = a + row;
      p.indices.insert(p.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  return p;
}

// Outward-facing box, 4 vertices per face, counter-clockwise seen from outside.
scene::Primitive box(glm::vec3 h) {
  scene::Primitive p;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (const float sgn : {1.0f, -1.0f}) {
      const glm::vec3 n = sgn * axes[a];
      const glm::vec3 u = axes[(a + 1) % 3], v = sgn * axes[(a + 2) % 3];
      const auto base = static_cast<std::uint32_t>(p.positions.size());
      for (const glm::vec2 q : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        p.positions.push_back(h * (n + q.x * u + q.y * v));
        p.normals.push_back(n);
      }
      p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return p;
}

// Half-width of the sphere's LpvVolume: a quarter of the radius of air around it, so the
// trilinear lookup half a cell inside the surface never reaches past the grid.
constexpr double kSphereVolumeHalfMm = 12.5;

// The object of `row`'s medium, its diffuse colour the table's reflectance column (what a surface
// shader without subsurface transport would be given), a directional light of E = 1 W/m^2 along -z,
// no sky (no ambient), an LpvVolume around it when `with_volume`.
scene::SceneData case_scene(Object object, const scene::TranslucentPresetRow& row, bool with_volume) {
  scene::SceneData s;
  scene::Material m;
  m.name = std::string(row.name);
  m.base_color_factor = glm::vec4(static_cast<float>(row.diffuse_reflectance[0]), static_cast<float>(row.diffuse_reflectance[1]),
                                  static_cast<float>(row.diffuse_reflectance[2]), 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.5f;
  m.translucent = scene::to_translucent_material(row);
  s.materials.push_back(m);
  scene::Node n;
  n.name = "object";
  n.mesh = 0;
  scene::LpvVolume v;
  if (object == Object::sphere) {
    scene::Primitive p = uv_sphere(static_cast<float>(kSphereRadiusMm * kMm), 96, 192);
    p.material = 0;
    s.meshes.push_back({"sphere", {p}});
    const auto h = static_cast<float>(kSphereVolumeHalfMm * kMm);
    v.bounds_min_m = glm::vec3(-h);
    v.bounds_max_m = glm::vec3(h);
  } else {
    const glm::vec3 half(static_cast<float>(kSlabHalfWidthMm * kMm), static_cast<float>(kSlabHalfWidthMm * kMm),
                         static_cast<float>(0.5 * kSlabThicknessMm * kMm));
    scene::Primitive p = box(half);
    p.material = 0;
    s.meshes.push_back({"slab", {p}});
    n.local.translation_m = glm::vec3(0.0f, 0.0f, -half.z);  // top face at z = 0, facing the light
    // The grid reaches a little above the lit face, so the surface's cells are whole.
    v.bounds_min_m = glm::vec3(-half.x, -half.y, -2.0f * half.z);
    v.bounds_max_m = glm::vec3(half.x, half.y, 0.02f * half.x);
  }
  s.nodes.push_back(n);
  s.lights.push_back({"sun", scene::DirectionalLight{glm::vec3(1.0f), 0.0f, {}}});
  scene::Node ln;
  ln.name = "sun";
  ln.light = 0;  // identity: the light travels along local -z = world -z
  s.nodes.push_back(ln);
  const double extent = object == Object::sphere ? 1.2 * kSphereRadiusMm * kMm : 1.2 * kSlabDiscRadiusMm * kMm;
  s.cameras.push_back(scene::Camera{static_cast<float>(2.0 * std::atan(extent / kEyeDistance)), 0.3f, 1.0f, 1.0f});
  scene::Node cam;
  cam.name = "camera";
  cam.camera = 0;
  s.nodes.push_back(cam);
  if (with_volume) s.lpv_volumes.push_back(v);
  return s;
}

std::vector<float> read_rgba(rhi::Device& device, std::uint64_t backend_id, std::size_t texels) {
  auto bytes = device.read_texture(render::texture_of(backend_id));
  std::vector<float> out(texels * 4, 0.0f);
  if (!bytes.ok()) return {};
  if (bytes->size() == out.size() * sizeof(float)) {
    std::memcpy(out.data(), bytes->data(), bytes->size());
  } else if (bytes->size() == out.size() * 2) {
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = rhi::half_to_float(half[i]);
  } else {
    return {};
  }
  return out;
}

// One renderer with one module over the case's scene; render(view direction) gives SceneColor and
// the G-buffer normals (w = surface id) with the frame's inverse view-projection.
class CaseFrame {
 public:
  struct Image {
    std::vector<float> color, normal;
    glm::dmat4 inv_view_proj{1.0};
    glm::dvec3 eye{0.0};
  };

  static Result<std::unique_ptr<CaseFrame>> create(const scene::SceneData& s, std::unique_ptr<render::RenderModule> module,
                                                   const FrameSettings& fs) {
    auto f = std::unique_ptr<CaseFrame>(new CaseFrame(s, fs));
    f->device_ = rhi::create_null_device({.jobs = &f->jobs_});
    BRUME_TRY(f->gpu_.upload(*f->device_, f->scene_));
    auto inst = render::spawn_scene(f->scene_, f->registry_);
    if (!inst.ok()) return inst.error();
    f->inst_ = *inst;
    auto r = render::Renderer::create(*f->device_, f->jobs_, f->gpu_, {.width = fs.size, .height = fs.size});
    if (!r.ok()) return r.error();
    f->renderer_ = std::move(*r);
    f->module_ = module.get();
    BRUME_TRY(f->renderer_->add_module(std::move(module)));
    return f;
  }
  ~CaseFrame() {
    renderer_.reset();
    gpu_.release(*device_);
  }

  render::RenderModule& module() { return *module_; }

  Result<Image> render(double polar_deg) {
    const double a = polar_deg * kPi / 180.0;
    const glm::dvec3 eye = kEyeDistance * glm::dvec3(std::sin(a), 0.0, std::cos(a));
    auto& tr = registry_.get<scene::Transform>(inst_.camera);
    tr.translation_m = glm::vec3(eye);
    tr.rotation = glm::quat(scene::look_at_rotation(eye, {0.0, 0.0, 0.0}));
    BRUME_TRY(render::update_world_transforms(registry_));
    BRUME_TRY(render::extract_frame(registry_, {inst_.camera, size_, size_, 0, 0.0}, view_));
    BRUME_TRY(renderer_->render(registry_, view_));
    const auto* color = renderer_->graph().blackboard().find<render::SceneColor>();
    const auto* gb = renderer_->graph().blackboard().find<render::SceneGBuffer>();
    if (color == nullptr || gb == nullptr)
      return make_error(render::RenderErrc::missing_input, "subsurface case frame: no SceneColor or G-buffer");
    Image im;
    const std::size_t texels = std::size_t{size_} * size_;
    im.color = read_rgba(*device_, renderer_->graph().resource(color->color).backend_id, texels);
    im.normal = read_rgba(*device_, renderer_->graph().resource(gb->normal).backend_id, texels);
    if (im.color.empty() || im.normal.empty())
      return make_error(render::RenderErrc::missing_input, "subsurface case frame: a readback has an unexpected size");
    im.inv_view_proj = glm::dmat4(view_.camera.inv_view_proj);
    im.eye = eye;
    return im;
  }

 private:
  CaseFrame(const scene::SceneData& s, const FrameSettings& fs)
      : jobs_({.worker_threads = fs.worker_threads}), scene_(s), size_(fs.size) {}

  jobs::JobSystem jobs_;
  std::unique_ptr<rhi::Device> device_;
  scene::SceneData scene_;
  std::uint32_t size_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  render::RenderModule* module_ = nullptr;
  render::FrameView view_;
};

// Adds pi L of each accepted pixel of `im` (less `base` when given) to its bin.
void accumulate(Object object, const CaseFrame::Image& im, const CaseFrame::Image* base, std::uint32_t size,
                Readout& out, std::vector<std::array<double, 3>>& sums) {
  const double cone_cos = std::cos(kExitConeDeg * kPi / 180.0);
  const double r = kSphereRadiusMm * kMm;
  for (std::uint32_t y = 0; y < size; ++y)
    for (std::uint32_t x = 0; x < size; ++x) {
      const std::size_t i = (std::size_t{y} * size + x) * 4;
      if (im.normal[i + 3] < 1.5f) continue;  // not a translucent surface
      const glm::dvec4 far = im.inv_view_proj * glm::dvec4((x + 0.5) / size * 2.0 - 1.0, (y + 0.5) / size * 2.0 - 1.0, 1.0, 1.0);
      const glm::dvec3 d = glm::normalize(glm::dvec3(far) / far.w - im.eye);
      glm::dvec3 hit, n;
      std::size_t bin = 0;
      if (object == Object::sphere) {
        const double b = glm::dot(im.eye, d), c = glm::dot(im.eye, im.eye) - r * r, disc = b * b - c;
        if (disc <= 0.0) continue;
        hit = im.eye + (-b - std::sqrt(disc)) * d;
        n = hit / r;
        const double theta = std::acos(std::clamp(n.z, -1.0, 1.0));
        bin = std::min<std::size_t>(kThetaBins - 1, static_cast<std::size_t>(theta / kPi * kThetaBins));
      } else {
        if (d.z >= 0.0) continue;
        hit = im.eye + (-im.eye.z / d.z) * d;
        n = {0.0, 0.0, 1.0};
        if (std::hypot(hit.x, hit.y) > kSlabDiscRadiusMm * kMm) continue;
      }
      if (glm::dot(n, -d) < cone_cos) continue;
      for (int c = 0; c < 3; ++c) {
        const double l = im.color[i + static_cast<std::size_t>(c)] - (base ? base->color[i + static_cast<std::size_t>(c)] : 0.0f);
        sums[bin][static_cast<std::size_t>(c)] += kPi * l;
      }
      ++out.pixels[bin];
    }
}

}  // namespace

std::string readout_method() {
  return "pi x the mean outgoing radiance of the object's pixels whose view direction lies within 45 deg of the "
         "surface normal (pixel centres cast as double rays onto the analytic sphere / slab face, binned by the "
         "polar angle of the hit point; the sphere seen from 0, 45, 90, 135 and 180 deg, the slab from 20 deg over "
         "the central 20 mm disc), against the Monte Carlo's pi L over the same 45 deg exit cone. No Lambertian "
         "exit is assumed; the Monte Carlo's own exitance M is listed beside it";
}

Result<Readout> render_case(Object object, const std::string& preset, const Technique& technique, const FrameSettings& fs) {
  auto row = scene::find_translucent_preset_row(preset);
  if (!row.ok()) return row.error();
  const bool sslpv = technique.kind == Technique::Kind::sslpv;
  const scene::SceneData s = case_scene(object, *row, sslpv);
  std::unique_ptr<render::RenderModule> module;
  if (sslpv) {
    auto m = std::make_unique<sslpv::SslpvModule>();
    BRUME_TRY(m->set_parameter("sslpv.resolution", std::to_string(technique.resolution)));
    BRUME_TRY(m->set_parameter("sslpv.steps", std::to_string(technique.steps)));
    module = std::move(m);
  } else {
    translucent_brdf::TranslucentBrdfSettings st;
    st.weights = technique.weights;
    auto m = std::make_unique<translucent_brdf::TranslucentBrdfModule>();
    BRUME_TRY(m->set_settings(st));
    module = std::move(m);
  }
  const std::string prefix = std::string(module->name()) + ".";
  for (const auto& [name, value] : technique.parameters)
    if (name.rfind(prefix, 0) == 0) BRUME_TRY(module->parameters()->set_parameter(name, value));
  auto frame = CaseFrame::create(s, std::move(module), fs);
  if (!frame.ok()) return frame.error();
  const std::size_t bins = object == Object::sphere ? kThetaBins : 1;
  Readout out;
  out.pi_radiance.assign(bins, {0.0, 0.0, 0.0});
  out.pixels.assign(bins, 0);
  std::vector<std::array<double, 3>> sums(bins, {0.0, 0.0, 0.0});
  std::vector<double> views;
  if (object == Object::sphere) views.assign(kSphereViewsDeg.begin(), kSphereViewsDeg.end());
  else views.push_back(kSlabViewDeg);
  render::ParameterSet* params = (*frame)->module().parameters();
  for (const double v : views) {
    if (sslpv) BRUME_TRY(params->set_parameter("sslpv.enabled", "true"));
    auto im = (*frame)->render(v);
    if (!im.ok()) return im.error();
    if (sslpv) {
      BRUME_TRY(params->set_parameter("sslpv.enabled", "false"));
      auto base = (*frame)->render(v);
      if (!base.ok()) return base.error();
      accumulate(object, *im, &*base, fs.size, out, sums);
    } else {
      accumulate(object, *im, nullptr, fs.size, out, sums);
    }
  }
  for (std::size_t b = 0; b < bins; ++b)
    for (std::size_t c = 0; c < 3; ++c)
      out.pi_radiance[b][c] = out.pixels[b] > 0 ? sums[b][c] / out.pixels[b] : 0.0;
  return out;
}

}  // namespace brume::subsurface_cases

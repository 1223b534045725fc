// brume-sslpv-pictures: the SSLPV pictures of docs/sslpv, rendered on GL (headless) through the
// Renderer with the SslpvModule.
//
//   brume-sslpv-pictures OUT_DIR  ->  OUT_DIR/subjects.png     three translucent subjects, each lit
//                                                              from behind and from the side, SSLPV
//                                                              off (the core's Phong terms) and on
//                                     OUT_DIR/slime_strip.png  the slime rebuilt at t = 0 .. 5 s (its
//                                                              blobs merge and split), SSLPV on
//
// Subjects, each alone on a dark floor in an LpvVolume that follows it (32^3, 8 steps): the
// translucent scene's jade statue; its ear-shell in skin, flattened to ~1.2 cm so the light behind
// it gets through; a 50 x 60 x 4 cm marble block whose density grid (veins: thin warped sheets 6x
// denser than the stone between) scales sigma_a and sigma_s' per cell. One point light 1.6 m from the
// subject's centre: behind it (the camera's side opposite) or to its side.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <string>
#include <vector>

#include "brume/figure_kit/canvas.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/math/split_mix64.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/scene/slime.hpp"
#include "brume/scene/transform.hpp"
#include "brume/scene/translucent_scene.hpp"
#include "brume/sslpv/sslpv_module.hpp"

using namespace brume;

namespace {

constexpr int kW = 320, kH = 180, kLabel = 70, kHeader = 24;
// Half the sandbox's exposure of the translucent scene (8): at 8 the back-lit subjects clip to one
// flat colour with SSLPV on.
constexpr float kExposure = 2.0f;
constexpr figure_kit::Rgba8 kInk{230, 230, 230, 255};
constexpr figure_kit::Rgba8 kPaper{20, 20, 24, 255};

void fail(const Error& e) { std::fprintf(stderr, "brume-sslpv-pictures: %s\n", e.message.c_str()); }

const scene::MeshData* find_mesh(const scene::SceneData& s, const std::string& name) {
  for (const scene::MeshData& m : s.meshes)
    if (m.name == name) return &m;
  return nullptr;
}

// Veins: where a plane warped by a few random sinusoids passes, the density rises to 6 over a
// sheet ~1/10 of the block wide; 1 elsewhere.
scene::DensityGrid vein_grid(std::uint64_t seed, std::uint32_t n) {
  math::SplitMix64 rng(seed);
  float amp[4], freq[4][3], phase[4];
  for (int k = 0; k < 4; ++k) {
    amp[k] = rng.uniform(0.05f, 0.15f);
    for (float& f : freq[k]) f = rng.uniform(2.0f, 9.0f);
    phase[k] = rng.uniform(0.0f, 6.2831853f);
  }
  scene::DensityGrid g{"veins", {n, n, n}, std::vector<float>(std::size_t{n} * n * n)};
  for (std::uint32_t z = 0; z < n; ++z)
    for (std::uint32_t y = 0; y < n; ++y)
      for (std::uint32_t x = 0; x < n; ++x) {
        const glm::vec3 p = (glm::vec3(x, y, z) + 0.5f) / static_cast<float>(n);
        float warp = 0.0f;
        for (int k = 0; k < 4; ++k)
          warp += amp[k] * std::sin(freq[k][0] * p.x + freq[k][1] * p.y + freq[k][2] * p.z + phase[k]);
        // Two families of sheets, diagonal across the block's face.
        const float v1 = std::sin(9.0f * (p.x + 0.7f * p.y + warp)), v2 = std::sin(6.0f * (p.x - 1.3f * p.y + 0.5f * warp));
        const float d = 5.0f * std::max(std::exp(-v1 * v1 / 0.08f), 0.6f * std::exp(-v2 * v2 / 0.05f));
        g.values[g.index(x, y, z)] = 1.0f + d;
      }
  return g;
}

struct Subject {
  const char* name;
  scene::MeshData mesh;
  scene::Material material;
  std::optional<scene::DensityGrid> grid;
};

std::vector<Subject> subjects() {
  const scene::SceneData tr = scene::build_translucent();
  const auto material = [&](const scene::MeshData& m) { return tr.materials[static_cast<std::size_t>(m.primitives[0].material)]; };
  std::vector<Subject> out;
  const scene::MeshData* statue = find_mesh(tr, "jade-statue");
  const scene::MeshData* ear = find_mesh(tr, "ear-shell");
  const scene::MeshData* slab = find_mesh(tr, "marble-slab");
  if (statue == nullptr || ear == nullptr || slab == nullptr) return out;
  out.push_back({"jade statue", *statue, material(*statue), std::nullopt});
  Subject e{"thin ear", *ear, material(*ear), std::nullopt};
  for (auto& p : e.mesh.primitives[0].positions) p.z *= 0.12f;
  for (auto& n : e.mesh.primitives[0].normals) n = glm::normalize(n / glm::vec3(1.0f, 1.0f, 0.12f));
  out.push_back(std::move(e));
  Subject b{"veined block", *slab, material(*slab), vein_grid(7, 32)};
  for (auto& p : b.mesh.primitives[0].positions) p *= glm::vec3(1.0f, 1.0f, 2.0f);
  b.material.name = "veined-marble";
  out.push_back(std::move(b));
  return out;
}

glm::vec3 mesh_min(const scene::MeshData& m, glm::vec3& hi) {
  glm::vec3 lo(1e30f);
  hi = glm::vec3(-1e30f);
  for (const auto& p : m.primitives)
    for (const glm::vec3& v : p.positions) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
  return lo;
}

// One renderer over one scene on the GL device; the camera is the scene's first camera node.
class Frame {
 public:
  static Result<std::unique_ptr<Frame>> create(rhi::Device& device, jobs::JobSystem& jobs, const scene::SceneData& s, bool sslpv_on) {
    std::unique_ptr<Frame> f(new Frame(device));
    BRUME_TRY(f->gpu_.upload(device, s));
    auto inst = render::spawn_scene(s, f->registry_);
    BRUME_TRY(inst);
    f->inst_ = std::move(inst).value();
    auto r = render::Renderer::create(device, jobs, f->gpu_, {.width = kW, .height = kH, .exposure = kExposure});
    BRUME_TRY(r);
    f->renderer_ = std::move(r).value();
    auto m = std::make_unique<sslpv::SslpvModule>();
    if (!sslpv_on) BRUME_TRY(m->set_parameter("sslpv.enabled", "false"));
    BRUME_TRY(f->renderer_->add_module(std::move(m)));
    return f;
  }
  ~Frame() {
    renderer_.reset();
    gpu_.release(device_);
  }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;
  Result<std::vector<std::uint8_t>> render() {
    BRUME_TRY(render::update_world_transforms(registry_));
    render::FrameView view;
    BRUME_TRY(render::extract_frame(registry_, {inst_.camera, kW, kH, 0, 0.0}, view));
    BRUME_TRY(renderer_->render(registry_, view));
    return renderer_->read_output_rgba8();
  }

 private:
  explicit Frame(rhi::Device& device) : device_(device) {}
  rhi::Device& device_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_{};
  std::unique_ptr<render::Renderer> renderer_;
};

// A dark floor at y = 0, the camera at `eye` looking at `target`, one point light at `light`.
scene::SceneData stage(glm::dvec3 eye, glm::dvec3 target, glm::vec3 light, glm::vec3 intensity) {
  scene::SceneData s;
  s.name = "sslpv-pictures";
  scene::Material floor;
  floor.name = "floor";
  floor.base_color_factor = {0.04f, 0.04f, 0.045f, 1.0f};
  floor.metallic_factor = 0.0f;
  floor.roughness_factor = 0.8f;
  s.materials.push_back(floor);
  scene::Primitive fl;
  fl.positions = {{-4, 0, -4}, {4, 0, -4}, {4, 0, 4}, {-4, 0, 4}};
  fl.normals.assign(4, glm::vec3(0, 1, 0));
  fl.indices = {0, 2, 1, 0, 3, 2};
  fl.material = 0;
  s.meshes.push_back({"floor", {fl}});
  s.nodes.push_back({"floor", scene::kNone, {}, 0, scene::kNone, scene::kNone});
  s.lights.push_back({"key", scene::PointLight{intensity, 0.0f, {}}});
  scene::Node l{"key", scene::kNone, {}, scene::kNone, scene::kNone, 0};
  l.local.translation_m = light;
  s.nodes.push_back(l);
  s.cameras.push_back(scene::Camera{0.6f, 0.02f, 30.0f, 0.0f});
  scene::Node cam{"camera", scene::kNone, {}, scene::kNone, 0, scene::kNone};
  cam.local.translation_m = glm::vec3(eye);
  cam.local.rotation = glm::quat(scene::look_at_rotation(eye, target));
  s.nodes.push_back(cam);
  return s;
}

void blit(figure_kit::Canvas& canvas, const std::vector<std::uint8_t>& rgba, int x0, int y0) {
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = &rgba[(std::size_t(y) * kW + static_cast<std::size_t>(x)) * 4];
      canvas.fill_rect(x0 + x, y0 + y, x0 + x + 1, y0 + y + 1, {p[0], p[1], p[2], 255});
    }
}

bool subjects_sheet(rhi::Device& device, jobs::JobSystem& jobs, const std::string& path) {
  const std::vector<Subject> subs = subjects();
  if (subs.size() != 3) return std::fprintf(stderr, "brume-sslpv-pictures: the translucent scene lacks a subject mesh\n"), false;
  const char* columns[] = {"behind: sslpv off", "behind: sslpv on", "side: sslpv off", "side: sslpv on"};
  figure_kit::Canvas canvas(kLabel + 4 * kW, kHeader + 3 * kH, kPaper);
  for (int c = 0; c < 4; ++c) canvas.draw_text(kLabel + c * kW + 8, 8, columns[c], kInk, 1);
  for (std::size_t r = 0; r < subs.size(); ++r) {
    const Subject& sub = subs[r];
    glm::vec3 hi;
    const glm::vec3 lo = mesh_min(sub.mesh, hi);
    const glm::vec3 extent = hi - lo;
    // Standing on the floor, centred on the y axis.
    const glm::vec3 place(-0.5f * (lo.x + hi.x), -lo.y + 0.001f, -0.5f * (lo.z + hi.z));
    const glm::vec3 centre(0.0f, 0.5f * extent.y, 0.0f);
    const float size = std::max(extent.x, extent.y);
    const glm::dvec3 target(centre);
    const glm::dvec3 eye = target + glm::dvec3(0.2 * size, 0.1 * size, 2.0 * size);
    const glm::vec3 lights[2] = {centre + glm::vec3(0.25f, 0.3f, -1.6f), centre + glm::vec3(1.6f, 0.3f, 0.1f)};
    canvas.draw_text(6, kHeader + static_cast<int>(r) * kH + kH / 2, sub.name, kInk, 1);
    for (int l = 0; l < 2; ++l)
      for (int on = 0; on < 2; ++on) {
        scene::SceneData s = stage(eye, target, lights[l], glm::vec3(8.0f, 7.6f, 7.0f));
        scene::Material m = sub.material;
        if (sub.grid) {
          s.grids.push_back(*sub.grid);
          m.translucent->density_grid = 0;
        }
        s.materials.push_back(m);
        scene::MeshData mesh = sub.mesh;
        for (auto& p : mesh.primitives) p.material = 1;
        s.meshes.push_back(mesh);
        scene::Node n{sub.name, scene::kNone, {}, 1, scene::kNone, scene::kNone};
        n.local.translation_m = place;
        s.nodes.push_back(n);
        scene::LpvVolume v;
        v.bounds_mode = scene::LpvBoundsMode::follow;
        v.bounds_min_m = glm::vec3(-1.0f, 0.0f, -1.0f) * size - 0.1f;
        v.bounds_max_m = glm::vec3(1.0f, 1.5f, 1.0f) * size + 0.1f;
        s.lpv_volumes.push_back(v);
        auto frame = Frame::create(device, jobs, s, on == 1);
        if (!frame) return fail(frame.error()), false;
        auto rgba = (*frame)->render();
        if (!rgba) return fail(rgba.error()), false;
        blit(canvas, *rgba, kLabel + (2 * l + on) * kW, kHeader + static_cast<int>(r) * kH);
      }
  }
  if (auto w = canvas.write_png(path); !w) return fail(w.error()), false;
  std::printf("%s\n", path.c_str());
  return true;
}

bool slime_strip(rhi::Device& device, jobs::JobSystem& jobs, const std::string& path) {
  constexpr int kFrames = 6;
  const scene::SlimeField field(1);
  figure_kit::Canvas canvas(kFrames * kW, kHeader + kH, kPaper);
  for (int i = 0; i < kFrames; ++i) {
    const double t = static_cast<double>(i);
    scene::SceneData s = scene::build_slime(1);
    scene::Primitive p = scene::polygonise_slime(field, t);
    p.material = 1;
    s.meshes[1].primitives = {std::move(p)};
    auto frame = Frame::create(device, jobs, s, true);
    if (!frame) return fail(frame.error()), false;
    auto rgba = (*frame)->render();
    if (!rgba) return fail(rgba.error()), false;
    canvas.draw_text(i * kW + 8, 8, "t=" + std::to_string(i) + " s", kInk, 1);
    blit(canvas, *rgba, i * kW, kHeader);
  }
  if (auto w = canvas.write_png(path); !w) return fail(w.error()), false;
  std::printf("%s\n", path.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: brume-sslpv-pictures OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  auto context = gl::HeadlessContext::create();
  if (!context) return fail(context.error()), 1;
  auto device = rhi::create_gl_device({});
  if (!device) return fail(device.error()), 1;
  jobs::JobSystem jobs({.worker_threads = 0});
  if (!subjects_sheet(**device, jobs, out + "/subjects.png")) return 1;
  if (!slime_strip(**device, jobs, out + "/slime_strip.png")) return 1;
  return 0;
}

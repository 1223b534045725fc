// brume-light-volumes-match: the ray march's sample count that matches the light volumes' error on
// the cathedral, on GL (llvmpipe here).
//
// The cathedral (sun with four cascades, spot light; exact HG at --g, default 0.5) through the
// Renderer with the airlight and LightVolumesModule at --width x --height (default 320x180). The
// reference is a double march of the frame's own shadow maps (read back), 4096 midpoint samples
// per face over the same stretch of each ray as the pass marches (the spot cone, the cascade's
// slab, to the scene depth or the face's reach), lit by the mesh's surface (ShadowReading::kMesh),
// times the medium's albedo, on every --stride-th pixel in x and y (default 4); the light volumes at --mesh-step (default 0, auto). Error of a frame: the mean over those pixels
// of |frame - reference| / max(reference, 1% of the reference's peak). The light volumes' error
// first; then light-volumes-raymarch at N = 2, 4, 8, ... until its error is at most the light
// volumes' (at most 2048), then a bisection between the last two N: the smallest N found whose error is at most
// the light volumes' (the march's error falls with N but not strictly monotonically, so "smallest"
// is over the N this search visits). Prints JSON to stdout.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <nlohmann/json.hpp>

#include "brume/airlight/airlight_module.hpp"
#include "brume/airlight/airlight_ray.hpp"
#include "brume/ecs/registry.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/jobs/parallel_for.hpp"
#include "brume/light_volumes/light_volume_draw.hpp"
#include "brume/light_volumes/light_volumes_error.hpp"
#include "brume/light_volumes/light_volumes_module.hpp"
#include "brume/light_volumes/lit_inscatter.hpp"
#include "brume/light_volumes/shadow_face.hpp"
#include "brume/light_volumes/shadow_march.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/render/shadow_maps.hpp"
#include "brume/rhi/gl/gl_device.hpp"
#include "brume/rhi/gl/headless_context.hpp"
#include "brume/scene/cathedral.hpp"
#include "brume/scene/participating_medium.hpp"

namespace {

using namespace brume;
using namespace brume::light_volumes;

constexpr int kReferenceSamples = 4096;

struct Options {
  std::uint32_t width = 320, height = 180, stride = 4;
  double g = 0.5;
  int mesh_step = 0;  // the light volumes' mesh step (0: auto)
};

struct Frame {
  std::vector<float> inscatter, depth, shadow;
  render::ShadowMaps maps;
  render::CameraView camera;
};

class Cathedral {
 public:
  Status init(const Options& o) {
    o_ = o;
    jobs_ = std::make_unique<jobs::JobSystem>(jobs::JobSystemDesc{.worker_threads = 1});
    auto c = gl::HeadlessContext::create({.debug = false});
    BRUME_TRY(c);
    ctx_ = std::move(c).value();
    auto d = rhi::create_gl_device({});
    BRUME_TRY(d);
    device_ = std::move(d).value();
    scene_ = scene::build_cathedral(1);
    BRUME_TRY(gpu_.upload(*device_, scene_));
    auto i = render::spawn_scene(scene_, registry_);
    BRUME_TRY(i);
    inst_ = *i;
    for (const ecs::Entity e : inst_.media) {
      auto& m = registry_.get<scene::ParticipatingMedium>(e);
      m.phase_mode = scene::PhaseMode::exact;
      m.g = static_cast<float>(o.g);
    }
    auto r = render::Renderer::create(*device_, *jobs_, gpu_, {.width = o.width, .height = o.height});
    BRUME_TRY(r);
    renderer_ = std::move(*r);
    BRUME_TRY(renderer_->add_module(std::make_unique<airlight::AirlightModule>()));
    auto m = std::make_unique<LightVolumesModule>();
    lv_ = m.get();
    BRUME_TRY(renderer_->add_module(std::move(m)));
    return render::update_world_transforms(registry_);
  }

  Result<Frame> render(std::string_view method, int samples) {
    BRUME_TRY(lv_->set_parameter("light-volumes.method", method));
    BRUME_TRY(lv_->set_parameter("light-volumes.march_samples", std::to_string(samples)));
    BRUME_TRY(lv_->set_parameter("light-volumes.mesh_step", std::to_string(o_.mesh_step)));
    BRUME_TRY(render::extract_frame(registry_, {inst_.camera, o_.width, o_.height, frame_++, 0.0}, view_));
    BRUME_TRY(renderer_->render(registry_, view_));
    const auto& bb = renderer_->graph().blackboard();
    const auto* lv = bb.find<LightVolumesInscatter>();
    const auto* gb = bb.find<render::SceneGBuffer>();
    const auto* maps = bb.find<render::ShadowMaps>();
    if (lv == nullptr || gb == nullptr || maps == nullptr)
      return make_error(LightVolumesErrc::missing_input, "brume-light-volumes-match: the cathedral frame has no light-volume target, G-buffer or shadow maps");
    Frame f;
    BRUME_TRY(read(lv->color, f.inscatter));
    BRUME_TRY(read(gb->depth, f.depth));
    BRUME_TRY(read(maps->depth, f.shadow));
    f.maps = *maps;
    f.camera = view_.camera;
    return f;
  }

  [[nodiscard]] const render::FrameView& view() const { return view_; }
  [[nodiscard]] jobs::JobSystem& jobs() { return *jobs_; }

 private:
  Status read(graph::TextureHandle h, std::vector<float>& out) {
    const std::uint64_t id = renderer_->graph().resource(h).backend_id;
    auto bytes = device_->read_texture(render::texture_of(id));
    BRUME_TRY(bytes);
    out.resize(bytes->size() / sizeof(float));
    std::memcpy(out.data(), bytes->data(), out.size() * sizeof(float));
    return {};
  }

  Options o_;
  std::unique_ptr<jobs::JobSystem> jobs_;
  std::unique_ptr<gl::HeadlessContext> ctx_;
  std::unique_ptr<rhi::Device> device_;
  scene::SceneData scene_;
  render::GpuScene gpu_;
  ecs::Registry registry_;
  render::SceneInstance inst_;
  std::unique_ptr<render::Renderer> renderer_;
  LightVolumesModule* lv_ = nullptr;
  render::FrameView view_;
  std::uint64_t frame_ = 0;
};

struct RefFace {
  ShadowFace face;
  int type = 0;
  glm::dvec3 light{0.0}, axis{0.0}, travel{0.0}, entry{0.0};
  double intensity = 0.0, cos_outer = -2.0, slab_lo = 0.0, slab_hi = 0.0, reach = 0.0;
};

// The 4096-sample double march of every face through the sampled pixels.
Result<std::vector<double>> reference(const Frame& f, const render::FrameView& view, const Options& o,
                                      jobs::JobSystem& js) {
  const glm::dmat4 inv = glm::inverse(glm::dmat4(f.camera.view_proj));
  const glm::dvec3 eye(f.camera.position_m);
  const glm::mat4& v = f.camera.view;
  const glm::dvec3 forward = glm::normalize(glm::dvec3(-v[0][2], -v[1][2], -v[2][2]));
  const double kt = view.medium.medium.extinction_per_m.x, albedo = view.medium.medium.albedo.x;
  std::vector<RefFace> faces;
  for (const render::ShadowRecord& rec : f.maps.records_host) {
    const auto li = static_cast<std::size_t>(rec.info.x);
    for (int k = 0; k < rec.info.z; ++k) {
      auto face = shadow_face_from_record(rec, k, f.shadow, f.maps.size, "brume-light-volumes-match face");
      BRUME_TRY(face);
      RefFace out{*face, rec.info.y};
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
        out.slab_lo = k == 0 ? 0.0 : rec.splits[k - 1];
        out.slab_hi = rec.splits[k];
      }
      for (int c = 0; c < 8; ++c) {
        const glm::dvec4 w =
            face->inv_view_proj * glm::dvec4(c & 1 ? 1.0 : -1.0, c & 2 ? 1.0 : -1.0, c & 4 ? 1.0 : -1.0, 1.0);
        out.reach = std::max(out.reach, glm::length(glm::dvec3(w) / w.w - eye));
      }
      faces.push_back(std::move(out));
    }
  }
  const airlight::AirlightPhase phase = exact_hg(o.g);
  const std::uint32_t nx = (o.width + o.stride - 1) / o.stride, ny = (o.height + o.stride - 1) / o.stride;
  std::vector<double> out(std::size_t{nx} * ny, 0.0);
  const jobs::ParallelFor parallel(js);
  parallel(static_cast<std::uint32_t>(out.size()), 8, [&](std::uint32_t begin, std::uint32_t end) {
   for (std::uint32_t i = begin; i < end; ++i) {
    const std::uint32_t x = i % nx * o.stride, y = i / nx * o.stride;
    const glm::dvec2 ndc((x + 0.5) / o.width * 2.0 - 1.0, (y + 0.5) / o.height * 2.0 - 1.0);
    const glm::dvec4 far = inv * glm::dvec4(ndc, 1.0, 1.0);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(far) / far.w - eye);
    const double depth = f.depth[std::size_t{y} * o.width + x];
    double d_vp = std::numeric_limits<double>::infinity();
    if (depth < 1.0) {
      const glm::dvec4 p = inv * glm::dvec4(ndc, depth * 2.0 - 1.0, 1.0);
      d_vp = glm::length(glm::dvec3(p) / p.w - eye);
    }
    double sum = 0.0;
    for (const RefFace& rf : faces) {
      double lo = 0.0, hi = rf.reach;
      if (rf.type == BRUME_SHADOW_SPOT && !spot_cone_interval(eye, dir, rf.light, rf.axis, rf.cos_outer, lo, hi)) continue;
      const bool directional = rf.type == BRUME_SHADOW_DIRECTIONAL;
      if (directional) {
        const double df = glm::dot(dir, forward);
        if (!(df > 0.0)) continue;
        lo = rf.slab_lo / df;
        hi = rf.slab_hi / df;
      }
      const double b = std::min({d_vp, hi, rf.reach});
      if (!(b > lo)) continue;
      const double dx = (b - lo) / kReferenceSamples;
      const double p_dir = airlight::phase_value(phase, -glm::dot(dir, rf.travel));
      double s = 0.0;
      for (int k = 0; k < kReferenceSamples; ++k) {
        const double xk = lo + (k + 0.5) * dx;
        const glm::dvec3 p = eye + xk * dir;
        if (!face_lit(rf.face, p, ShadowReading::kMesh)) continue;
        if (directional) {
          const double sp = glm::dot(p - rf.entry, rf.travel);
          if (sp >= 0.0) s += p_dir * std::exp(-kt * (sp + xk));
        } else {
          const glm::dvec3 lp = p - rf.light;
          const double d = glm::length(lp);
          s += airlight::phase_value(phase, -glm::dot(lp, dir) / d) * std::exp(-kt * (d + xk)) / (d * d);
        }
      }
      sum += albedo * kt * rf.intensity * dx * s;
    }
    out[i] = sum;
   }
  });
  return out;
}

// Mean of |frame - ref| / max(ref, 1% of peak) over the sampled pixels (red channel: the medium is grey).
double mean_error(const Frame& f, const std::vector<double>& ref, const Options& o) {
  double peak = 0.0;
  for (double r : ref) peak = std::max(peak, r);
  const std::uint32_t nx = (o.width + o.stride - 1) / o.stride;
  double sum = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const std::uint32_t x = static_cast<std::uint32_t>(i) % nx * o.stride, y = static_cast<std::uint32_t>(i) / nx * o.stride;
    const double got = f.inscatter[(std::size_t{y} * o.width + x) * 4];
    sum += std::abs(got - ref[i]) / std::max(ref[i], 0.01 * peak);
  }
  return sum / static_cast<double>(ref.size());
}

int usage(const char* why) {
  std::fprintf(stderr, "brume-light-volumes-match: %s\nusage: brume-light-volumes-match [--width W] [--height H] [--stride S] [--g G] [--mesh-step S]\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i + 1 >= args.size()) return usage("every option takes a value");
    const std::string value(args[i + 1]);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (end == value.c_str() || *end != '\0') return usage("an option's value is not a number");
    if (args[i] == "--width" && v >= 16 && v <= 4096) o.width = static_cast<std::uint32_t>(v);
    else if (args[i] == "--height" && v >= 16 && v <= 4096) o.height = static_cast<std::uint32_t>(v);
    else if (args[i] == "--stride" && v >= 1 && v <= 64) o.stride = static_cast<std::uint32_t>(v);
    else if (args[i] == "--g" && v > -1.0 && v < 1.0) o.g = v;
    else if (args[i] == "--mesh-step" && v >= kMinMeshStep && v <= kMaxMeshStep) o.mesh_step = static_cast<int>(v);
    else return usage("unknown option or value out of range (width/height 16..4096, stride 1..64, g in (-1, 1), mesh-step 0..16)");
    ++i;
  }
  Cathedral c;
  if (auto s = c.init(o); !s) return usage(s.error().message.c_str());
  auto lv = c.render("light_volumes", 1);
  if (!lv) return usage(lv.error().message.c_str());
  auto ref = reference(*lv, c.view(), o, c.jobs());
  if (!ref) return usage(ref.error().message.c_str());
  const double lv_error = mean_error(*lv, *ref, o);
  if (const char* dump = std::getenv("BRUME_LV_MATCH_DUMP"); dump != nullptr) {
    // Per sampled pixel: x y reference light-volumes depth, for looking at where the error lies.
    std::FILE* fp = std::fopen(dump, "w");
    const std::uint32_t nx = (o.width + o.stride - 1) / o.stride;
    for (std::size_t i = 0; fp != nullptr && i < ref->size(); ++i) {
      const std::uint32_t x = static_cast<std::uint32_t>(i) % nx * o.stride, y = static_cast<std::uint32_t>(i) / nx * o.stride;
      std::fprintf(fp, "%u %u %.9g %.9g %.9g\n", x, y, (*ref)[i], lv->inscatter[(std::size_t{y} * o.width + x) * 4],
                   lv->depth[std::size_t{y} * o.width + x]);
    }
    if (fp != nullptr) std::fclose(fp);
  }
  nlohmann::json runs = nlohmann::json::array();
  auto march_error = [&](int n) -> double {
    auto m = c.render("raymarch", n);
    if (!m) return std::numeric_limits<double>::quiet_NaN();
    const double e = mean_error(*m, *ref, o);
    runs.push_back({{"samples", n}, {"mean_error", e}});
    std::fprintf(stderr, "march %d samples: mean error %.4g (light volumes %.4g)\n", n, e, lv_error);
    return e;
  };
  int below = 0, above = 0;
  // Up to half the reference's samples: beyond, the march shares too many of the reference's own
  // sample points to be an independent estimate (at 4096 they are the same points).
  for (int n = 2; n <= kReferenceSamples / 2; n *= 2) {
    const double e = march_error(n);
    if (!std::isfinite(e)) return usage("a march frame failed");
    if (e <= lv_error) {
      below = n;
      break;
    }
    above = n;
  }
  if (below != 0) {
    while (below - above > 1) {
      const int mid = (below + above) / 2;
      (march_error(mid) <= lv_error ? below : above) = mid;
    }
  }
  // The march's own convergence to the reference (the same integrand and map reading, float):
  // what is left at many samples is the float frame against the double one.
  const double converged = march_error(1024);
  nlohmann::json out = {{"scene", "cathedral"},
                        {"width", o.width},
                        {"height", o.height},
                        {"g", o.g},
                        {"stride", o.stride},
                        {"mesh_step", o.mesh_step},
                        {"march_1024_mean_error", converged},
                        {"reference_samples", kReferenceSamples},
                        {"light_volumes_mean_error", lv_error},
                        {"matched_samples", below == 0 ? nlohmann::json(nullptr) : nlohmann::json(below)},
                        {"march", runs}};
  std::printf("%s\n", out.dump(2).c_str());
  return below == 0 ? 1 : 0;
}

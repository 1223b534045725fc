// Shadow frame kit (no test framework): run only the shadow passes and read the maps back; a brute-force ray caster over a view's triangles; a procedural scene's first frame of maps.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <optional>
#include <string>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/graph/frame_graph.hpp"
#include "brume/jobs/job_system.hpp"
#include "brume/render/framebuffer_cache.hpp"
#include "brume/render/frame_view.hpp"
#include "brume/render/gpu_scene.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/shadow_maps.hpp"
#include "brume/render/render_error.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/shadow_passes.hpp"
#include "brume/rhi/null/null_device.hpp"
#include "brume/scene/procedural_scenes.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::shadow_test {

// Möller-Trumbore over every triangle of the view's draws (world space).
class RayCaster {
 public:
  // Primary rays see every triangle; shadow rays (occluded, lit) only casters: not emissive
  // primitives, as the shadow passes draw them.
  RayCaster(const scene::SceneData& s, const render::FrameView& v) {
    for (std::size_t d = 0; d < v.draws.size(); ++d)
      for (const scene::Primitive& p : s.meshes[v.draws.mesh[d]].primitives) {
        bool casts = true;
        if (p.material >= 0 && static_cast<std::size_t>(p.material) < s.materials.size()) {
          const glm::vec3 e = s.materials[static_cast<std::size_t>(p.material)].emissive_factor;
          casts = !(e.x > 0.0f || e.y > 0.0f || e.z > 0.0f);
        }
        for (std::size_t i = 0; i + 2 < p.indices.size(); i += 3) {
          std::array<glm::dvec3, 3> t{};
          for (std::size_t k = 0; k < 3; ++k)
            t[k] = glm::dvec3(v.draws.world[d] * glm::vec4(p.positions[p.indices[i + k]], 1.0f));
          tris_.push_back(t);
          casts_.push_back(casts);
        }
      }
  }
  struct Hit {
    double t = 0.0;
    glm::dvec3 n{0.0};  // unit geometric normal of the triangle hit, facing the ray's origin
  };
  // The nearest triangle along the ray for t in (1e-6, t_max).
  [[nodiscard]] std::optional<Hit> closest(glm::dvec3 o, glm::dvec3 dir, double t_max = 1e30) const {
    std::optional<Hit> best;
    for (const auto& t : tris_) {
      const std::optional<double> dist = distance_along(t, o, dir);
      if (dist && *dist < t_max && (!best || *dist < best->t)) {
        glm::dvec3 n = glm::normalize(glm::cross(t[1] - t[0], t[2] - t[0]));
        if (glm::dot(n, dir) > 0.0) n = -n;
        best = Hit{*dist, n};
      }
    }
    return best;
  }
  // True when a triangle crosses the open segment (origin, origin + t dir) for t in (eps, t_max).
  [[nodiscard]] bool occluded(glm::dvec3 o, glm::dvec3 dir, double t_max) const {
    for (std::size_t ti = 0; ti < tris_.size(); ++ti) {
      if (!casts_[ti]) continue;
      const std::optional<double> dist = distance_along(tris_[ti], o, dir);
      if (dist && *dist < t_max) return true;
    }
    return false;
  }
  // Whether the light reaches p: a segment to a point light, a ray towards a directional one.
  [[nodiscard]] bool lit(const render::ShadowRecord& r, glm::dvec3 p) const {
    if (r.info.y == BRUME_SHADOW_DIRECTIONAL) return !occluded(p, glm::dvec3(glm::vec3(r.light)), 1e9);
    const glm::dvec3 to = glm::dvec3(glm::vec3(r.light)) - p;
    const double len = glm::length(to);
    return !occluded(p, to / len, len * (1.0 - 1e-9));
  }

 private:
  // Moller-Trumbore: the ray's distance to the triangle, when it hits at t > 1e-6.
  [[nodiscard]] static std::optional<double> distance_along(const std::array<glm::dvec3, 3>& t, glm::dvec3 o,
                                                            glm::dvec3 dir) {
    const glm::dvec3 e1 = t[1] - t[0], e2 = t[2] - t[0];
    const glm::dvec3 pv = glm::cross(dir, e2);
    const double det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-14) return std::nullopt;
    const double inv = 1.0 / det;
    const glm::dvec3 tv = o - t[0];
    const double u = glm::dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) return std::nullopt;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double w = glm::dot(dir, qv) * inv;
    if (w < 0.0 || u + w > 1.0) return std::nullopt;
    const double dist = glm::dot(e2, qv) * inv;
    if (dist > 1e-6) return dist;
    return std::nullopt;
  }

  std::vector<std::array<glm::dvec3, 3>> tris_;
  std::vector<bool> casts_;
};

// The shadow maps of one frame as read back: depth texels (layer-major, rows from the bottom).
struct ShadowFrame {
  std::vector<float> depth;
  std::vector<render::ShadowRecord> records;
  std::uint32_t size = 0, layers = 0;
  std::vector<std::string> passes_run;  // execution order
  bool published = false;
};

// Compiles and executes a graph holding only the shadow passes and a reader of ShadowMaps (when
// `read` is set), then reads the array back.
inline Result<ShadowFrame> try_render_shadows(rhi::Device& device, jobs::JobSystem* jobs, const render::GpuScene& gpu,
                                              const render::FrameView& view, bool read = true,
                                              render::ShadowBias bias = {}) {
  ShadowFrame out;
  render::RhiFrameBackend backend(device);
  graph::FrameGraph graph(backend);
  render::FramebufferCache framebuffers(device);
  auto passes = render::ShadowPasses::create(device, gpu);
  BRUME_TRY(passes);
  (*passes)->set_bias(bias);
  for (int frame = 0; frame < 2; ++frame) {  // the second frame reuses pooled resources and framebuffers
    graph.reset();
    framebuffers.new_frame();
    BRUME_TRY((*passes)->add(graph, view, framebuffers));
    const render::ShadowMaps* maps = graph.blackboard().find<render::ShadowMaps>();
    out.published = maps != nullptr;
    struct ReadData {
      graph::TextureHandle depth;
    };
    if (maps != nullptr && read) {
      const render::ShadowMaps m = *maps;
      graph.add_pass<ReadData>(
          "test-shadow-reader",
          [&](graph::PassBuilder& b, ReadData& d) {
            d.depth = b.read(m.depth, graph::TextureUsage::sampled);
            (void)b.read(m.records, graph::BufferUsage::storage_read);
            b.side_effect();
          },
          [](const ReadData&, const graph::PassResources&, graph::ExecuteContext&) {});
    }
    BRUME_TRY(graph.compile());
    BRUME_TRY(framebuffers.realize(graph, graph.frame()));
    backend.begin_frame(graph.frame(), static_cast<std::uint32_t>(graph.execution_order().size()));
    graph.execute({.jobs = jobs, .sink = &backend, .gpu_timer = &backend});
    BRUME_TRY(backend.take_submit_status());
    out.passes_run.clear();
    for (const std::uint32_t p : graph.execution_order()) out.passes_run.emplace_back(graph.pass(p).name);
    if (maps != nullptr && read) {
      out.records = maps->records_host;
      out.size = maps->size;
      out.layers = maps->layers;
      const std::uint64_t id = graph.resource(maps->depth).backend_id;
      auto bytes = device.read_texture(render::texture_of(id));
      BRUME_TRY(bytes);
      out.depth.resize(bytes->size() / sizeof(float));
      std::memcpy(out.depth.data(), bytes->data(), bytes->size());
    }
  }
  return out;
}

// The maps as a KernelImage for rhi::sample_compare / render::shadow_visibility.
inline rhi::KernelImage image_of(ShadowFrame& f) {
  return {rhi::Format::depth32f, f.size, f.size, f.layers, std::as_writable_bytes(std::span(f.depth))};
}

inline rhi::SamplerDesc compare_sampler() {
  return {.name = "shadow-compare", .compare = true, .compare_op = rhi::CompareOp::less_equal};
}

// A procedural scene's first frame and its shadow maps, rendered on the null device.
struct ProceduralShadowFrame {
  scene::SceneData data;
  render::FrameView view;
  ShadowFrame frame;
};

inline Result<ProceduralShadowFrame> render_procedural_shadows(std::string_view name, std::uint32_t w, std::uint32_t h) {
  const scene::ProceduralScene* ps = scene::find_procedural_scene(name);
  if (ps == nullptr) return make_error(render::RenderErrc::invalid_desc, "no procedural scene '{}'", name);
  ProceduralShadowFrame out;
  out.data = ps->build(1);
  ecs::Registry registry;
  auto inst = render::spawn_scene(out.data, registry);
  BRUME_TRY(inst);
  BRUME_TRY(render::update_world_transforms(registry));
  BRUME_TRY(render::extract_frame(registry, {inst->camera, w, h, 0, 0.0}, out.view));
  jobs::JobSystem jobs({.worker_threads = 2});
  auto device = rhi::create_null_device({.jobs = &jobs, .record_trace = false});
  render::GpuScene gpu;
  BRUME_TRY(gpu.upload(*device, out.data));
  auto frame = try_render_shadows(*device, &jobs, gpu, out.view);
  gpu.release(*device);
  BRUME_TRY(frame);
  out.frame = std::move(*frame);
  return out;
}

}  // namespace brume::shadow_test

// Test frames of the core lighting, shared by the null-device suite and the GL suite: a floor
// (optionally a sphere) under lights of every type, rendered through the whole Renderer, read back
// as SceneColor and the G-buffer, and the direct per-pixel sum over every light in double.
#pragma once

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <memory>
#include <vector>

#include "brume/jobs/job_system.hpp"
#include "brume/math/rng.hpp"
#include "brume/render/blackboard_entries.hpp"
#include "brume/render/extract.hpp"
#include "brume/render/renderer.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/render/scene_instance.hpp"
#include "brume/rhi/format.hpp"
#include "brume/scene/camera_path.hpp"

namespace brume::test {

inline constexpr std::uint32_t kLightW = 160, kLightH = 90;

// A floor y = 0 of half-size `half` (kd 0.8, ks 0.02, n 30), a camera at `eye` looking at `target`.
inline scene::SceneData light_floor_scene(float half, glm::dvec3 eye, glm::dvec3 target, bool sphere = false) {
  scene::SceneData s;
  scene::Material m;
  m.name = "floor";
  m.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = 0.5f;
  s.materials.push_back(m);
  scene::Primitive p;
  p.positions = {{-half, 0, -half}, {half, 0, -half}, {half, 0, half}, {-half, 0, half}};
  p.normals.assign(4, glm::vec3(0, 1, 0));
  p.indices = {0, 2, 1, 0, 3, 2};
  p.material = 0;
  s.meshes.push_back({"floor", {p}});
  scene::Node floor;
  floor.name = "floor";
  floor.mesh = 0;
  s.nodes.push_back(floor);
  if (sphere) {
    // A UV sphere of radius 1 at (0, 1, 0): normals over every direction.
    scene::Primitive q;
    const int rings = 24, segs = 48;
    for (int i = 0; i <= rings; ++i)
      for (int j = 0; j <= segs; ++j) {
        const float th = 3.14159265f * static_cast<float>(i) / rings, ph = 6.2831853f * static_cast<float>(j) / segs;
        const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
        q.positions.push_back(n + glm::vec3(0, 1, 0));
        q.normals.push_back(n);
      }
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segs; ++j) {
        const auto a = static_cast<std::uint32_t>(i * (segs + 1) + j), b = a + static_cast<std::uint32_t>(segs + 1);
        q.indices.insert(q.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
      }
    q.material = 0;
    s.meshes.push_back({"sphere", {q}});
    scene::Node sn;
    sn.name = "sphere";
    sn.mesh = 1;
    s.nodes.push_back(sn);
  }
  scene::Camera cam;
  cam.near_m = 0.5f;
  cam.far_m = 200.0f;
  s.cameras.push_back(cam);
  scene::Node cn;
  cn.name = "camera";
  cn.camera = 0;
  cn.local.translation_m = glm::vec3(eye);
  cn.local.rotation = glm::quat(scene::look_at_rotation(eye, target));
  s.nodes.push_back(cn);
  return s;
}

// Adds a light node at `pos`; spot and directional lights shine along `travel`.
inline void add_light(scene::SceneData& s, decltype(scene::Light::value) value, glm::vec3 pos, glm::dvec3 travel = {0, -1, 0}) {
  s.lights.push_back({"light", value});
  scene::Node n;
  n.name = "light";
  n.local.translation_m = pos;
  n.local.rotation = glm::quat(scene::look_at_rotation(glm::dvec3(pos), glm::dvec3(pos) + travel));
  n.light = static_cast<std::int32_t>(s.lights.size() - 1);
  s.nodes.push_back(n);
}

// One rendered frame: SceneColor and the G-buffer as floats, rows from the bottom, 4 per pixel.
struct LightFrameImages {
  std::vector<float> color, normal, albedo, specular, depth;
  render::FrameView view;
};

inline std::vector<float> read_floats(rhi::Device& device, const render::Renderer& r, graph::TextureHandle h,
                                      std::size_t floats) {
  const std::uint64_t id = r.graph().resource(h).backend_id;
  auto bytes = device.read_texture(render::texture_of(id));
  REQUIRE(bytes.ok());
  std::vector<float> out(floats);
  if (bytes->size() == floats * 2) {  // rgba16f
    const auto* half = reinterpret_cast<const std::uint16_t*>(bytes->data());
    for (std::size_t i = 0; i < floats; ++i) out[i] = rhi::half_to_float(half[i]);
  } else if (bytes->size() == floats) {  // rgba8
    const auto* u8 = reinterpret_cast<const std::uint8_t*>(bytes->data());
    for (std::size_t i = 0; i < floats; ++i) out[i] = static_cast<float>(u8[i]) / 255.0f;
  } else {
    REQUIRE(bytes->size() == floats * 4);  // depth32f
    std::memcpy(out.data(), bytes->data(), floats * 4);
  }
  return out;
}

inline LightFrameImages render_light_frame(rhi::Device& device, jobs::JobSystem& jobs, const scene::SceneData& s,
                                           const render::LightCullDesc& cull = {}, std::uint32_t w = kLightW,
                                           std::uint32_t h = kLightH) {
  render::GpuScene gpu;
  REQUIRE(gpu.upload(device, s).ok());
  ecs::Registry registry;
  auto inst = render::spawn_scene(s, registry);
  REQUIRE(inst.ok());
  render::RendererDesc desc;
  desc.width = w;
  desc.height = h;
  desc.light_cull = cull;
  auto r = render::Renderer::create(device, jobs, gpu, desc);
  REQUIRE(r.ok());
  LightFrameImages out;
  REQUIRE(render::update_world_transforms(registry).ok());
  REQUIRE(render::extract_frame(registry, {inst->camera, w, h, 0, 0.0}, out.view).ok());
  const Status st = (*r)->render(registry, out.view);
  INFO((st.ok() ? std::string() : st.error().message));
  REQUIRE(st.ok());
  const auto* color = (*r)->graph().blackboard().find<render::SceneColor>();
  const auto* gb = (*r)->graph().blackboard().find<render::SceneGBuffer>();
  REQUIRE(color != nullptr);
  REQUIRE(gb != nullptr);
  const std::size_t n = std::size_t{w} * h;
  out.color = read_floats(device, **r, color->color, n * 4);
  out.normal = read_floats(device, **r, gb->normal, n * 4);
  out.albedo = read_floats(device, **r, gb->albedo, n * 4);
  out.specular = read_floats(device, **r, gb->specular, n * 4);
  out.depth = read_floats(device, **r, gb->depth, n);
  return out;
}

// The surface point of pixel (x, y) from its window depth, in double.
inline glm::dvec3 pixel_world(const render::FrameView& v, std::uint32_t x, std::uint32_t y, double depth) {
  const glm::dvec4 ndc((x + 0.5) / v.camera.width * 2 - 1, (y + 0.5) / v.camera.height * 2 - 1, depth * 2 - 1, 1);
  const glm::dvec4 q = glm::dmat4(v.camera.inv_view_proj) * ndc;
  return glm::dvec3(q) / q.w;
}

// Radiance of a surface point lit by every light of the view, by the formulas lighting.frag states
// (glTF's range window and cone, Phong), in double, with no culling: the reference the frame must equal.
// With `each`, also every light's own term, in light-buffer order (points, spots, directionals).
inline glm::dvec3 direct_sum(const render::FrameView& v, glm::dvec3 p, glm::dvec3 n, glm::dvec3 kd, glm::dvec3 ks,
                             double shininess, std::vector<glm::dvec3>* each = nullptr) {
  const glm::dvec3 eye(v.camera.position_m);
  const glm::dvec3 to_eye = glm::normalize(eye - p);
  const glm::dvec3 r = glm::reflect(-to_eye, n);
  const auto phong = [&](glm::dvec3 l) {
    return kd * std::max(glm::dot(n, l), 0.0) + ks * std::pow(std::max(glm::dot(r, l), 0.0), std::max(shininess, 1.0));
  };
  const auto window = [](double d, double range) {
    if (range <= 0) return 1.0;
    const double q = std::clamp(1.0 - std::pow(d / range, 4.0), 0.0, 1.0);
    return q * q;
  };
  glm::dvec3 sum(0.0);
  const auto add = [&](glm::dvec3 term) {
    sum += term;
    if (each != nullptr) each->push_back(term);
  };
  const auto& pl = v.point_lights;
  for (std::size_t i = 0; i < pl.size(); ++i) {
    const glm::dvec3 to = glm::dvec3(pl.position_m[i]) - p;
    const double d = glm::length(to);
    add(glm::dvec3(pl.intensity_w_per_sr[i]) * (window(d, pl.range_m[i]) / (d * d)) * phong(to / d));
  }
  const auto& sl = v.spot_lights;
  for (std::size_t i = 0; i < sl.size(); ++i) {
    const glm::dvec3 to = glm::dvec3(sl.position_m[i]) - p;
    const double d = glm::length(to);
    const double cd = -glm::dot(to / d, glm::dvec3(sl.direction[i]));
    const double co = sl.cos_outer[i], ci = sl.cos_inner[i];
    const double t = std::clamp((cd - co) / std::max(ci - co, 1e-3), 0.0, 1.0);
    add(glm::dvec3(sl.intensity_w_per_sr[i]) * (t * t * window(d, sl.range_m[i]) / (d * d)) * phong(to / d));
  }
  const auto& dl = v.directional_lights;
  for (std::size_t i = 0; i < dl.size(); ++i) {
    add(glm::dvec3(dl.irradiance_w_per_m2[i]) * phong(-glm::dvec3(dl.direction[i])));
  }
  return sum;
}

// The reference of pixel i of a frame: its G-buffer inputs (normal, kd, ks, n, depth) lit by direct_sum.
inline glm::dvec3 pixel_reference(const LightFrameImages& f, std::uint32_t x, std::uint32_t y,
                                  std::vector<glm::dvec3>* each = nullptr) {
  const std::size_t i = std::size_t{y} * f.view.camera.width + x;
  const glm::dvec3 n = glm::normalize(glm::dvec3(f.normal[4 * i], f.normal[4 * i + 1], f.normal[4 * i + 2]));
  const glm::dvec3 kd(f.albedo[4 * i], f.albedo[4 * i + 1], f.albedo[4 * i + 2]);
  const glm::dvec3 ks(f.specular[4 * i], f.specular[4 * i + 1], f.specular[4 * i + 2]);
  return direct_sum(f.view, pixel_world(f.view, x, y, f.depth[i]), n, kd, ks, f.specular[4 * i + 3], each);
}

// 256 point lights (a third with a range, with `ranges`) and 32 spot lights (half with a range)
// low over a 24 m floor, each the
// brightest light under itself, so leaving any one out changes some pixel far beyond rounding.
inline scene::SceneData many_lights_scene(std::uint64_t seed, bool ranges = true) {
  scene::SceneData s = light_floor_scene(40.0f, {0.0, 24.0, 14.0}, {0.0, 0.0, -2.0});
  math::Rng rng(seed);
  const auto u = [&](double lo, double hi) { return static_cast<float>(rng.uniform(lo, hi)); };
  for (int i = 0; i < 256; ++i) {
    const glm::vec3 pos(-12.0f + 1.5f * static_cast<float>(i % 16) + u(-0.3, 0.3), u(0.15, 0.4),
                        -14.0f + 1.5f * static_cast<float>(i / 16) + u(-0.3, 0.3));
    const float range = ranges && i % 3 == 0 ? u(1.0, 3.0) : 0.0f;
    add_light(s, scene::PointLight{glm::vec3(u(0.02, 0.2), u(0.02, 0.2), u(0.02, 0.2)), range, {}}, pos);
  }
  for (int i = 0; i < 32; ++i) {
    const glm::vec3 pos(-11.0f + 3.0f * static_cast<float>(i % 8) + u(-0.3, 0.3), u(1.5, 2.5),
                        -13.0f + 6.0f * static_cast<float>(i / 8) + u(-0.3, 0.3));
    const float inner = u(0.4, 0.7);
    add_light(s, scene::SpotLight{glm::vec3(u(0.5, 1.0)), ranges && i % 2 == 0 ? u(3.0, 5.0) : 0.0f, inner, inner + u(0.1, 0.4), {}},
              pos, {u(-0.3, 0.3), -1.0, u(-0.3, 0.3)});
  }
  return s;
}

}  // namespace brume::test

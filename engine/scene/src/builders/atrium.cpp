// The atrium: ground-floor and gallery colonnades round an open courtyard, walls behind them.
#include "brume/scene/atrium.hpp"

#include <cmath>

#include "builder_util.hpp"
#include "geometry.hpp"
#include "brume/math/split_mix64.hpp"

namespace brume::scene {

using namespace build;

SceneData build_atrium(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "atrium";
  const std::int32_t root = add_node(s, "atrium", kNone, glm::vec3(0.0f));
  const std::int32_t stone = add_material(s, opaque("sandstone", {0.62f, 0.55f, 0.45f}, 0.85f));
  const std::int32_t floor_mat = add_material(s, opaque("paving", {0.45f, 0.42f, 0.38f}, 0.75f));
  const std::int32_t plaster = add_material(s, opaque("plaster", {0.75f, 0.70f, 0.62f}, 0.9f));
  const std::int32_t cloth = add_material(s, opaque("banner", {0.55f, 0.08f, 0.06f}, 0.95f));

  const float outer_x = kAtriumHalfX + 4.0f, outer_z = kAtriumHalfZ + 4.0f;  // 4 m deep galleries
  add_node(s, "floor", root, glm::vec3(0.0f), add_mesh(s, "floor", geometry::plane(2 * outer_x, 2 * outer_z, 32, 48), floor_mat));

  // One column mesh per storey (upper ones slimmer), shared by every column of that storey.
  const std::int32_t col_lo = add_mesh(s, "column-ground", geometry::cylinder(0.35f, kAtriumStorey - 0.6f, 24, 8), stone);
  const std::int32_t col_hi = add_mesh(s, "column-gallery", geometry::cylinder(0.25f, kAtriumStorey - 0.6f, 24, 8), stone);
  int c = 0;
  auto colonnade = [&](float y, std::int32_t mesh) {
    for (int i = -4; i <= 4; ++i) {  // long sides, 3 m apart
      for (float side : {-kAtriumHalfX, kAtriumHalfX})
        add_node(s, fmt::format("column-{}", c++), root, {side, y, static_cast<float>(i) * 3.0f}, mesh);
    }
    for (int i = -2; i <= 2; ++i) {  // short sides, corners already placed
      for (float side : {-kAtriumHalfZ, kAtriumHalfZ})
        add_node(s, fmt::format("column-{}", c++), root, {static_cast<float>(i) * 3.2f, y, side}, mesh);
    }
  };
  colonnade(0.0f, col_lo);
  colonnade(kAtriumStorey, col_hi);

  // Architraves over each colonnade and the gallery floor, as rings of four boxes.
  auto ring = [&](const char* name, float y, float half_thick, float inner, float width, std::int32_t mat) {
    Primitive p;
    geometry::append(p, geometry::box({inner + width, half_thick, width / 2}), {0, 0, kAtriumHalfZ + width / 2 - 0.3f});
    geometry::append(p, geometry::box({inner + width, half_thick, width / 2}), {0, 0, -kAtriumHalfZ - width / 2 + 0.3f});
    geometry::append(p, geometry::box({width / 2, half_thick, kAtriumHalfZ}), {kAtriumHalfX + width / 2 - 0.3f, 0, 0});
    geometry::append(p, geometry::box({width / 2, half_thick, kAtriumHalfZ}), {-kAtriumHalfX - width / 2 + 0.3f, 0, 0});
    add_node(s, name, root, {0.0f, y, 0.0f}, add_mesh(s, name, std::move(p), mat));
  };
  ring("gallery-floor", kAtriumStorey - 0.3f, 0.3f, kAtriumHalfX, 4.6f, stone);
  ring("roof", 2 * kAtriumStorey - 0.3f, 0.3f, kAtriumHalfX, 4.6f, stone);

  // Outer walls behind the galleries.
  Primitive walls;
  const float h = kAtriumStorey;  // half height of the two storeys
  geometry::append(walls, geometry::box({outer_x, h, 0.3f}), {0, h, outer_z});
  geometry::append(walls, geometry::box({outer_x, h, 0.3f}), {0, h, -outer_z});
  geometry::append(walls, geometry::box({0.3f, h, outer_z}), {outer_x, h, 0});
  geometry::append(walls, geometry::box({0.3f, h, outer_z}), {-outer_x, h, 0});
  add_node(s, "walls", root, glm::vec3(0.0f), add_mesh(s, "walls", std::move(walls), plaster));

  // Banners hanging in the gallery openings, their lengths varying with the seed.
  for (int k = 0; k < 4; ++k) {
    const float len = rng.uniform(2.0f, 3.5f);
    const float z = -6.0f + 4.0f * static_cast<float>(k);
    Primitive banner = geometry::box({0.02f, len / 2, 0.6f});
    const float x = (k % 2 == 0 ? -1.0f : 1.0f) * (kAtriumHalfX + 0.4f);
    add_node(s, fmt::format("banner-{}", k), root, {x, 2 * kAtriumStorey - 0.6f - len / 2, z},
             add_mesh(s, fmt::format("banner-{}", k), std::move(banner), cloth));
  }

  // Sun high over the courtyard, sky, and two torches in the ground-floor galleries.
  Light sun{"", DirectionalLight{{700.0f, 680.0f, 640.0f}, 0.00465f, {true, 2048}}};
  const std::int32_t sn = add_light(s, "sun", root, glm::vec3(0.0f), sun);
  s.nodes[static_cast<std::size_t>(sn)].local.rotation = glm::quat(look_at_rotation({0, 0, 0}, {0.35, -0.8, 0.25}));
  s.sky = Sky{{0.03f, 0.05f, 0.12f}, {0.08f, 0.08f, 0.09f}};
  add_light(s, "torch-0", root, {-kAtriumHalfX - 3.5f, 2.5f, -6.0f}, Light{"", PointLight{{2.0f, 1.3f, 0.5f}, 0.0f, {true, 512}}});
  add_light(s, "torch-1", root, {kAtriumHalfX + 3.5f, 2.5f, 6.0f}, Light{"", PointLight{{2.0f, 1.3f, 0.5f}, 0.0f, {true, 512}}});

  s.cameras.push_back(Camera{});
  const CameraPath path = atrium_camera_path();
  const std::int32_t cam = add_looking_node(s, "camera", path.keyframes[0].position_m, path.keyframes[0].look_at_m);
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

CameraPath atrium_camera_path() {
  const double eye = 1.7;
  CameraPath p;
  // Walk the west gallery turning towards the courtyard (strafing), step in, look up at the
  // sky and back down, then orbit the centre.
  const glm::dvec3 centre(0.0, eye, 0.0);
  p.keyframes = {key(0.0, {-kAtriumHalfX - 2.0, eye, 10.0}, {-kAtriumHalfX - 2.0, eye, -10.0}),
                 key(8.0, {-kAtriumHalfX - 2.0, eye, -4.0}, {0.0, eye, -4.0}),
                 key(12.0, {-3.0, eye, -2.0}, centre),
                 key(15.0, {-3.0, eye, -2.0}, {0.0, 9.0, 0.0}),
                 key(18.0, {-3.0, eye, -2.0}, centre),
                 key(30.0, {3.0, eye, 3.0}, centre)};
  p.segments = {segment(SegmentType::walk, Ease::in_out), segment(SegmentType::spline, Ease::in_out),
                segment(SegmentType::hold, Ease::in_out), segment(SegmentType::hold, Ease::in_out),
                segment(SegmentType::orbit, Ease::in_out)};
  p.segments[0].face_forward = false;
  p.segments[4].center_m = centre;
  return p;
}

}  // namespace brume::scene

// The village builder: a square at dusk in fog, with every technique's subject in one frame.
#include "brume/scene/village.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

#include "brume/math/split_mix64.hpp"
#include "brume/scene/cloudscape.hpp"
#include "brume/scene/slime.hpp"
#include "builder_util.hpp"
#include "geometry.hpp"

namespace brume::scene {
using namespace build;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kEye = 1.7f;
// The LPV covers the statue and the slime beside it (one volume: SSLPV owns what is inside).
constexpr glm::vec3 kStatueAt{0.0f, 0.0f, 0.0f};
constexpr glm::vec3 kSlimeAt{2.2f, 0.0f, 1.6f};

Material translucent(std::string name, glm::vec3 colour, float roughness, glm::vec3 sigma_a_per_m,
                     glm::vec3 sigma_s_reduced_per_m, float ior) {
  Material m = opaque(std::move(name), colour, roughness);
  TranslucentMaterial t;
  t.sigma_a_per_m = sigma_a_per_m;
  t.sigma_s_reduced_per_m = sigma_s_reduced_per_m;
  t.ior = ior;
  m.translucent = t;
  return m;
}

// The lowest point of a primitive, to stand it on a surface.
float min_y(const Primitive& p) {
  float y = std::numeric_limits<float>::infinity();
  for (const glm::vec3& v : p.positions) y = std::min(y, v.y);
  return y;
}

void set_rotation(SceneData& s, std::int32_t node, glm::dvec3 eye, glm::dvec3 target) {
  s.nodes[static_cast<std::size_t>(node)].local.rotation = glm::quat(look_at_rotation(eye, target));
}

// A house: walls as one box, a pyramid roof; `half` its footprint's half-size.
void add_house(SceneData& s, std::int32_t root, int index, glm::vec3 at, glm::vec2 half, float height,
               std::int32_t wall_mat, std::int32_t roof_mat) {
  Primitive walls = geometry::box({half.x, height * 0.5f, half.y});
  const std::int32_t w = add_mesh(s, fmt::format("house-{}", index), std::move(walls), wall_mat);
  add_node(s, fmt::format("house-{}", index), root, at + glm::vec3(0.0f, height * 0.5f, 0.0f), w);
  Primitive roof = geometry::pyramid(std::max(half.x, half.y) + 0.3f, 2.0f);
  const std::int32_t r = add_mesh(s, fmt::format("house-roof-{}", index), std::move(roof), roof_mat);
  add_node(s, fmt::format("house-roof-{}", index), root, at + glm::vec3(0.0f, height, 0.0f), r);
}

// The shop: four walls with a door and a window cut in the front, a roof, a counter inside.
// Its interior lantern is shadowed, so its light leaves through the two openings only.
void add_shop(SceneData& s, std::int32_t root, std::int32_t wall_mat, std::int32_t roof_mat, std::int32_t wood_mat) {
  const float z0 = kVillageShopFrontZ, z1 = kVillageShopFrontZ - 6.0f, hw = kVillageShopHalfWidth, h = kVillageShopHeight;
  const float t = 0.15f;  // wall half-thickness
  Primitive walls = geometry::box({hw, h * 0.5f, t});                                       // back
  geometry::append(walls, geometry::box({t, h * 0.5f, 3.0f}), {-hw, 0.0f, 3.0f - t});       // left
  geometry::append(walls, geometry::box({t, h * 0.5f, 3.0f}), {hw, 0.0f, 3.0f - t});        // right
  // Front wall (z = z0) from x = -hw to hw: door at x in [-0.6, 0.6] (2.3 m high), window at
  // x in [1.2, 2.8], y in [1.0, 2.2].
  const float front = (z0 - z1) - t;
  auto front_piece = [&](float xa, float xb, float ya, float yb) {
    geometry::append(walls, geometry::box({(xb - xa) * 0.5f, (yb - ya) * 0.5f, t}),
                     {(xa + xb) * 0.5f, (ya + yb) * 0.5f - h * 0.5f, front});
  };
  front_piece(-hw, -0.6f, 0.0f, h);
  front_piece(-0.6f, 0.6f, 2.3f, h);
  front_piece(0.6f, 1.2f, 0.0f, h);
  front_piece(1.2f, 2.8f, 0.0f, 1.0f);
  front_piece(1.2f, 2.8f, 2.2f, h);
  front_piece(2.8f, hw, 0.0f, h);
  const std::int32_t shop = add_mesh(s, "shop-walls", std::move(walls), wall_mat);
  add_node(s, "shop", root, {0.0f, h * 0.5f, z1 + t}, shop);
  Primitive roof = geometry::box({hw + 0.3f, 0.12f, 3.3f});
  geometry::append(roof, geometry::pyramid(hw + 0.3f, 1.8f), {0.0f, 0.12f, 0.0f});
  add_node(s, "shop-roof", root, {0.0f, h + 0.12f, (z0 + z1) * 0.5f}, add_mesh(s, "shop-roof", std::move(roof), roof_mat));
  // The window's display shelf, just inside the window, and a counter at the back.
  add_node(s, "shop-shelf", root, {2.0f, 0.95f, z0 - 0.45f},
           add_mesh(s, "shop-shelf", geometry::box({0.9f, 0.05f, 0.3f}), wood_mat));
  add_node(s, "shop-counter", root, {-1.5f, 0.5f, z1 + 1.2f},
           add_mesh(s, "shop-counter", geometry::box({1.4f, 0.5f, 0.4f}), wood_mat));
}

// A tree: a trunk and a crown of overlapping spheres with gaps the low sun shines through.
void add_tree(SceneData& s, std::int32_t root, int index, glm::vec3 at, math::SplitMix64& rng, std::int32_t bark_mat,
              std::int32_t leaf_mat) {
  const float height = rng.uniform(3.0f, 4.0f);
  add_node(s, fmt::format("tree-trunk-{}", index), root, at,
           add_mesh(s, fmt::format("tree-trunk-{}", index), geometry::cylinder(0.18f, height, 10, 1), bark_mat));
  Primitive crown = geometry::sphere(0.7f, 12, 6);
  for (int k = 0; k < 9; ++k) {
    const float a = rng.uniform(0.0f, 2.0f * kPi);
    const float r = rng.uniform(0.6f, 1.4f);
    const float y = rng.uniform(-0.5f, 1.0f);
    geometry::append(crown, geometry::sphere(rng.uniform(0.4f, 0.7f), 12, 6), {r * std::cos(a), y, r * std::sin(a)});
  }
  add_node(s, fmt::format("tree-crown-{}", index), root, at + glm::vec3(0.0f, height + 0.3f, 0.0f),
           add_mesh(s, fmt::format("tree-crown-{}", index), std::move(crown), leaf_mat));
}

}  // namespace

SceneData build_village(std::uint64_t seed) {
  math::SplitMix64 rng(seed);
  SceneData s;
  s.name = "village";
  const std::int32_t root = add_node(s, "village", kNone, glm::vec3(0.0f));

  const std::int32_t grass = add_material(s, opaque("grass", {0.16f, 0.20f, 0.11f}, 0.95f));
  const std::int32_t cobble = add_material(s, opaque("cobbles", {0.38f, 0.36f, 0.33f}, 0.85f));
  const std::int32_t plaster = add_material(s, opaque("plaster", {0.70f, 0.64f, 0.55f}, 0.9f));
  const std::int32_t tiles = add_material(s, opaque("roof-tiles", {0.42f, 0.18f, 0.12f}, 0.8f));
  const std::int32_t wood = add_material(s, opaque("wood", {0.33f, 0.22f, 0.14f}, 0.7f));
  const std::int32_t bark = add_material(s, opaque("bark", {0.22f, 0.16f, 0.11f}, 0.9f));
  const std::int32_t leaves = add_material(s, opaque("leaves", {0.12f, 0.22f, 0.08f}, 0.9f));
  const std::int32_t iron = add_material(s, opaque("iron", {0.25f, 0.25f, 0.26f}, 0.5f, 1.0f));
  const std::int32_t stone = add_material(s, opaque("plinth-stone", {0.45f, 0.44f, 0.42f}, 0.8f));
  // Jade as in the translucent scene (mean free path ~1 mm, weakly absorbing in green).
  const std::int32_t jade = add_material(s, translucent("jade", {0.35f, 0.65f, 0.40f}, 0.25f, {60.0f, 8.0f, 45.0f},
                                                        {900.0f, 1100.0f, 950.0f}, 1.62f));
  // Candle wax: paraffin scatters strongly and barely absorbs, a little more in blue.
  const std::int32_t wax = add_material(s, translucent("candle-wax", {0.92f, 0.86f, 0.70f}, 0.4f, {1.5f, 3.0f, 9.0f},
                                                       {1200.0f, 1300.0f, 1400.0f}, 1.45f));
  // The slime scene's green slime.
  Material slime_mat = translucent("slime", {0.3f, 0.8f, 0.25f}, 0.15f, {12.0f, 1.5f, 14.0f}, {180.0f, 220.0f, 160.0f}, 1.4f);
  slime_mat.translucent->g = 0.2f;
  const std::int32_t slime = add_material(s, std::move(slime_mat));
  Material glow = opaque("lantern-glow", {1.0f, 0.9f, 0.7f}, 0.3f);
  glow.emissive_factor = {1.0f, 0.62f, 0.28f};
  const std::int32_t glow_mat = add_material(s, std::move(glow));

  add_node(s, "ground", root, glm::vec3(0.0f), add_mesh(s, "ground", geometry::plane(160.0f, 160.0f, 16, 16), grass));
  add_node(s, "square", root, {0.0f, 0.01f, 0.0f},
           add_mesh(s, "square", geometry::plane(2.0f * kVillageSquareHalf, 2.0f * kVillageSquareHalf, 8, 8), cobble));
  // The street the walk comes up, south of the square.
  add_node(s, "street", root, {0.0f, 0.01f, kVillageSquareHalf + 12.0f},
           add_mesh(s, "street", geometry::plane(4.0f, 24.0f, 2, 8), cobble));

  // Houses round the square (the north side's middle is the shop), and along the street.
  int house = 0;
  for (float x : {-16.0f, -8.0f, 8.0f, 16.0f}) {
    add_house(s, root, house++, {x, 0.0f, -15.0f}, {3.0f, 3.0f}, rng.uniform(4.0f, 5.5f), plaster, tiles);
  }
  for (float z : {-6.0f, 2.0f, 10.0f}) {
    add_house(s, root, house++, {-15.0f, 0.0f, z}, {3.0f, 3.0f}, rng.uniform(4.0f, 5.5f), plaster, tiles);
    add_house(s, root, house++, {15.0f, 0.0f, z}, {3.0f, 3.0f}, rng.uniform(4.0f, 5.5f), plaster, tiles);
  }
  for (float z : {16.0f, 24.0f, 32.0f}) {
    add_house(s, root, house++, {-6.5f, 0.0f, z}, {3.0f, 3.2f}, rng.uniform(4.0f, 5.0f), plaster, tiles);
    add_house(s, root, house++, {6.5f, 0.0f, z}, {3.0f, 3.2f}, rng.uniform(4.0f, 5.0f), plaster, tiles);
  }
  add_shop(s, root, plaster, tiles, wood);

  int tree = 0;
  for (glm::vec3 at : {glm::vec3(-7.0f, 0.0f, -7.0f), glm::vec3(7.0f, 0.0f, -7.0f), glm::vec3(-7.5f, 0.0f, 6.5f),
                       glm::vec3(7.5f, 0.0f, 6.5f), glm::vec3(-3.0f, 0.0f, 20.0f)}) {
    add_tree(s, root, tree++, at, rng, bark, leaves);
  }

  // The statue on its plinth in the middle of the square.
  add_node(s, "statue-plinth", root, kStatueAt + glm::vec3(0.0f, 0.4f, 0.0f),
           add_mesh(s, "statue-plinth", geometry::box({0.5f, 0.4f, 0.5f}), stone));
  Primitive statue = geometry::revolved(
      [](float theta, float) {
        const float v = theta / kPi;
        const float head = 0.09f * std::exp(-std::pow((v - 0.12f) / 0.09f, 2.0f));
        const float body = 0.13f * std::exp(-std::pow((v - 0.55f) / 0.22f, 2.0f));
        const float base = 0.15f * std::exp(-std::pow((v - 0.95f) / 0.08f, 2.0f));
        return 0.04f + head + body + base;
      },
      48, 64);
  // Life-size: the translucent scene's figure, 2.5 times larger, on a plinth in the square.
  for (auto& p : statue.positions) p *= glm::vec3(2.5f, 5.5f, 2.5f);
  for (auto& n : statue.normals) n = glm::normalize(n / glm::vec3(2.5f, 5.5f, 2.5f));
  const float statue_lift = 0.8f - min_y(statue);  // on the plinth's top
  add_node(s, "jade-statue", root, kStatueAt + glm::vec3(0.0f, statue_lift, 0.0f),
           add_mesh(s, "jade-statue", std::move(statue), jade));

  // The slime creature beside the statue: a few merged blobs, 60% of the slime scene's size.
  Primitive blobs = polygonise_slime(SlimeField(seed, 5), 0.0, 40);
  for (auto& p : blobs.positions) p *= 0.6f;
  const float slime_lift = -min_y(blobs);  // resting on the cobbles
  add_node(s, "slime", root, kSlimeAt + glm::vec3(0.0f, slime_lift, 0.0f), add_mesh(s, "slime", std::move(blobs), slime));

  LpvVolume lpv;
  lpv.bounds_min_m = {-1.2f, 0.0f, -1.2f};
  lpv.bounds_max_m = {3.6f, 2.8f, 3.2f};
  s.lpv_volumes.push_back(lpv);

  // Candles in the shop window (outside the LPV: BRDF-SSS's), and their flames.
  for (int k = 0; k < 3; ++k) {
    const float x = 1.5f + 0.5f * static_cast<float>(k);
    const float hgt = 0.18f + 0.06f * static_cast<float>(k);
    add_node(s, fmt::format("candle-{}", k), root, {x, 1.0f, kVillageShopFrontZ - 0.45f},
             add_mesh(s, fmt::format("candle-{}", k), geometry::cylinder(0.035f, hgt, 16, 2), wax));
    add_light(s, fmt::format("candle-flame-{}", k), root, {x, 1.0f + hgt + 0.03f, kVillageShopFrontZ - 0.45f},
              Light{"", PointLight{{0.08f, 0.05f, 0.02f}, 3.0f, {}}});
  }
  // The shop's lantern: shadowed, so its light leaves by the door and the window.
  add_light(s, "shop-lantern", root, {0.0f, 2.8f, kVillageShopFrontZ - 3.0f},
            Light{"", PointLight{{2.0f, 1.3f, 0.6f}, 0.0f, {true, 512}}});

  // Street lanterns: posts along the street and round the square, and strings of small lamps
  // across the square: a few hundred lights, each with a range so the tile lists stay short.
  const std::int32_t post_mesh = add_mesh(s, "lantern-post", geometry::cylinder(0.05f, 2.6f, 8, 1), iron);
  const std::int32_t globe_mesh = add_mesh(s, "lantern-globe", geometry::sphere(0.09f, 10, 5), glow_mat);
  int lantern = 0;
  auto add_lantern = [&](glm::vec3 at, float power, float range, bool post) {
    const glm::vec3 tint(1.0f, rng.uniform(0.58f, 0.70f), rng.uniform(0.25f, 0.35f));
    if (post) add_node(s, fmt::format("lantern-post-{}", lantern), root, at - glm::vec3(0.0f, 2.6f, 0.0f), post_mesh);
    add_node(s, fmt::format("lantern-globe-{}", lantern), root, at, globe_mesh);
    add_light(s, fmt::format("lantern-{}", lantern), root, at, Light{"", PointLight{power * tint, range, {}}});
    ++lantern;
  };
  for (int k = 0; k < 8; ++k) {  // posts along both sides of the street
    const float z = kVillageSquareHalf + 2.0f + 3.0f * static_cast<float>(k);
    add_lantern({-2.4f, 2.6f, z}, 0.3f, 5.0f, true);
    add_lantern({2.4f, 2.6f, z}, 0.3f, 5.0f, true);
  }
  for (int k = 0; k < 16; ++k) {  // posts round the square
    const float a = 2.0f * kPi * (static_cast<float>(k) + 0.5f) / 16.0f;
    add_lantern({8.0f * std::cos(a), 2.6f, 8.0f * std::sin(a)}, 0.3f, 5.0f, true);
  }
  for (int string = 0; string < 8; ++string) {  // strings of lamps across the square, 5 m up
    const float a = kPi * static_cast<float>(string) / 8.0f;
    const glm::vec3 dir(std::cos(a), 0.0f, std::sin(a));
    for (int k = 0; k < 30; ++k) {
      const float u = -8.5f + 17.0f * (static_cast<float>(k) + 0.5f) / 30.0f;
      const float sag = 0.6f * (1.0f - (u / 8.5f) * (u / 8.5f));
      add_lantern(glm::vec3(0.0f, 5.0f - sag, 0.0f) + u * dir, 0.01f, 3.0f, false);
    }
  }

  // A lamp on the shop's corner shining a shadowed spot on the statue.
  const glm::vec3 spot_at{-4.0f, 4.5f, -9.0f};
  const std::int32_t spot = add_light(s, "statue-spot", root, spot_at,
                                      Light{"", SpotLight{{30.0f, 26.0f, 20.0f}, 0.0f, 0.12f, 0.22f, {true, 512}}});
  set_rotation(s, spot, spot_at, kStatueAt + glm::vec3(0.0f, 1.3f, 0.0f));

  // The low sun from the west-south-west, 7 degrees up, reddened: shafts through the tree crowns.
  s.lights.push_back({"sun", DirectionalLight{{1.6f, 0.70f, 0.22f}, 0.00465f, {true, 2048}}});
  const std::int32_t sun = add_node(s, "sun", kNone, glm::vec3(0.0f));
  s.nodes[static_cast<std::size_t>(sun)].light = static_cast<std::int32_t>(s.lights.size() - 1);
  set_rotation(s, sun, {0.0, 0.0, 0.0}, {0.90, -0.122, -0.42});
  s.sky = Sky{{0.006f, 0.009f, 0.025f}, {0.04f, 0.022f, 0.012f}};

  ParticipatingMedium fog;
  fog.extinction_per_m = glm::vec3(0.03f);
  fog.albedo = glm::vec3(0.9f);
  fog.g = 0.3f;  // mild forward scattering: the fog glows round the lamps and towards the sun
  s.media.push_back(fog);

  // Small cumulus over the roofs: 48 x 12 x 48 cells of 5 m, features ~60 m.
  CloudGridShape shape;
  shape.size[0] = 48;
  shape.size[1] = 12;
  shape.size[2] = 48;
  shape.cell_m[0] = shape.cell_m[1] = shape.cell_m[2] = 5.0f;
  shape.feature_m = 60.0f;
  DensityGrid grid = cloud_density_grid(seed, shape);
  grid.name = "village-clouds";
  s.grids.push_back(std::move(grid));
  CloudVolume cloud;
  cloud.bounds_min_m = {-120.0f, kVillageCloudBaseM, -120.0f};
  cloud.bounds_max_m = {120.0f, kVillageCloudBaseM + 60.0f, 120.0f};
  cloud.density_grid = static_cast<std::int32_t>(s.grids.size() - 1);
  cloud.extinction_per_m = 0.05f;
  s.cloud_volumes.push_back(cloud);

  s.cameras.push_back(Camera{1.0f, 0.05f, 600.0f, 0.0f});
  const CameraPath path = village_camera_path();
  const std::int32_t cam = add_looking_node(s, "camera", path.keyframes[0].position_m, path.keyframes[0].look_at_m);
  s.nodes[static_cast<std::size_t>(cam)].camera = 0;
  return s;
}

glm::vec3 village_slime_offset_m(double time_s) {
  // An ellipse through the rest position kSlimeAt, centred 0.7 m nearer the statue along z.
  const double a = 2.0 * std::numbers::pi * time_s / 19.0;
  return {static_cast<float>(0.5 * std::sin(a)), 0.0f, static_cast<float>(0.7 * (std::cos(a) - 1.0))};
}

CameraPath village_camera_path() {
  const double eye = kEye;
  const glm::dvec3 statue(kStatueAt.x, 1.4, kStatueAt.z);
  const double door_z = kVillageShopFrontZ;
  CameraPath p;
  // Walk up the street into the square.
  p.keyframes.push_back(key(0.0, {0.0, eye, 32.0}, {0.0, eye, 0.0}));
  p.segments.push_back(segment(SegmentType::walk, Ease::in_out));
  p.keyframes.push_back(key(8.0, {0.0, eye, 8.0}, statue));
  // Turn round the statue and the slime, looking at them.
  p.segments.push_back(segment(SegmentType::spline, Ease::in_out));
  p.keyframes.push_back(key(13.0, {4.5, eye, 5.0}, {1.2, 1.0, 0.8}));
  // Stop and look up at the clouds over the roofs, to the west where the low sun lights their
  // sides (to the north they show only their unlit bases, barely above the dusk sky).
  p.segments.push_back(segment(SegmentType::hold, Ease::in_out));
  p.keyframes.push_back(key(17.0, {4.5, eye, 5.0}, {-60.0, 45.0, 10.0}, 70.0));
  // Walk to the shop's door, looking at the lit window, and straight through the door's middle
  // (the keyframes' orientations, not the walking direction: the head turns into the shop).
  p.segments.push_back(segment(SegmentType::spline, Ease::in_out));
  p.keyframes.push_back(key(23.0, {0.0, eye, door_z + 3.0}, {2.0, 1.2, door_z}));
  CameraSegment enter = segment(SegmentType::walk, Ease::in_out);
  enter.face_forward = false;
  p.segments.push_back(enter);
  p.keyframes.push_back(key(26.0, {0.0, eye, door_z - 1.5}, {0.0, eye, door_z - 6.0}));
  // Inside: step aside and turn to the candles in the window, then to the door.
  p.segments.push_back(segment(SegmentType::spline, Ease::in_out));
  p.keyframes.push_back(key(29.0, {-1.5, eye, door_z - 3.5}, {2.0, 1.1, door_z - 0.45}));
  p.segments.push_back(segment(SegmentType::hold, Ease::in_out));
  p.keyframes.push_back(key(32.0, {-1.5, eye, door_z - 3.5}, {0.0, eye, door_z + 6.0}));
  // Back to the door's middle, and out into the square.
  p.segments.push_back(segment(SegmentType::spline, Ease::in_out));
  p.keyframes.push_back(key(34.0, {0.0, eye, door_z - 1.0}, {0.0, eye, door_z + 6.0}));
  p.segments.push_back(segment(SegmentType::walk, Ease::in_out));
  p.keyframes.push_back(key(38.0, {0.0, eye, door_z + 5.0}, {0.0, eye, 10.0}));
  return p;
}

}  // namespace brume::scene

// Component validation: defaults are valid, and each out-of-range field is rejected with a message
// naming component, field and value (the boundary rule of ARCHITECTURE.md "Invariants").
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "brume/scene/camera.hpp"
#include "brume/scene/cloud_volume.hpp"
#include "brume/scene/density_grid.hpp"
#include "brume/scene/directional_light.hpp"
#include "brume/scene/lpv_volume.hpp"
#include "brume/scene/material.hpp"
#include "brume/scene/participating_medium.hpp"
#include "brume/scene/point_light.hpp"
#include "brume/scene/scene_error.hpp"
#include "brume/scene/spot_light.hpp"
#include "brume/scene/transform.hpp"

using namespace brume;
using namespace brume::scene;
using Catch::Matchers::Contains;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

void require_rejected(const Status& s, const std::string& fragment) {
  REQUIRE_FALSE(s.ok());
  CHECK(s.error().code == code(SceneErrc::invalid_component));
  CHECK_THAT(s.error().message, Contains(fragment));
}

}  // namespace

TEST_CASE("default components are valid", "[null][scene]") {
  CHECK(validate(Transform{}).ok());
  CHECK(validate(Camera{}).ok());
  CHECK(validate(PointLight{}).ok());
  CHECK(validate(SpotLight{}).ok());
  CHECK(validate(DirectionalLight{}).ok());
  CHECK(validate(ParticipatingMedium{}).ok());
  CHECK(validate(TranslucentMaterial{}).ok());
  CHECK(validate(LpvVolume{}).ok());
  CHECK(validate(Material{}).ok());
  CloudVolume cloud;
  cloud.bounds_max_m = glm::vec3(1.0f);
  cloud.density_grid = 0;
  CHECK(validate(cloud).ok());
}

TEST_CASE("light validation names the field and value", "[null][scene]") {
  require_rejected(validate(PointLight{{kNaN, 1.0f, 1.0f}, 0.0f, {}}), "PointLight.intensity_w_per_sr = (nan, 1, 1)");
  require_rejected(validate(PointLight{{1.0f, -2.0f, 1.0f}, 0.0f, {}}), "PointLight.intensity_w_per_sr = (1, -2, 1)");
  require_rejected(validate(PointLight{{1.0f, 1.0f, 1.0f}, -1.0f, {}}), "PointLight.range_m = -1");
  SpotLight spot;
  spot.inner_cone_rad = 0.8f;  // beyond the default outer cone, pi/4
  require_rejected(validate(spot), "SpotLight.inner_cone_rad = 0.8");
  spot = SpotLight{};
  spot.outer_cone_rad = 2.0f;  // > pi/2 is not a cone glTF allows
  require_rejected(validate(spot), "outer_cone_rad = 2");
  require_rejected(validate(DirectionalLight{{kInf, 0.0f, 0.0f}, 0.0f, {}}), "DirectionalLight.irradiance_w_per_m2 = (inf");
}

TEST_CASE("medium validation rejects g = +-1, negative or non-finite kappa_t and bad orders", "[null][scene]") {
  ParticipatingMedium m;
  for (float g : {1.0f, -1.0f, 1.5f, kNaN}) {
    m = ParticipatingMedium{};
    m.g = g;
    require_rejected(validate(m), fmt::format("ParticipatingMedium.g = {}", g));
  }
  m = ParticipatingMedium{};
  m.g = 0.999f;  // strongly forward but still a function
  CHECK(validate(m).ok());
  m = ParticipatingMedium{};
  m.extinction_per_m = {0.1f, -0.1f, 0.1f};
  require_rejected(validate(m), "ParticipatingMedium.extinction_per_m = (0.1, -0.1, 0.1)");
  m.extinction_per_m = {kNaN, 0.1f, 0.1f};
  require_rejected(validate(m), "extinction_per_m = (nan");
  m = ParticipatingMedium{};
  m.albedo = {1.2f, 0.5f, 0.5f};
  require_rejected(validate(m), "ParticipatingMedium.albedo = (1.2, 0.5, 0.5)");
  m = ParticipatingMedium{};
  m.legendre_order = kMaxLegendreOrder + 1;
  require_rejected(validate(m), "legendre_order = 16");
  m = ParticipatingMedium{};
  m.bounded = true;  // bounds left at zero: an empty box
  require_rejected(validate(m), "ParticipatingMedium.bounds");
}

TEST_CASE("translucent, cloud, lpv and grid validation", "[null][scene]") {
  TranslucentMaterial t;
  t.ior = 0.9f;  // below vacuum's
  require_rejected(validate(t), "TranslucentMaterial.ior = 0.9");
  t = TranslucentMaterial{};
  t.g = -1.0f;
  require_rejected(validate(t), "TranslucentMaterial.g = -1");
  t = TranslucentMaterial{};
  t.sigma_s_reduced_per_m = {1.0f, kNaN, 1.0f};
  require_rejected(validate(t), "sigma_s_reduced_per_m = (1, nan, 1)");
  t = TranslucentMaterial{};
  t.attenuation_distance_m = 0.0f;
  require_rejected(validate(t), "attenuation_distance_m = 0");

  CloudVolume c;
  c.bounds_max_m = glm::vec3(1.0f);
  require_rejected(validate(c), "CloudVolume.density_grid = -1");
  c.density_grid = 0;
  c.g = 1.0f;
  require_rejected(validate(c), "CloudVolume.g = 1");

  LpvVolume l;
  l.resolution[1] = 0;
  require_rejected(validate(l), "LpvVolume.resolution[1] = 0");

  DensityGrid g;
  g.size[0] = 2;
  g.size[1] = 2;
  g.size[2] = 1;
  g.values = {0.0f, 1.0f, 2.0f};
  require_rejected(validate(g), "3 entries for a 2x2x1 grid (4 expected)");
  g.values = {0.0f, 1.0f, -2.0f, 0.5f};
  require_rejected(validate(g), "DensityGrid.values[2] = -2");
}

TEST_CASE("transform and camera validation", "[null][scene]") {
  Transform t;
  t.rotation = glm::quat(2.0f, 0.0f, 0.0f, 0.0f);
  require_rejected(validate(t), "Transform.rotation");
  t = Transform{};
  t.scale = {1.0f, 0.0f, 1.0f};
  require_rejected(validate(t), "Transform.scale = (1, 0, 1)");
  Camera c;
  c.near_m = 10.0f;
  c.far_m = 1.0f;
  require_rejected(validate(c), "Camera.near_m = 10, far_m = 1");
}

TEST_CASE("sigma_a from KHR_materials_volume follows Beer-Lambert", "[null][scene]") {
  // Definition: after distance d, white light has become colour c: exp(-sigma_a d) = c.
  const glm::vec3 colour(0.5f, 0.25f, 1.0f);
  const float d = 0.02f;
  const glm::vec3 s = sigma_a_from_volume(colour, d);
  for (int i = 0; i < 3; ++i) CHECK(std::exp(-s[i] * d) == Approx(colour[i]).epsilon(1e-5));  // float log/exp
  CHECK(sigma_a_from_volume(colour, kInf) == glm::vec3(0.0f));  // infinite distance: no absorption
}

TEST_CASE("to_matrix composes T * R * S", "[null][scene]") {
  // A point on +X, scaled by 2, turned 90 degrees about +Y (+X -> -Z), moved by (1, 2, 3).
  Transform t;
  t.translation_m = {1.0f, 2.0f, 3.0f};
  t.rotation = glm::angleAxis(0.5f * 3.14159265f, glm::vec3(0, 1, 0));
  t.scale = glm::vec3(2.0f);
  const glm::vec4 p = to_matrix(t) * glm::vec4(1, 0, 0, 1);
  // 1e-5: one float rotation of a unit-sized vector.
  CHECK(p.x == Approx(1.0f).margin(1e-5));
  CHECK(p.y == Approx(2.0f).margin(1e-5));
  CHECK(p.z == Approx(1.0f).margin(1e-5));
}

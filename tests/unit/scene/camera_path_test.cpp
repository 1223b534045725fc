// Camera path sampling: C1 position (bounded second differences), constant speed within 1%,
// walk bob, orbit geometry, hold, look-at rotations and fixed-step determinism.
#include <catch2/catch.hpp>
#include <cmath>
#include <glm/geometric.hpp>

#include "brume/scene/camera_path_player.hpp"
#include "brume/scene/camera_path_sampler.hpp"
#include "brume/scene/pavilion.hpp"

using namespace brume::scene;

namespace {

CameraKeyframe key(double t, glm::dvec3 p, glm::dvec3 target) {
  CameraKeyframe k;
  k.time_s = t;
  k.position_m = p;
  k.has_look_at = true;
  k.look_at_m = target;
  return k;
}

CameraSegment seg(SegmentType t, Ease e = Ease::none) {
  CameraSegment s;
  s.type = t;
  s.ease = e;
  return s;
}

// Largest |P(t+h) - 2P(t) + P(t-h)| / h^2 over [t0, t1]: a velocity jump J anywhere shows up as
// about J / h, a C1 path with bounded acceleration stays below that acceleration.
double max_second_difference(const CameraPathSampler& s, double h) {
  double worst = 0.0;
  const double t0 = s.path().start_time_s() + h, t1 = s.path().end_time_s() - h;
  // Step h/3 so every keyframe falls strictly inside some stencil rather than on its edge.
  for (double t = t0; t <= t1; t += h / 3.0) {
    const glm::dvec3 d = s.sample(t + h).position_m - 2.0 * s.sample(t).position_m + s.sample(t - h).position_m;
    worst = std::max(worst, glm::length(d) / (h * h));
  }
  return worst;
}

// A curvy three-segment path through points at uneven spacing (the hard case for speed).
CameraPath curvy(SegmentType middle) {
  CameraPath p;
  p.keyframes = {key(0, {0, 1, 0}, {0, 1, -5}), key(2, {4, 1, 1}, {0, 1, -5}), key(5, {5, 2, 8}, {0, 1, -5}),
                 key(6, {-3, 1, 9}, {0, 1, -5})};
  p.segments = {seg(SegmentType::spline), seg(middle), seg(SegmentType::spline)};
  return p;
}

}  // namespace

TEST_CASE("pavilion default path is C1 in position", "[null][scene]") {
  const CameraPathSampler s(pavilion_camera_path());
  REQUIRE(non_c1_keyframes(s.path()).empty());
  // h = 1 ms: a velocity jump of 0.05 m/s (far below anything visible) would read 50 m/s^2;
  // a walking or orbiting camera accelerates by well under 10 m/s^2.
  CHECK(max_second_difference(s, 1e-3) < 10.0);
}

TEST_CASE("un-eased spline runs are C1 at keyframes, and the check detects a jump", "[null][scene]") {
  CameraPath p = curvy(SegmentType::spline);
  REQUIRE(non_c1_keyframes(p).empty());
  CHECK(max_second_difference(CameraPathSampler(p), 1e-3) < 40.0);  // tight curve at 5 m/s: ~30 m/s^2 peak

  // Negative control: a walk that does not ease out runs into a hold: the velocity drops from
  // ~3 m/s to 0 at keyframe 1, which the rule and the numbers both report.
  CameraPath bad;
  bad.keyframes = {key(0, {0, 1.7, 0}, {0, 1.7, -9}), key(2, {0, 1.7, -6}, {0, 1.7, -9}),
                   key(3, {0, 1.7, -6}, {3, 1.7, -9})};
  bad.segments = {seg(SegmentType::walk), seg(SegmentType::hold)};
  CHECK(non_c1_keyframes(bad) == std::vector<std::size_t>{1});
  CHECK(max_second_difference(CameraPathSampler(bad), 1e-3) > 1000.0);
}

TEST_CASE("constant-speed segments hold their speed within 1%", "[null][scene]") {
  for (SegmentType type : {SegmentType::constant_speed, SegmentType::fly}) {
    const CameraPathSampler s(curvy(type));
    // Reference length from the sampled positions alone: a 200 000-chord polyline converges to
    // the arc length whatever the parameterisation (error ~ L * (kappa * ds)^2, far below 1e-6).
    const double t0 = 2.0, t1 = 5.0;
    const int n = 200000;
    double length = 0.0;
    glm::dvec3 prev = s.sample(t0).position_m;
    for (int i = 1; i <= n; ++i) {
      const glm::dvec3 p = s.sample(t0 + (t1 - t0) * i / n).position_m;
      length += glm::length(p - prev);
      prev = p;
    }
    const double expected = length / (t1 - t0);
    for (int i = 1; i < 200; ++i) {
      const double t = t0 + (t1 - t0) * i / 200.0, h = 1e-5;
      const double speed = glm::length(s.sample(t + h).position_m - s.sample(t - h).position_m) / (2 * h);
      CHECK(speed == Approx(expected).epsilon(0.01));
    }
  }
  // Negative control: the same curve as a plain spline varies its speed by far more than 1%.
  const CameraPathSampler plain(curvy(SegmentType::spline));
  double lo = 1e9, hi = 0.0;
  for (int i = 1; i < 200; ++i) {
    const double t = 2.0 + 3.0 * i / 200.0, h = 1e-5;
    const double v = glm::length(plain.sample(t + h).position_m - plain.sample(t - h).position_m) / (2 * h);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  CHECK(hi / lo > 1.1);
}

TEST_CASE("walk: straight at eye height with a bob of the given amplitude, zero at keyframes", "[null][scene]") {
  CameraPath p;
  p.keyframes = {key(0, {0, 1.7, 0}, {0, 1.7, -10}), key(5, {0, 1.7, -7}, {0, 1.7, -10})};
  p.segments = {seg(SegmentType::walk)};
  p.segments[0].bob_amplitude_m = 0.04;
  const CameraPathSampler s(p);
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i <= 1000; ++i) {
    const CameraSample c = s.sample(5.0 * i / 1000);
    CHECK(c.position_m.x == 0.0);
    lo = std::min(lo, c.position_m.y);
    hi = std::max(hi, c.position_m.y);
    // Facing forward: the view direction is the walking direction (-Z).
    const glm::dvec3 fwd = c.orientation * glm::dvec3(0, 0, -1);
    CHECK(fwd.z == Approx(-1.0).margin(1e-9));
  }
  CHECK(lo == Approx(1.7).margin(1e-9));
  CHECK(hi == Approx(1.74).margin(1e-4));  // sampled peaks of a 10-step bob come within 1e-4 of its top
  CHECK(s.sample(5.0).position_m.y == Approx(1.7).margin(1e-12));
}

TEST_CASE("orbit keeps the centre in view and its radius interpolated", "[null][scene]") {
  CameraPath p;
  p.keyframes = {key(0, {10, 2, 0}, {0, 2, 0}), key(4, {0, 2, -10}, {0, 2, 0})};
  p.segments = {seg(SegmentType::orbit)};
  p.segments[0].center_m = {0, 2, 0};
  const CameraPathSampler s(p);
  for (int i = 0; i <= 100; ++i) {
    const CameraSample c = s.sample(0.04 * i);
    const glm::dvec3 to_centre = glm::normalize(glm::dvec3(0, 2, 0) - c.position_m);
    CHECK(glm::dot(c.orientation * glm::dvec3(0, 0, -1), to_centre) == Approx(1.0).margin(1e-9));
    CHECK(glm::length(c.position_m - glm::dvec3(0, 2, 0)) == Approx(10.0).margin(1e-9));
  }
  // Counter-clockwise seen from above goes from +X to -Z by the short way: halfway is on the diagonal.
  const glm::dvec3 mid = s.sample(2.0).position_m;
  CHECK(mid.x == Approx(10.0 / std::sqrt(2.0)).margin(1e-9));
  CHECK(mid.z == Approx(-10.0 / std::sqrt(2.0)).margin(1e-9));
}

TEST_CASE("hold keeps position and turns between the keyframe views", "[null][scene]") {
  CameraPath p;
  p.keyframes = {key(0, {1, 1.7, 1}, {1, 1.7, -5}), key(2, {1, 1.7, 1}, {7, 1.7, 1})};
  p.segments = {seg(SegmentType::hold, Ease::in_out)};
  const CameraPathSampler s(p);
  for (int i = 0; i <= 20; ++i) CHECK(s.sample(0.1 * i).position_m == glm::dvec3(1, 1.7, 1));
  const glm::dvec3 end_fwd = s.sample(2.0).orientation * glm::dvec3(0, 0, -1);
  CHECK(end_fwd.x == Approx(1.0).margin(1e-9));
}

TEST_CASE("look_at_rotation maps -Z onto the view direction and keeps the horizon level", "[null][scene]") {
  for (const glm::dvec3 target : {glm::dvec3(3, 1, -2), glm::dvec3(-1, -4, 2), glm::dvec3(0, 5, 0.001)}) {
    const glm::dvec3 eye(0.5, 1.0, 0.25);
    const glm::dquat q = look_at_rotation(eye, target);
    const glm::dvec3 fwd = q * glm::dvec3(0, 0, -1);
    CHECK(glm::length(fwd - glm::normalize(target - eye)) < 1e-12);
    if (std::abs(glm::normalize(target - eye).y) < 0.99) CHECK(std::abs((q * glm::dvec3(1, 0, 0)).y) < 1e-12);
  }
}

TEST_CASE("fixed-step sampling and the player are deterministic", "[null][scene]") {
  const CameraPathSampler s(pavilion_camera_path());
  const auto a = s.sample_fixed_steps(1.0 / 30.0), b = s.sample_fixed_steps(1.0 / 30.0);
  REQUIRE(a.size() == b.size());
  CHECK(a.size() == 36 * 30 + 1);  // 36 s path, both ends included
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i].position_m == b[i].position_m);

  CameraPathPlayer player(s, 1.0 / 30.0, /*loop=*/false);
  for (int i = 0; i < 300; ++i) player.step();
  CHECK(player.time_s() == 300.0 / 30.0);
  Transform t;
  Camera c;
  player.apply(t, c);
  CHECK(glm::dvec3(t.translation_m) == glm::dvec3(glm::vec3(a[300].position_m)));
  CHECK(c.vertical_fov_rad == static_cast<float>(a[300].vertical_fov_rad));
}

// CameraPathSampler: Hermite curves with centripetal Catmull-Rom tangents, arc-length
// re-parameterisation, orbits, walks with head bob, and eased timing.
#include "brume/scene/camera_path_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace brume::scene {
namespace {

constexpr std::size_t kArcIntervals = 64;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

double ease(Ease e, double u) {
  switch (e) {
    case Ease::none: return u;
    case Ease::in: return u * u;
    case Ease::out: return 1.0 - (1.0 - u) * (1.0 - u);
    case Ease::in_out: return u * u * (3.0 - 2.0 * u);
  }
  return u;
}

// Rotation and fov always blend with smoothstep: zero angular rate at every keyframe, so rotation
// is C1 wherever two slerped segments meet.
double smoothstep(double u) { return u * u * (3.0 - 2.0 * u); }

// 5-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 9; |P'| of a cubic is smooth,
// so 64 intervals give lengths far below the 1% speed tolerance the tests hold.
constexpr double kGaussX[5] = {0.0469100770306680, 0.2307653449471585, 0.5, 0.7692346550528415, 0.9530899229693320};
constexpr double kGaussW[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444, 0.2393143352496832,
                               0.1184634425280945};

struct Cylindrical {
  double radius, angle, height;
};
Cylindrical to_cylindrical(glm::dvec3 p, glm::dvec3 c) {
  const double dx = p.x - c.x, dz = p.z - c.z;
  // Angle grows counter-clockwise seen from +Y: from +X towards -Z.
  return {std::sqrt(dx * dx + dz * dz), std::atan2(-dz, dx), p.y};
}

double orbit_sweep(const CameraSegment& s, double a0, double a1) {
  double d = a1 - a0;
  if (s.clockwise) {
    while (d >= 0.0) d -= kTwoPi;
    if (d <= -kTwoPi) d += kTwoPi;
    return d - kTwoPi * s.turns;
  }
  while (d <= 0.0) d += kTwoPi;
  if (d > kTwoPi) d -= kTwoPi;
  return d + kTwoPi * s.turns;
}

glm::dquat keyframe_rotation(const CameraKeyframe& k) {
  return k.has_look_at ? look_at_rotation(k.position_m, k.look_at_m) : glm::normalize(k.orientation);
}

}  // namespace

CameraPathSampler::CameraPathSampler(CameraPath path) : path_(std::move(path)) {
  BRUME_ASSERT(validate(path_).ok(), "CameraPathSampler needs a validated path");
  const auto& k = path_.keyframes;
  const std::size_t n = k.size();
  for (auto& kf : path_.keyframes) kf.orientation = keyframe_rotation(kf);
  tangents_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || i + 1 == n) {
      const std::size_t a = i == 0 ? 0 : n - 2;
      tangents_[i] = (k[a + 1].position_m - k[a].position_m) / (k[a + 1].time_s - k[a].time_s);
      continue;
    }
    const glm::dvec3 p0 = k[i - 1].position_m, p1 = k[i].position_m, p2 = k[i + 1].position_m;
    // Centripetal knots: spacing sqrt(chord length) (alpha = 1/2), which avoids cusps and loops.
    const double d01 = std::sqrt(glm::length(p1 - p0)), d12 = std::sqrt(glm::length(p2 - p1));
    const double t0 = k[i - 1].time_s, t2 = k[i + 1].time_s;
    if (d01 < 1e-9 && d12 < 1e-9) {
      tangents_[i] = glm::dvec3(0.0);
    } else if (d01 < 1e-9) {
      tangents_[i] = (p2 - p1) / (t2 - k[i].time_s);
    } else if (d12 < 1e-9) {
      tangents_[i] = (p1 - p0) / (k[i].time_s - t0);
    } else {
      // Barry-Goldman derivative at p1 per unit knot, then knots -> seconds by the mean knot rate.
      const glm::dvec3 m = (p1 - p0) / d01 - (p2 - p0) / (d01 + d12) + (p2 - p1) / d12;
      tangents_[i] = m * ((d01 + d12) / (t2 - t0));
    }
  }
  arc_.resize(path_.segments.size());
  for (std::size_t s = 0; s < path_.segments.size(); ++s) {
    auto& c = arc_[s].cumulative_m;
    c.resize(kArcIntervals + 1, 0.0);
    for (std::size_t j = 0; j < kArcIntervals; ++j) {
      const double u0 = static_cast<double>(j) / kArcIntervals, u1 = static_cast<double>(j + 1) / kArcIntervals;
      c[j + 1] = c[j] + arc_length(s, u0, u1);
    }
  }
}

glm::dvec3 CameraPathSampler::curve(std::size_t seg, double u) const {
  const CameraSegment& s = path_.segments[seg];
  const CameraKeyframe& a = path_.keyframes[seg];
  const CameraKeyframe& b = path_.keyframes[seg + 1];
  switch (s.type) {
    case SegmentType::hold: return a.position_m;
    case SegmentType::walk: return a.position_m + (b.position_m - a.position_m) * u;
    case SegmentType::orbit: {
      const Cylindrical ca = to_cylindrical(a.position_m, s.center_m), cb = to_cylindrical(b.position_m, s.center_m);
      const double r = ca.radius + (cb.radius - ca.radius) * u;
      const double ang = ca.angle + orbit_sweep(s, ca.angle, cb.angle) * u;
      const double y = ca.height + (cb.height - ca.height) * u;
      return {s.center_m.x + r * std::cos(ang), y, s.center_m.z - r * std::sin(ang)};
    }
    case SegmentType::spline:
    case SegmentType::constant_speed:
    case SegmentType::fly: {
      const double dt = b.time_s - a.time_s;
      const glm::dvec3 m0 = tangents_[seg] * dt, m1 = tangents_[seg + 1] * dt;
      const double u2 = u * u, u3 = u2 * u;
      return (2 * u3 - 3 * u2 + 1) * a.position_m + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * b.position_m +
             (u3 - u2) * m1;
    }
  }
  return a.position_m;
}

glm::dvec3 CameraPathSampler::curve_derivative(std::size_t seg, double u) const {
  const CameraSegment& s = path_.segments[seg];
  const CameraKeyframe& a = path_.keyframes[seg];
  const CameraKeyframe& b = path_.keyframes[seg + 1];
  switch (s.type) {
    case SegmentType::hold: return glm::dvec3(0.0);
    case SegmentType::walk: return b.position_m - a.position_m;
    case SegmentType::orbit: {
      const Cylindrical ca = to_cylindrical(a.position_m, s.center_m), cb = to_cylindrical(b.position_m, s.center_m);
      const double dr = cb.radius - ca.radius, da = orbit_sweep(s, ca.angle, cb.angle);
      const double r = ca.radius + dr * u, ang = ca.angle + da * u;
      return {dr * std::cos(ang) - r * std::sin(ang) * da, cb.height - ca.height,
              -dr * std::sin(ang) - r * std::cos(ang) * da};
    }
    case SegmentType::spline:
    case SegmentType::constant_speed:
    case SegmentType::fly: {
      const double dt = b.time_s - a.time_s;
      const glm::dvec3 m0 = tangents_[seg] * dt, m1 = tangents_[seg + 1] * dt;
      const double u2 = u * u;
      return (6 * u2 - 6 * u) * a.position_m + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * b.position_m +
             (3 * u2 - 2 * u) * m1;
    }
  }
  return glm::dvec3(0.0);
}

double CameraPathSampler::arc_length(std::size_t seg, double u0, double u1) const {
  double sum = 0.0;
  for (int i = 0; i < 5; ++i) sum += kGaussW[i] * glm::length(curve_derivative(seg, u0 + (u1 - u0) * kGaussX[i]));
  return sum * (u1 - u0);
}

double CameraPathSampler::segment_length_m(std::size_t i) const { return arc_[i].cumulative_m.back(); }

double CameraPathSampler::u_at_arc_length(std::size_t seg, double s_m) const {
  const auto& c = arc_[seg].cumulative_m;
  if (s_m <= 0.0) return 0.0;
  if (s_m >= c.back()) return 1.0;
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(c.begin(), c.end(), s_m) - c.begin()) - 1;
  double lo = static_cast<double>(j) / kArcIntervals, hi = static_cast<double>(j + 1) / kArcIntervals;
  const double base_u = lo, base_s = c[j];
  double u = lo + (hi - lo) * (s_m - c[j]) / std::max(c[j + 1] - c[j], 1e-300);
  // Newton on L(u) = s inside the bracket [lo, hi], bisecting when a step leaves it; stops once
  // the residual is below 1e-12 m (far below what a finite difference of positions can see).
  for (int it = 0; it < 60; ++it) {
    const double f = base_s + arc_length(seg, base_u, u) - s_m;
    if (std::abs(f) < 1e-12) break;
    if (f > 0.0) hi = u; else lo = u;
    const double d = glm::length(curve_derivative(seg, u));
    double next = d > 1e-12 ? u - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (next == u) break;
    u = next;
  }
  return u;
}

CameraSample CameraPathSampler::sample(double time_s) const {
  const auto& k = path_.keyframes;
  const double t = std::clamp(time_s, k.front().time_s, k.back().time_s);
  // Last segment whose start time <= t.
  std::size_t seg = static_cast<std::size_t>(
      std::upper_bound(k.begin(), k.end(), t, [](double v, const CameraKeyframe& kf) { return v < kf.time_s; }) -
      k.begin());
  seg = std::min(seg == 0 ? 0 : seg - 1, path_.segments.size() - 1);
  const CameraKeyframe& a = k[seg];
  const CameraKeyframe& b = k[seg + 1];
  const CameraSegment& s = path_.segments[seg];
  const double local = std::clamp((t - a.time_s) / (b.time_s - a.time_s), 0.0, 1.0);
  const double e = ease(s.ease, local);
  const double r = smoothstep(local);

  CameraSample out;
  out.time_s = time_s;
  out.vertical_fov_rad = glm::radians(a.fov_deg + (b.fov_deg - a.fov_deg) * r);
  const glm::dquat slerped = glm::slerp(a.orientation, b.orientation, r);
  switch (s.type) {
    case SegmentType::hold:
    case SegmentType::spline:
      out.position_m = curve(seg, e);
      out.orientation = slerped;
      break;
    case SegmentType::constant_speed:
      out.position_m = curve(seg, u_at_arc_length(seg, e * segment_length_m(seg)));
      out.orientation = slerped;
      break;
    case SegmentType::fly: {
      const double u = u_at_arc_length(seg, e * segment_length_m(seg));
      out.position_m = curve(seg, u);
      const glm::dvec3 d = curve_derivative(seg, u);
      out.orientation = glm::length(d) > 1e-9 ? look_at_rotation(out.position_m, out.position_m + d) : slerped;
      break;
    }
    case SegmentType::orbit:
      out.position_m = curve(seg, e);
      out.orientation = look_at_rotation(out.position_m, s.center_m);
      break;
    case SegmentType::walk: {
      const double length = segment_length_m(seg);
      // A whole number of steps, so the bob returns to 0 at both keyframes.
      const double steps = std::max(1.0, std::round(length / s.step_length_m));
      const double bob = s.bob_amplitude_m * 0.5 * (1.0 - std::cos(kTwoPi * steps * e));
      out.position_m = curve(seg, e) + glm::dvec3(0.0, bob, 0.0);
      const glm::dvec3 dir(b.position_m.x - a.position_m.x, 0.0, b.position_m.z - a.position_m.z);
      if (s.face_forward && glm::length(dir) > 1e-9) {
        out.orientation = look_at_rotation(out.position_m, out.position_m + dir);
      } else {
        out.orientation = slerped;
      }
      break;
    }
  }
  return out;
}

std::vector<CameraSample> CameraPathSampler::sample_fixed_steps(double step_s) const {
  BRUME_ASSERT(step_s > 0.0, "step must be positive");
  const double t0 = path_.start_time_s();
  const double duration = path_.end_time_s() - t0;
  const auto count = static_cast<std::size_t>(std::floor(duration / step_s + 1e-9)) + 1;
  std::vector<CameraSample> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(sample(t0 + static_cast<double>(i) * step_s));
  return out;
}

}  // namespace brume::scene

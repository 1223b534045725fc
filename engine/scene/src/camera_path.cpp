// CameraPath validation, look-at rotations and the continuity rule of engine/scene/README.md.
#include "brume/scene/camera_path.hpp"

#include <cmath>
#include <glm/geometric.hpp>

#include "brume/scene/scene_error.hpp"

namespace brume::scene {
namespace {

constexpr int kInvalid = code(SceneErrc::camera_path_invalid);

bool finite3(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// d(ease)/du at u = 1 and u = 0: the factor on the curve's own velocity at a segment's ends.
double end_rate(const CameraSegment& s) {
  if (s.type == SegmentType::hold) return 0.0;
  return s.ease == Ease::none ? 1.0 : s.ease == Ease::in ? 2.0 : 0.0;
}
double start_rate(const CameraSegment& s) {
  if (s.type == SegmentType::hold) return 0.0;
  return s.ease == Ease::none ? 1.0 : s.ease == Ease::out ? 2.0 : 0.0;
}

}  // namespace

const char* to_string(SegmentType t) {
  switch (t) {
    case SegmentType::spline: return "spline";
    case SegmentType::constant_speed: return "constant_speed";
    case SegmentType::orbit: return "orbit";
    case SegmentType::walk: return "walk";
    case SegmentType::fly: return "fly";
    case SegmentType::hold: return "hold";
  }
  return "?";
}

const char* to_string(Ease e) {
  switch (e) {
    case Ease::none: return "none";
    case Ease::in: return "in";
    case Ease::out: return "out";
    case Ease::in_out: return "in_out";
  }
  return "?";
}

glm::dquat look_at_rotation(glm::dvec3 eye, glm::dvec3 target) {
  const glm::dvec3 forward = glm::normalize(target - eye);
  // Looking (almost) straight up or down, +Y cannot be the up hint: the basis would degenerate.
  const glm::dvec3 up = std::abs(forward.y) > 0.999 ? glm::dvec3(0.0, 0.0, forward.y > 0.0 ? 1.0 : -1.0)
                                                    : glm::dvec3(0.0, 1.0, 0.0);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, up));
  const glm::dvec3 true_up = glm::cross(right, forward);
  // Columns: camera +X = right, +Y = up, +Z = -forward (the camera looks down its -Z).
  const glm::dmat3 basis(right, true_up, -forward);
  return glm::normalize(glm::quat_cast(basis));
}

Status validate(const CameraPath& p) {
  if (p.keyframes.size() < 2) {
    return make_error(kInvalid, "keyframes: {} entries, a path needs at least 2", p.keyframes.size());
  }
  if (p.segments.size() != p.keyframes.size() - 1) {
    return make_error(kInvalid, "segments: {} entries for {} keyframes (need {})", p.segments.size(),
                      p.keyframes.size(), p.keyframes.size() - 1);
  }
  for (std::size_t i = 0; i < p.keyframes.size(); ++i) {
    const CameraKeyframe& k = p.keyframes[i];
    if (!std::isfinite(k.time_s)) return make_error(kInvalid, "keyframes[{}].time = {}: must be finite", i, k.time_s);
    if (i > 0 && !(k.time_s > p.keyframes[i - 1].time_s)) {
      return make_error(kInvalid, "keyframes[{}].time = {}: must be greater than keyframes[{}].time = {}", i, k.time_s,
                        i - 1, p.keyframes[i - 1].time_s);
    }
    if (!finite3(k.position_m)) {
      return make_error(kInvalid, "keyframes[{}].position = ({}, {}, {}): must be finite", i, k.position_m.x,
                        k.position_m.y, k.position_m.z);
    }
    if (k.has_look_at) {
      if (!finite3(k.look_at_m) || glm::length(k.look_at_m - k.position_m) < 1e-9) {
        return make_error(kInvalid, "keyframes[{}].look_at = ({}, {}, {}): must be finite and differ from position", i,
                          k.look_at_m.x, k.look_at_m.y, k.look_at_m.z);
      }
    } else {
      const double len = glm::length(k.orientation);
      if (!std::isfinite(len) || std::abs(len - 1.0) > 1e-3) {
        return make_error(kInvalid, "keyframes[{}].orientation: length {} is not a unit quaternion", i, len);
      }
    }
    if (!(k.fov_deg > 0.0 && k.fov_deg < 180.0)) {
      return make_error(kInvalid, "keyframes[{}].fov = {}: must lie in (0, 180) degrees", i, k.fov_deg);
    }
  }
  for (std::size_t i = 0; i < p.segments.size(); ++i) {
    const CameraSegment& s = p.segments[i];
    const CameraKeyframe& a = p.keyframes[i];
    const CameraKeyframe& b = p.keyframes[i + 1];
    switch (s.type) {
      case SegmentType::hold:
        if (glm::length(b.position_m - a.position_m) > 1e-6) {
          return make_error(kInvalid, "segments[{}] (hold): keyframes[{}].position differs from keyframes[{}].position",
                            i, i, i + 1);
        }
        break;
      case SegmentType::orbit: {
        if (!finite3(s.center_m)) return make_error(kInvalid, "segments[{}].center: must be finite", i);
        const glm::dvec2 ra(a.position_m.x - s.center_m.x, a.position_m.z - s.center_m.z);
        const glm::dvec2 rb(b.position_m.x - s.center_m.x, b.position_m.z - s.center_m.z);
        if (glm::length(ra) < 1e-6 || glm::length(rb) < 1e-6) {
          return make_error(kInvalid, "segments[{}].center: keyframes[{}] or [{}] lies on the orbit's vertical axis", i,
                            i, i + 1);
        }
        if (s.turns < 0) return make_error(kInvalid, "segments[{}].turns = {}: must be >= 0", i, s.turns);
        break;
      }
      case SegmentType::walk:
        if (!(s.step_length_m > 0.0) || !std::isfinite(s.step_length_m)) {
          return make_error(kInvalid, "segments[{}].step_length = {}: must be finite and > 0", i, s.step_length_m);
        }
        if (!std::isfinite(s.bob_amplitude_m) || s.bob_amplitude_m < 0.0) {
          return make_error(kInvalid, "segments[{}].bob_amplitude = {}: must be finite and >= 0", i, s.bob_amplitude_m);
        }
        break;
      case SegmentType::fly:
      case SegmentType::constant_speed:
        if (glm::length(b.position_m - a.position_m) < 1e-6) {
          return make_error(kInvalid, "segments[{}] ({}): keyframes[{}] and [{}] share a position; use hold", i,
                            to_string(s.type), i, i + 1);
        }
        break;
      case SegmentType::spline: break;
    }
  }
  return {};
}

std::vector<std::size_t> non_c1_keyframes(const CameraPath& p) {
  std::vector<std::size_t> out;
  for (std::size_t k = 1; k + 1 < p.keyframes.size() && k < p.segments.size(); ++k) {
    const CameraSegment& left = p.segments[k - 1];
    const CameraSegment& right = p.segments[k];
    const bool both_rest = end_rate(left) == 0.0 && start_rate(right) == 0.0;
    // Two splines share the keyframe's Hermite tangent (camera_path_sampler.cpp): their velocities
    // there are that tangent times the ease rates, equal when the rates are.
    const bool shared_tangent = left.type == SegmentType::spline && right.type == SegmentType::spline &&
                                end_rate(left) == start_rate(right);
    if (!both_rest && !shared_tangent) out.push_back(k);
  }
  return out;
}

}  // namespace brume::scene

// Camera path files, format v1: strict parsing (unknown keys are errors, so typos surface) and writing.
#include "brume/scene/camera_path_json.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "brume/scene/scene_error.hpp"

namespace brume::scene {
namespace {

using nlohmann::json;
constexpr int kInvalid = code(SceneErrc::camera_path_invalid);
constexpr const char* kFormatName = "brume_camera_path";

Result<double> get_number(const json& obj, const std::string& where, const char* key, std::optional<double> fallback) {
  const auto it = obj.find(key);
  if (it == obj.end()) {
    if (fallback) return *fallback;
    return make_error(kInvalid, "{}.{}: missing", where, key);
  }
  if (!it->is_number()) return make_error(kInvalid, "{}.{}: expected a number, got {}", where, key, it->dump());
  return it->get<double>();
}

Result<glm::dvec3> get_vec3(const json& obj, const std::string& where, const char* key) {
  const auto it = obj.find(key);
  if (it == obj.end()) return make_error(kInvalid, "{}.{}: missing", where, key);
  if (!it->is_array() || it->size() != 3 || !(*it)[0].is_number() || !(*it)[1].is_number() || !(*it)[2].is_number()) {
    return make_error(kInvalid, "{}.{}: expected an array of 3 numbers, got {}", where, key, it->dump());
  }
  return glm::dvec3((*it)[0].get<double>(), (*it)[1].get<double>(), (*it)[2].get<double>());
}

Status check_keys(const json& obj, const std::string& where, std::initializer_list<const char*> allowed) {
  for (const auto& [key, value] : obj.items()) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || key == a;
    if (!ok) return make_error(kInvalid, "{}.{}: unknown key", where, key);
  }
  return {};
}

Result<CameraKeyframe> parse_keyframe(const json& j, const std::string& where) {
  if (!j.is_object()) return make_error(kInvalid, "{}: expected an object", where);
  BRUME_TRY(check_keys(j, where, {"time", "position", "look_at", "orientation", "fov"}));
  CameraKeyframe k;
  auto time = get_number(j, where, "time", std::nullopt);
  if (!time) return time.error();
  k.time_s = *time;
  auto pos = get_vec3(j, where, "position");
  if (!pos) return pos.error();
  k.position_m = *pos;
  const bool has_look = j.contains("look_at"), has_rot = j.contains("orientation");
  if (has_look == has_rot) {
    return make_error(kInvalid, "{}: needs exactly one of 'look_at' and 'orientation'", where);
  }
  if (has_look) {
    auto target = get_vec3(j, where, "look_at");
    if (!target) return target.error();
    k.has_look_at = true;
    k.look_at_m = *target;
  } else {
    const json& q = j["orientation"];
    if (!q.is_array() || q.size() != 4 || !q[0].is_number() || !q[1].is_number() || !q[2].is_number() ||
        !q[3].is_number()) {
      return make_error(kInvalid, "{}.orientation: expected [x, y, z, w], got {}", where, q.dump());
    }
    k.orientation = glm::dquat(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>());
  }
  auto fov = get_number(j, where, "fov", 60.0);
  if (!fov) return fov.error();
  k.fov_deg = *fov;
  return k;
}

Result<CameraSegment> parse_segment(const json& j, const std::string& where) {
  if (!j.is_object()) return make_error(kInvalid, "{}: expected an object", where);
  CameraSegment s;
  const auto type = j.find("type");
  if (type == j.end() || !type->is_string()) return make_error(kInvalid, "{}.type: missing or not a string", where);
  const std::string t = type->get<std::string>();
  bool found = false;
  for (SegmentType c : {SegmentType::spline, SegmentType::constant_speed, SegmentType::orbit, SegmentType::walk,
                        SegmentType::fly, SegmentType::hold}) {
    if (t == to_string(c)) {
      s.type = c;
      found = true;
    }
  }
  if (!found) {
    return make_error(kInvalid, "{}.type: unknown segment type '{}' (spline|constant_speed|orbit|walk|fly|hold)",
                      where, t);
  }
  if (const auto e = j.find("ease"); e != j.end()) {
    const std::string v = e->is_string() ? e->get<std::string>() : e->dump();
    found = false;
    for (Ease c : {Ease::none, Ease::in, Ease::out, Ease::in_out}) {
      if (v == to_string(c)) {
        s.ease = c;
        found = true;
      }
    }
    if (!found) return make_error(kInvalid, "{}.ease: unknown ease '{}' (none|in|out|in_out)", where, v);
  }
  switch (s.type) {
    case SegmentType::orbit: {
      BRUME_TRY(check_keys(j, where, {"type", "ease", "center", "direction", "turns"}));
      auto c = get_vec3(j, where, "center");
      if (!c) return c.error();
      s.center_m = *c;
      if (const auto d = j.find("direction"); d != j.end()) {
        if (*d == "ccw") s.clockwise = false;
        else if (*d == "cw") s.clockwise = true;
        else return make_error(kInvalid, "{}.direction: expected \"ccw\" or \"cw\", got {}", where, d->dump());
      }
      if (const auto n = j.find("turns"); n != j.end()) {
        if (!n->is_number_integer()) return make_error(kInvalid, "{}.turns: expected an integer, got {}", where, n->dump());
        s.turns = n->get<int>();
      }
      break;
    }
    case SegmentType::walk: {
      BRUME_TRY(check_keys(j, where, {"type", "ease", "step_length", "bob_amplitude", "facing"}));
      auto step = get_number(j, where, "step_length", 0.7);
      if (!step) return step.error();
      s.step_length_m = *step;
      auto bob = get_number(j, where, "bob_amplitude", 0.03);
      if (!bob) return bob.error();
      s.bob_amplitude_m = *bob;
      if (const auto f = j.find("facing"); f != j.end()) {
        if (*f == "forward") s.face_forward = true;
        else if (*f == "keyframes") s.face_forward = false;
        else return make_error(kInvalid, "{}.facing: expected \"forward\" or \"keyframes\", got {}", where, f->dump());
      }
      break;
    }
    default: BRUME_TRY(check_keys(j, where, {"type", "ease"})); break;
  }
  return s;
}

json vec_json(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

}  // namespace

Result<CameraPath> parse_camera_path(std::string_view json_text, std::string_view source) {
  const json root = json::parse(json_text.begin(), json_text.end(), nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) {
    return make_error(code(SceneErrc::camera_path_syntax), "{}: not valid JSON", source);
  }
  auto parse = [&]() -> Result<CameraPath> {
    if (!root.is_object()) return make_error(kInvalid, "root: expected an object");
    BRUME_TRY(check_keys(root, "root", {"format", "version", "keyframes", "segments"}));
    const auto format = root.find("format");
    if (format == root.end() || !format->is_string() || format->get<std::string>() != kFormatName) {
      return make_error(kInvalid, "format: expected \"{}\"", kFormatName);
    }
    const auto version = root.find("version");
    if (version == root.end() || !version->is_number_integer()) {
      return make_error(kInvalid, "version: missing or not an integer");
    }
    if (version->get<int>() != kCameraPathVersion) {
      return make_error(kInvalid, "version = {}: unsupported (this build reads version {})", version->get<int>(),
                        kCameraPathVersion);
    }
    const auto kf = root.find("keyframes");
    if (kf == root.end() || !kf->is_array()) return make_error(kInvalid, "keyframes: missing or not an array");
    const auto sg = root.find("segments");
    if (sg == root.end() || !sg->is_array()) return make_error(kInvalid, "segments: missing or not an array");
    CameraPath p;
    for (std::size_t i = 0; i < kf->size(); ++i) {
      auto k = parse_keyframe((*kf)[i], fmt::format("keyframes[{}]", i));
      if (!k) return k.error();
      p.keyframes.push_back(*k);
    }
    for (std::size_t i = 0; i < sg->size(); ++i) {
      auto s = parse_segment((*sg)[i], fmt::format("segments[{}]", i));
      if (!s) return s.error();
      p.segments.push_back(*s);
    }
    BRUME_TRY(validate(p));
    return p;
  };
  Result<CameraPath> result = make_error(kInvalid, "not parsed");
  try {
    result = parse();
  } catch (const json::exception& e) {
    // Fields are type-checked before use; this only catches a missed check.
    result = make_error(kInvalid, "unexpected JSON structure: {}", e.what());
  }
  if (!result) return result.error().with_context(source);
  return result;
}

Result<CameraPath> load_camera_path(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return make_error(code(SceneErrc::io), "{}: cannot open", file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return parse_camera_path(text.str(), file.string());
}

std::string camera_path_to_json(const CameraPath& p) {
  json root;
  root["format"] = kFormatName;
  root["version"] = kCameraPathVersion;
  json kfs = json::array();
  for (const CameraKeyframe& k : p.keyframes) {
    json j;
    j["time"] = k.time_s;
    j["position"] = vec_json(k.position_m);
    if (k.has_look_at) j["look_at"] = vec_json(k.look_at_m);
    else j["orientation"] = json::array({k.orientation.x, k.orientation.y, k.orientation.z, k.orientation.w});
    j["fov"] = k.fov_deg;
    kfs.push_back(j);
  }
  json segs = json::array();
  for (const CameraSegment& s : p.segments) {
    json j;
    j["type"] = to_string(s.type);
    j["ease"] = to_string(s.ease);
    if (s.type == SegmentType::orbit) {
      j["center"] = vec_json(s.center_m);
      j["direction"] = s.clockwise ? "cw" : "ccw";
      j["turns"] = s.turns;
    } else if (s.type == SegmentType::walk) {
      j["step_length"] = s.step_length_m;
      j["bob_amplitude"] = s.bob_amplitude_m;
      j["facing"] = s.face_forward ? "forward" : "keyframes";
    }
    segs.push_back(j);
  }
  root["keyframes"] = kfs;
  root["segments"] = segs;
  return root.dump(2);
}

Status save_camera_path(const CameraPath& p, const std::filesystem::path& file) {
  const std::string text = camera_path_to_json(p);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out || !out.write(text.data(), static_cast<std::streamsize>(text.size()))) {
    return make_error(code(SceneErrc::io), "{}: cannot write", file.string());
  }
  return {};
}

}  // namespace brume::scene

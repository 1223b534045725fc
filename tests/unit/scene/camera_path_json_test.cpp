// Camera path files: a written path reads back identical; every malformed input is rejected with
// an error that names the key and index.
#include <catch2/catch.hpp>
#include <filesystem>

#include "brume/scene/camera_path_json.hpp"
#include "brume/scene/pavilion.hpp"
#include "brume/scene/scene_error.hpp"

using namespace brume::scene;
using Catch::Matchers::Contains;

TEST_CASE("camera path JSON round trip is exact", "[null][scene]") {
  CameraPath p = pavilion_camera_path();
  p.keyframes[1].has_look_at = false;
  p.keyframes[1].orientation = glm::normalize(glm::dquat(0.9, 0.1, 0.3, -0.2));
  CameraSegment walk;
  walk.type = SegmentType::walk;
  walk.face_forward = false;
  walk.step_length_m = 0.65;
  p.segments[0] = walk;
  const auto back = parse_camera_path(camera_path_to_json(p), "memory");
  REQUIRE(back.ok());
  REQUIRE(back->keyframes.size() == p.keyframes.size());
  for (std::size_t i = 0; i < p.keyframes.size(); ++i) {
    const auto& a = p.keyframes[i];
    const auto& b = back->keyframes[i];
    CHECK(a.time_s == b.time_s);
    CHECK(a.position_m == b.position_m);
    CHECK(a.has_look_at == b.has_look_at);
    if (a.has_look_at) CHECK(a.look_at_m == b.look_at_m);
    else CHECK(a.orientation == b.orientation);
    CHECK(a.fov_deg == b.fov_deg);
  }
  for (std::size_t i = 0; i < p.segments.size(); ++i) {
    CHECK(p.segments[i].type == back->segments[i].type);
    CHECK(p.segments[i].ease == back->segments[i].ease);
    CHECK(p.segments[i].center_m == back->segments[i].center_m);
    CHECK(p.segments[i].step_length_m == back->segments[i].step_length_m);
    CHECK(p.segments[i].face_forward == back->segments[i].face_forward);
  }
}

TEST_CASE("camera path files load from disk", "[null][scene]") {
  const auto path = std::filesystem::path(BRUME_SOURCE_DIR) / "tests/data/camera_paths/orbit_walk.json";
  const auto p = load_camera_path(path);
  INFO((p.ok() ? std::string() : p.error().message));
  REQUIRE(p.ok());
  CHECK(p->keyframes.size() == 4);
  CHECK(p->segments[1].type == SegmentType::orbit);
  CHECK(p->segments[1].clockwise);

  const auto missing = load_camera_path("/nonexistent/path.json");
  REQUIRE_FALSE(missing.ok());
  CHECK(missing.error().code == code(SceneErrc::io));
  CHECK_THAT(missing.error().message, Contains("/nonexistent/path.json"));
}

TEST_CASE("malformed camera paths name the key and index", "[null][scene]") {
  const std::string head = R"({"format": "brume_camera_path", "version": 1, )";
  const std::string two_keys =
      R"("keyframes": [{"time": 0, "position": [0,0,0], "look_at": [0,0,-1]},
                       {"time": 1, "position": [1,0,0], "look_at": [0,0,-1]}], )";
  struct Case {
    std::string json, fragment;
  };
  const Case cases[] = {
      {"{not json", "not valid JSON"},
      {R"({"format": "brume_camera_path", "version": 2, "keyframes": [], "segments": []})", "version = 2"},
      {R"({"format": "other", "version": 1})", "format: expected"},
      {R"({"format": 5, "version": 1})", "format: expected"},
      {head + two_keys + R"("segments": [{"type": "spiral"}]})", "segments[0].type: unknown segment type 'spiral'"},
      {head + two_keys + R"("segments": [{"type": "spline", "ease": "bounce"}]})", "segments[0].ease: unknown ease"},
      {head + two_keys + R"("segments": [{"type": "spline", "speed": 3}]})", "segments[0].speed: unknown key"},
      {head + two_keys + R"("segments": []})", "segments: 0 entries for 2 keyframes"},
      {head + two_keys + R"("segments": [{"type": "hold"}]})", "segments[0] (hold): keyframes[0].position differs"},
      {head + two_keys + R"("segments": [{"type": "orbit"}]})", "segments[0].center: missing"},
      {head + R"("keyframes": [{"time": 0, "position": [0,0], "look_at": [0,0,-1]}], "segments": []})",
       "keyframes[0].position: expected an array of 3 numbers"},
      {head + R"("keyframes": [{"time": 0, "position": [0,0,0]}], "segments": []})",
       "keyframes[0]: needs exactly one of 'look_at' and 'orientation'"},
      {head + R"("keyframes": [{"time": 0, "position": [0,0,0], "look_at": [0,0,-1]},
                               {"time": 0, "position": [1,0,0], "look_at": [0,0,-1]}], "segments": [{"type": "spline"}]})",
       "keyframes[1].time = 0: must be greater than keyframes[0].time = 0"},
      {head + R"("keyframes": [{"time": 0, "position": [0,0,0], "look_at": [0,0,0]},
                               {"time": 1, "position": [1,0,0], "look_at": [0,0,-1]}], "segments": [{"type": "spline"}]})",
       "keyframes[0].look_at = (0, 0, 0): must be finite and differ from position"},
      {head + R"("keyframes": [{"time": 0, "position": [0,0,0], "look_at": [0,0,-1], "fov": 200},
                               {"time": 1, "position": [1,0,0], "look_at": [0,0,-1]}], "segments": [{"type": "spline"}]})",
       "keyframes[0].fov = 200"},
      {head + R"("keyframes": [{"time": "soon", "position": [0,0,0], "look_at": [0,0,-1]}], "segments": []})",
       "keyframes[0].time: expected a number"},
      {head + two_keys + R"("segments": [{"type": "walk", "step_length": 0}]})", "segments[0].step_length = 0"},
  };
  for (const Case& c : cases) {
    const auto r = parse_camera_path(c.json, "bad.json");
    INFO(c.json);
    REQUIRE_FALSE(r.ok());
    CHECK_THAT(r.error().message, Contains("bad.json: ") && Contains(c.fragment));
    CHECK((r.error().code == code(SceneErrc::camera_path_invalid) || r.error().code == code(SceneErrc::camera_path_syntax)));
  }
}

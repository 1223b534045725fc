// Camera path files (JSON, format v1, engine/scene/README.md): parse, load and write.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/scene/camera_path.hpp"

namespace brume::scene {

// `source` names the text in errors ("walk.json: keyframes[2].position: ...").
[[nodiscard]] Result<CameraPath> parse_camera_path(std::string_view json_text, std::string_view source);
[[nodiscard]] Result<CameraPath> load_camera_path(const std::filesystem::path& file);

// Writes format v1; parse_camera_path(camera_path_to_json(p)) gives p back (doubles round-trip).
[[nodiscard]] std::string camera_path_to_json(const CameraPath& p);
[[nodiscard]] Status save_camera_path(const CameraPath& p, const std::filesystem::path& file);

}  // namespace brume::scene

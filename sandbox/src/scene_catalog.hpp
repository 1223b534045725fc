// The sandbox's scenes: procedural ones by name, with their default camera paths.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/scene/camera_path.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::sandbox {

[[nodiscard]] std::vector<std::string_view> procedural_scene_names();
[[nodiscard]] bool is_procedural_scene(std::string_view name);
// The exposure a procedural scene is shown at unless view.exposure is set (files: none).
[[nodiscard]] std::optional<float> default_exposure(std::string_view name);

// A procedural scene by name, or a .gltf/.glb file; the error names the scene or the file.
[[nodiscard]] Result<scene::SceneData> load_scene(const std::string& name_or_file, std::uint64_t seed);

// The named scene's default path; for files, an orbit around the scene's bounds.
[[nodiscard]] Result<scene::CameraPath> default_camera_path(const std::string& name_or_file,
                                                            const scene::SceneData& scene);

}  // namespace brume::sandbox

// --export: any scene the sandbox can load, written as binary glTF through engine/assets.
#pragma once

#include <string>

#include "brume/base/error.hpp"

namespace brume::sandbox {

// Loads `scene` as --scene would and writes it to `file` (.glb), Draco-compressed if `draco`.
[[nodiscard]] Status export_scene(const std::string& scene, const std::string& file, bool draco);

}  // namespace brume::sandbox

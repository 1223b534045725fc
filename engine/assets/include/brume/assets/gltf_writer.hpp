// glTF 2.0 export of a SceneData as one self-contained .glb (procedural scenes, round-trip tests).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "brume/base/error.hpp"
#include "brume/scene/scene_data.hpp"

namespace brume::assets {

struct GlbWriteOptions {
  // Compress every primitive with KHR_draco_mesh_compression (required by the file then).
  bool draco = false;
  // Draco quantisation bits for positions (0 = lossless floats); normals/uvs/tangents likewise.
  int draco_position_bits = 0;
  int draco_attribute_bits = 0;
};

// A scene failing scene::validate is an Error (invalid_value), nothing written.
[[nodiscard]] Result<std::vector<std::uint8_t>> write_glb(const scene::SceneData& s, const GlbWriteOptions& opt = {});
[[nodiscard]] Status save_glb(const scene::SceneData& s, const std::filesystem::path& file,
                              const GlbWriteOptions& opt = {});

}  // namespace brume::assets

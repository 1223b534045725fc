// Error codes of engine/assets (glTF loading and writing), stable for tests.
#pragma once

namespace brume::assets {

enum class AssetErrc : int {
  io = 4100,                     // file missing, unreadable or unwritable
  truncated = 4101,              // GLB container shorter than its headers say
  json = 4102,                   // the JSON is not parseable
  gltf = 4103,                   // tinygltf rejected the document
  missing_buffer = 4104,         // a buffer's data is absent (external file, BIN chunk)
  accessor_out_of_range = 4105,  // an accessor, buffer view or index points outside its data
  draco = 4106,                  // a KHR_draco_mesh_compression stream failed to decode
  non_finite = 4107,             // NaN or infinity in vertex data
  unsupported_extension = 4108,  // an extension in extensionsRequired this loader lacks
  invalid_value = 4109,          // a field has a wrong type or a value out of range
};

[[nodiscard]] constexpr int code(AssetErrc e) { return static_cast<int>(e); }

}  // namespace brume::assets

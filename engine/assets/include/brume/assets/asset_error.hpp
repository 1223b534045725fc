// Error codes of engine/assets (glTF loading and writing), stable for tests.
#pragma once

#include "brume/base/error_catalogue.hpp"

namespace brume::assets {

// X(name, code, description); the assets' row of brume/base/error_ranges.hpp is 4100-4199.
#define BRUME_ASSET_ERRORS(X)                                                                  \
  X(io, 4100, "file missing, unreadable or unwritable")                                       \
  X(truncated, 4101, "GLB container shorter than its headers say")                            \
  X(json, 4102, "the JSON is not parseable")                                                  \
  X(gltf, 4103, "tinygltf rejected the document")                                             \
  X(missing_buffer, 4104, "a buffer's data is absent (external file, BIN chunk)")             \
  X(accessor_out_of_range, 4105, "an accessor, buffer view or index points outside its data") \
  X(draco, 4106, "a KHR_draco_mesh_compression stream failed to decode")                      \
  X(non_finite, 4107, "NaN or infinity in vertex data")                                       \
  X(unsupported_extension, 4108, "an extension in extensionsRequired this loader lacks")      \
  X(invalid_value, 4109, "a field has a wrong type or a value out of range")

BRUME_ERROR_CATALOGUE(AssetErrc, assets, BRUME_ASSET_ERRORS);

[[nodiscard]] constexpr int code(AssetErrc e) { return static_cast<int>(e); }

}  // namespace brume::assets

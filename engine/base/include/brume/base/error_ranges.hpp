// The one table of error-code ranges: which numbers of brume::Error::code each library owns.
//
// A library's catalogue (error_catalogue.hpp) may only use codes of its row; rows never overlap
// (checked below at compile time). Code 0 is no error code: every Error carries a catalogue code.
// A new library or module adds its row here, in the free space, and never moves an existing one.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

// X(library, first, last, where the catalogue is declared)
#define BRUME_ERROR_RANGES(X)                                                \
  X(ecs, 600, 699, "engine/ecs/include/brume/ecs/scheduler.hpp")            \
  X(graph, 700, 799, "engine/graph/include/brume/graph/graph_error.hpp")    \
  X(rhi, 3000, 3099, "engine/rhi/api/include/brume/rhi/errors.hpp")        \
  X(scene, 4000, 4099, "engine/scene/include/brume/scene/scene_error.hpp") \
  X(assets, 4100, 4199, "engine/assets/include/brume/assets/asset_error.hpp") \
  X(render, 4200, 4299, "engine/render/include/brume/render/render_error.hpp") \
  X(airlight, 5000, 5099, "modules/airlight/include/brume/airlight/airlight_params.hpp") \
  X(clouds, 5100, 5199, "modules/clouds/include/brume/clouds/clouds_error.hpp") \
  X(light_volumes, 5200, 5299, "modules/light_volumes/include/brume/light_volumes/light_volumes_error.hpp") \
  X(sslpv, 5300, 5399, "modules/sslpv/include/brume/sslpv/sslpv_error.hpp") \
  X(translucent_brdf, 5400, 5499, "modules/translucent_brdf/include/brume/translucent_brdf/translucent_brdf_error.hpp") \
  X(sandbox, 9000, 9099, "sandbox/src/sandbox_error.hpp")                  \
  X(tools, 9100, 9199, "tools and brume-reference front ends")

namespace brume {

enum class ErrorLibrary : int {
#define BRUME_ERROR_RANGE_ENUM(library, first, last, where) library,
  BRUME_ERROR_RANGES(BRUME_ERROR_RANGE_ENUM)
#undef BRUME_ERROR_RANGE_ENUM
};

struct ErrorRange {
  ErrorLibrary library{};
  std::string_view name;
  int first = 0, last = 0;  // inclusive
  std::string_view where;
};

inline constexpr std::array kErrorRanges = {
#define BRUME_ERROR_RANGE_ROW(library, first, last, where) ErrorRange{ErrorLibrary::library, #library, first, last, where},
    BRUME_ERROR_RANGES(BRUME_ERROR_RANGE_ROW)
#undef BRUME_ERROR_RANGE_ROW
};

[[nodiscard]] constexpr ErrorRange error_range(ErrorLibrary lib) { return kErrorRanges[static_cast<std::size_t>(lib)]; }

// The library whose range holds `code`; nullptr for 0 and for codes no library owns.
[[nodiscard]] constexpr const ErrorRange* error_range_of(int code) {
  for (const ErrorRange& r : kErrorRanges)
    if (code >= r.first && code <= r.last) return &r;
  return nullptr;
}

namespace detail {
constexpr bool ranges_disjoint() {
  for (std::size_t i = 0; i < kErrorRanges.size(); ++i) {
    if (kErrorRanges[i].first <= 0 || kErrorRanges[i].first > kErrorRanges[i].last) return false;
    for (std::size_t j = 0; j < i; ++j)
      if (kErrorRanges[i].first <= kErrorRanges[j].last && kErrorRanges[j].first <= kErrorRanges[i].last) return false;
  }
  return true;
}
static_assert(ranges_disjoint(), "error_ranges.hpp: two libraries' ranges overlap, or a range is empty or includes 0");
}  // namespace detail

}  // namespace brume

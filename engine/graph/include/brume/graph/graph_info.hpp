// PassInfo / ResourceInfo: read-only views of a compiled frame graph, for tools, tests and the debug UI.
#pragma once

#include <cstdint>
#include <string_view>

#include "brume/graph/command_sink.hpp"
#include "brume/graph/resource_usage.hpp"

namespace brume::graph {

inline constexpr std::uint32_t kNotExecuted = 0xffffffffu;

struct PassInfo {
  std::string_view name;
  bool culled = false;
  bool side_effect = false;                 // declared, or implied by writing an imported/history resource
  std::uint32_t position = kNotExecuted;  // index in execution order
  PassBarriers barriers;                   // derived by compile(); none for culled passes
};

enum class ResourceKind : std::uint8_t { kTexture, kBuffer };
enum class ResourceOrigin : std::uint8_t { kTransient, kImported, kHistory };

struct ResourceInfo {
  std::string_view name;
  ResourceKind kind = ResourceKind::kTexture;
  ResourceOrigin origin = ResourceOrigin::kTransient;
  bool used = false;                       // touched by an executed pass
  std::uint32_t first_use = kNotExecuted;  // execution positions, inclusive
  std::uint32_t last_use = kNotExecuted;
  std::uint32_t physical = kNotExecuted;   // slot shared by aliased transients (this frame)
  std::uint64_t backend_id = 0;            // 0 while unused
  // What the executed passes use it as (the union of their declared usages); the other kind's
  // field stays none. A transient is created with exactly this set.
  TextureUsage texture_usage = TextureUsage::none;
  BufferUsage buffer_usage = BufferUsage::none;
};

}  // namespace brume::graph

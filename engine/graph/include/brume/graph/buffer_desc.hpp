// BufferDesc: what a frame-graph buffer is (its size), independent of any RHI; how passes use it is declared per access.
#pragma once

#include <cstdint>

#include "brume/graph/resource_usage.hpp"

namespace brume::graph {

// The default value describes a valid 256-byte buffer. A transient is created with the union
// of the BufferUsage its passes declare.
struct BufferDesc {
  std::uint64_t size = 256;  // bytes

  friend bool operator==(const BufferDesc&, const BufferDesc&) = default;
};

}  // namespace brume::graph

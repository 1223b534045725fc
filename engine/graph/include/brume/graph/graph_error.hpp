// The frame graph's error catalogue: stable codes that compile() and the blackboard return, so tests assert codes.
#pragma once

#include <string_view>

#include "brume/base/error_catalogue.hpp"

namespace brume::graph {

// X(name, value, meaning). Values are stable: never renumber, only append.
#define BRUME_GRAPH_ERRORS(X)                                                                    \
  X(kInvalidName, 701, "a pass or resource name is not kebab-case (module-prefix-name)")        \
  X(kDuplicatePassName, 702, "two passes share a name")                                         \
  X(kInvalidDesc, 703, "a texture or buffer desc has a field out of range")                     \
  X(kUnknownHandle, 704, "a handle is invalid, from another frame, or of another graph")        \
  X(kReadBeforeWrite, 705, "a pass reads a transient resource version nobody wrote")            \
  X(kStaleVersion, 706, "a pass reads a version that a later write has superseded")            \
  X(kDuplicateWriter, 707, "two writes of one resource version")                                \
  X(kUnknownPass, 708, "run_after() names a pass that does not exist")                          \
  X(kCycle, 709, "ordering constraints form a cycle")                                           \
  X(kAllocationFailed, 710, "the resource allocator could not create a resource")               \
  X(kHistoryMismatch, 711, "a history resource was registered twice with different descs")     \
  X(kBlackboardMissing, 712, "a blackboard entry was requested but never added")                \
  X(kBlackboardDuplicate, 713, "a blackboard entry (type or name) was added twice")             \
  X(kInvalidUsage, 714, "a declared usage is empty or has bits outside its enum")               \
  X(kUsageDirection, 715, "a read names a write-only usage, or a write a read-only one")        \
  X(kUsageFormat, 716, "a texture usage its format cannot have (e.g. storage on a depth format)")  \
  X(kHistoryUsage, 717, "a pass uses a history texture beyond the usage it was registered with")

// The graph's row of brume/base/error_ranges.hpp is 700-799.
BRUME_ERROR_CATALOGUE(GraphErrc, graph, BRUME_GRAPH_ERRORS);

// The code as stored in brume::Error::code.
[[nodiscard]] constexpr int code(GraphErrc e) { return static_cast<int>(e); }

// "kCycle" etc.; "unknown" for a value outside the catalogue.
[[nodiscard]] std::string_view graph_error_name(int code);
// The catalogue's one-line meaning of a code.
[[nodiscard]] std::string_view graph_error_meaning(int code);

}  // namespace brume::graph

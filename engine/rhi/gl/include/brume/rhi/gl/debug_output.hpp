// KHR_debug output routed to Brume's log, with a count of error-type messages that GL tests check stays zero.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace brume::gl {

// Enables synchronous KHR_debug output on the current context (needs a debug context for full coverage).
void install_debug_output();

// Error-type messages (GL_DEBUG_TYPE_ERROR, or severity high) seen since start or the last reset.
[[nodiscard]] std::uint64_t debug_error_count();
[[nodiscard]] std::vector<std::string> debug_error_messages();
void reset_debug_errors();

}  // namespace brume::gl

// KHR_debug callback: every message to the log; errors also counted so a test fails on any of them.
#include <glad/gl.h>

#include <atomic>
#include <cstring>
#include <mutex>

#include "brume/base/log.hpp"
#include "brume/rhi/gl/debug_output.hpp"

namespace brume::gl {
namespace {

std::atomic<std::uint64_t> g_error_count{0};
std::mutex g_messages_mutex;
std::vector<std::string> g_messages;

void GLAD_API_PTR on_debug_message(GLenum source, GLenum type, GLuint id, GLenum severity,
                                   GLsizei length, const GLchar* message, const void*) {
  (void)source;
  std::string_view text(message, length >= 0 ? static_cast<std::size_t>(length) : std::strlen(message));
  const bool is_error = type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH;
  if (is_error) {
    g_error_count.fetch_add(1, std::memory_order_relaxed);
    std::lock_guard lock(g_messages_mutex);
    if (g_messages.size() < 64) g_messages.emplace_back(text);
    BRUME_LOG_ERROR("GL error (id {}): {}", id, text);
  } else if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) {
    BRUME_LOG_DEBUG("GL: {}", text);
  } else {
    BRUME_LOG_WARN("GL (id {}): {}", id, text);
  }
}

}  // namespace

void install_debug_output() {
  if (!GLAD_GL_KHR_debug && !GLAD_GL_VERSION_4_3) {
    BRUME_LOG_WARN("GL_KHR_debug is not available: GL errors will not be reported with messages");
    return;
  }
  glEnable(GL_DEBUG_OUTPUT);
  // Synchronous, so the message is emitted inside the call that caused it (useful under a debugger).
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(on_debug_message, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}

std::uint64_t debug_error_count() { return g_error_count.load(std::memory_order_relaxed); }

std::vector<std::string> debug_error_messages() {
  std::lock_guard lock(g_messages_mutex);
  return g_messages;
}

void reset_debug_errors() {
  g_error_count.store(0);
  std::lock_guard lock(g_messages_mutex);
  g_messages.clear();
}

}  // namespace brume::gl

// The OpenGL 4.5 core backend: create_gl_device() wraps the context current on the calling thread.
//
// The context comes from HeadlessContext (EGL) or GlfwWindow. Every Device call must then come
// from that thread. Shader compile/link errors name the shader, the file and line from the
// embedded file table, and quote the failing source line.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "brume/base/error.hpp"
#include "brume/rhi/device.hpp"

namespace brume::rhi {

struct GlDeviceDesc {
  std::uint32_t uniform_ring_bytes = 4u << 20;  // stream buffer behind CommandList::push_uniforms
  bool default_framebuffer = false;             // true with a window (RenderPassDesc.framebuffer invalid)
};

// Fails with gl_context when no GL 4.5 core context is current or an extension it needs is missing.
[[nodiscard]] Result<std::unique_ptr<Device>> create_gl_device(const GlDeviceDesc& desc = {});

namespace gl {
// Formats a GL info log (Mesa "0:12(3): error: ..." or NVIDIA "0(12) : error ...") as
//   "shader <name>: <file>:<line>: <message>\n  > <source line>"
// per message, mapping source-string numbers through `files` and quoting lines of `source`
// (whose #line directives say which file/line each line is). Unparsed lines are kept verbatim.
[[nodiscard]] std::string format_shader_log(std::string_view shader_name, std::string_view stage,
                                            std::string_view source, std::span<const std::string_view> files,
                                            std::string_view info_log);
}  // namespace gl

}  // namespace brume::rhi

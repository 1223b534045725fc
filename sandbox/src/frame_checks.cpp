#include "frame_checks.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "brume/render/blackboard_entries.hpp"
#include "brume/render/rhi_frame_backend.hpp"
#include "brume/rhi/format.hpp"
#include "brume/rhi/gl/debug_output.hpp"
#include "sandbox_error.hpp"

namespace brume::sandbox {

Result<std::size_t> count_nonfinite_pixels(const render::Renderer& renderer, rhi::Device& device) {
  const auto* color = renderer.graph().blackboard().find<render::SceneColor>();
  if (color == nullptr) return std::size_t{0};  // a frame without a SceneColor has nothing to tone-map
  const auto texture = render::texture_of(renderer.graph().resource(color->color).backend_id);
  auto bytes = device.read_texture(texture);
  BRUME_TRY(bytes);
  const std::size_t pixels = std::size_t{renderer.width()} * renderer.height();
  std::size_t bad = 0;
  if (bytes->size() == pixels * 16) {
    for (std::size_t p = 0; p < pixels; ++p) {
      float v[4];
      std::memcpy(v, bytes->data() + p * 16, sizeof v);
      bad += (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3])) ? 0 : 1;
    }
  } else if (bytes->size() == pixels * 8) {
    for (std::size_t p = 0; p < pixels; ++p) {
      std::uint16_t h[4];
      std::memcpy(h, bytes->data() + p * 8, sizeof h);
      bool finite = true;
      for (std::uint16_t c : h) finite = finite && std::isfinite(rhi::half_to_float(c));
      bad += finite ? 0 : 1;
    }
  } else {
    return make_error(SandboxErrc::io, "SceneColor readback: {} bytes for {} pixels (expected rgba16f or rgba32f)",
                      bytes->size(), pixels);
  }
  return bad;
}

Status check_frame(std::uint32_t frame, const render::Renderer& renderer, rhi::Device& device, bool gl) {
  auto bad = count_nonfinite_pixels(renderer, device);
  BRUME_TRY(bad);
  if (*bad != 0)
    return make_error(SandboxErrc::bad_frame, "frame {}: {} pixels of the radiance are NaN or infinite", frame, *bad);
  if (gl && gl::debug_error_count() != 0) {
    const auto messages = gl::debug_error_messages();
    const std::uint64_t n = gl::debug_error_count();
    gl::reset_debug_errors();
    return make_error(SandboxErrc::bad_frame, "frame {}: {} GL errors, the first: {}", frame, n,
                      messages.empty() ? std::string("(no message)") : messages.front());
  }
  return {};
}

}  // namespace brume::sandbox

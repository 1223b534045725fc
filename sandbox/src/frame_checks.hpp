// What a captured frame must not contain: a NaN or an infinity in the radiance the tone map reads
// (the 8-bit PNG would hide it as black or white), or a GL error. The capture stops on either.
#pragma once

#include <cstddef>
#include <cstdint>

#include "brume/base/error.hpp"
#include "brume/render/renderer.hpp"
#include "brume/rhi/device.hpp"

namespace brume::sandbox {

// Pixels of the last frame's final SceneColor (rgba16f or rgba32f) with a non-finite channel.
[[nodiscard]] Result<std::size_t> count_nonfinite_pixels(const render::Renderer& renderer, rhi::Device& device);

// Fails, naming the frame, when its SceneColor holds a non-finite pixel or, on GL, when KHR_debug
// reported an error since the previous frame (the messages are in the log).
[[nodiscard]] Status check_frame(std::uint32_t frame, const render::Renderer& renderer, rhi::Device& device, bool gl);

}  // namespace brume::sandbox

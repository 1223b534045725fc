// The G-buffer's surface id (SceneGBuffer.normal.w): what a pixel shows, and for a translucent
// surface which entry of GpuScene::translucent_materials() it is, so that the subsurface modules
// find their pixels without a G-buffer target of their own. Mirrored in gbuffer_surface.glsl.
#pragma once

#include <cstdint>

namespace brume::render {

// The id is stored in an rgba16f channel, whose integers are exact up to 2048.
inline constexpr float kSurfaceIdSky = 0.0f;
inline constexpr float kSurfaceIdOpaque = 1.0f;
inline constexpr std::uint32_t kMaxTranslucentMaterials = 2046;

[[nodiscard]] constexpr float translucent_surface_id(std::uint32_t index) { return 2.0f + static_cast<float>(index); }

// Thresholds halfway between ids, so filtering or a 16-bit round trip never changes the answer.
[[nodiscard]] constexpr bool is_surface(float id) { return id > 0.5f; }
[[nodiscard]] constexpr int translucent_index_of(float id) { return id > 1.5f ? static_cast<int>(id - 1.5f) : -1; }

}  // namespace brume::render

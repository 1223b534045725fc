// Constants of the GPU light buffer and tile grid shared by C++ and GLSL (valid in both languages).
#ifndef BRUME_RENDER_LIGHT_LAYOUT_H
#define BRUME_RENDER_LIGHT_LAYOUT_H

// BrumeLight.direction_type.w
#define BRUME_LIGHT_POINT 0
#define BRUME_LIGHT_SPOT 1
#define BRUME_LIGHT_DIRECTIONAL 2

// BrumeLight.intensity_shadow.a when the light has no shadow map.
#define BRUME_LIGHT_NO_SHADOW (-1)

// Screen tiles of the light grid are square, this many pixels a side (the last row and column
// may be partial). 16 x 16 is one compute work group of the cull pass.
#define BRUME_LIGHT_TILE_SIZE_PX 16

#endif

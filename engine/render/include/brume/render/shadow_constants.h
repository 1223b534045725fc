// Shadow-map constants shared by C++ and GLSL (valid in both): record types, face counts, PCF and bias defaults.
#ifndef BRUME_RENDER_SHADOW_CONSTANTS_H
#define BRUME_RENDER_SHADOW_CONSTANTS_H

// ShadowRecord::info.y
#define BRUME_SHADOW_POINT 0
#define BRUME_SHADOW_SPOT 1
#define BRUME_SHADOW_DIRECTIONAL 2

// Faces of a cube map (+X -X +Y -Y +Z -Z), cascades of a directional light.
#define BRUME_SHADOW_CUBE_FACES 6
#define BRUME_SHADOW_CASCADES 4
#define BRUME_SHADOW_MAX_FACES 6

// PCF: (2 r + 1)^2 hardware-filtered taps one texel apart (each a 2x2 bilinear comparison).
#define BRUME_SHADOW_PCF_RADIUS 1

#endif

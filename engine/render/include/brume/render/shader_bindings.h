// Binding slots and limits shared by C++ and GLSL (this file is valid in both): one definition, no drift.
#ifndef BRUME_RENDER_SHADER_BINDINGS_H
#define BRUME_RENDER_SHADER_BINDINGS_H

#define BRUME_UBO_CAMERA 0
#define BRUME_UBO_DRAW 1
#define BRUME_UBO_PASS 2

#define BRUME_TEX_GBUFFER_DEPTH 0
#define BRUME_TEX_GBUFFER_NORMAL 1
#define BRUME_TEX_GBUFFER_ALBEDO 2
#define BRUME_TEX_GBUFFER_SPECULAR 3
#define BRUME_TEX_SCENE_COLOR 4
#define BRUME_TEX_GBUFFER_EMISSION 5
// Modules bind their own textures from this slot on.
#define BRUME_TEX_MODULE_FIRST 6
// The frame's shadow maps (render::ShadowMaps, shadow_common.glsl): the last texture slot, so modules
// keep every slot from BRUME_TEX_MODULE_FIRST up to it; the per-shadow records in the last storage slot.
#define BRUME_TEX_SHADOW_MAPS 15
#define BRUME_SSBO_SHADOW_RECORDS 15

// Storage buffers of the core, read by the lighting pass and by modules' passes (lights.glsl).
// Slots below BRUME_SSBO_CORE_FIRST are free for a pass's own buffers.
#define BRUME_SSBO_CORE_FIRST 8
#define BRUME_SSBO_LIGHTS 8
#define BRUME_SSBO_LIGHT_GRID 9

#endif

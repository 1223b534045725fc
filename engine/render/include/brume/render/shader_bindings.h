// Binding slots and limits shared by C++ and GLSL (this file is valid in both): one definition, no drift.
#ifndef BRUME_RENDER_SHADER_BINDINGS_H
#define BRUME_RENDER_SHADER_BINDINGS_H

#define BRUME_UBO_CAMERA 0
#define BRUME_UBO_DRAW 1
#define BRUME_UBO_PASS 2
#define BRUME_UBO_LIGHTS 3

#define BRUME_TEX_GBUFFER_DEPTH 0
#define BRUME_TEX_GBUFFER_NORMAL 1
#define BRUME_TEX_GBUFFER_ALBEDO 2
#define BRUME_TEX_GBUFFER_SPECULAR 3
#define BRUME_TEX_SCENE_COLOR 4
#define BRUME_TEX_GBUFFER_EMISSION 5
// Modules bind their own textures from this slot on.
#define BRUME_TEX_MODULE_FIRST 6

#define BRUME_MAX_POINT_LIGHTS 16

#endif

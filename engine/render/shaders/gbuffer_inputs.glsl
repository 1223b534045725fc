// The core G-buffer as a deferred pass samples it: one declaration of its textures for every full-screen pass.
// Slots come from shader_bindings.h; formats and contents are those of render::SceneGBuffer
// (blackboard_entries.hpp); render::bind_gbuffer() binds them with a nearest sampler.
#include "shader_bindings.h"
#include "gbuffer_surface.glsl"

layout(binding = BRUME_TEX_GBUFFER_DEPTH) uniform sampler2D t_depth;        // window depth in [0, 1]
layout(binding = BRUME_TEX_GBUFFER_NORMAL) uniform sampler2D t_normal;      // world normal, w = surface id (gbuffer_surface.glsl)
layout(binding = BRUME_TEX_GBUFFER_ALBEDO) uniform sampler2D t_albedo;      // kd rgb
layout(binding = BRUME_TEX_GBUFFER_SPECULAR) uniform sampler2D t_specular;  // ks rgb, Phong exponent in a
layout(binding = BRUME_TEX_GBUFFER_EMISSION) uniform sampler2D t_emission;  // emitted radiance rgb

// Slots, limits and buffer layout of the SSLPV passes, shared by C++ and GLSL (valid in both).
#ifndef BRUME_SSLPV_LAYOUT_H
#define BRUME_SSLPV_LAYOUT_H

// Reflective shadow map faces one frame may hold (a point light inside the lit objects' box takes 6).
#define SSLPV_MAX_FACES 8
// Translucent materials whose index of refraction the render pass reads per pixel; higher
// indices use the volume's material.
#define SSLPV_MAX_ETAS 64

// Light types in the RSM face records.
#define SSLPV_LIGHT_POINT 0
#define SSLPV_LIGHT_SPOT 1
#define SSLPV_LIGHT_DIRECTIONAL 2

// The grid storage buffer: SSLPV_ARRAYS arrays of padded cells ((nx+2)(ny+2)(nz+2) floats each,
// the LpvGrid layout), array (colour c, coefficient k) = base + 4 c + k.
#define SSLPV_SSBO_GRIDS 0
#define SSLPV_GRID_A 0
#define SSLPV_GRID_B 12
#define SSLPV_GRID_ACCUM 24
// Medium factors: band 0 of colour c at SSLPV_GRID_MEDIUM + c, band 1 at SSLPV_GRID_MEDIUM + 3 + c.
#define SSLPV_GRID_MEDIUM 36
#define SSLPV_ARRAYS 42

// The injection reads the RSM as sampled array textures (texelFetch), slots 0..2.
#define SSLPV_TEX_RSM_POSITION 0
#define SSLPV_TEX_RSM_NORMAL 1
#define SSLPV_TEX_RSM_FLUX 2
// The accumulated grid as three rgba32f 3-D images (one per colour, rgba = the 4 SH coefficients).
#define SSLPV_IMG_ACCUM_FIRST 0

// Work-group width of the 1-D cell dispatches.
#define SSLPV_LOCAL_SIZE 64

#endif

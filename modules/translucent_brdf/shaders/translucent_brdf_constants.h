// Constants shared by the translucent-BRDF passes' C++ (CPU kernels, block packing) and their GLSL (#define only).
#ifndef BRUME_TRANSLUCENT_BRDF_CONSTANTS_H
#define BRUME_TRANSLUCENT_BRDF_CONSTANTS_H

// Translucent materials one frame's block holds (a scene with more is refused by name).
#define BRUME_TBRDF_MAX_MATERIALS 8
// LpvVolume boxes the ownership test reads: pixels inside one are SSLPV's.
#define BRUME_TBRDF_MAX_LPV_VOLUMES 4
// Gather samples per colour channel: radii drawn by Rd(r) of that channel, one table row per material.
#define BRUME_TBRDF_MAX_SAMPLES 64
#define BRUME_TBRDF_DEFAULT_SAMPLES 16
// The naive gather's square neighbourhood, in pixels either side of the centre.
#define BRUME_TBRDF_MAX_NAIVE_RADIUS_PX 64
#define BRUME_TBRDF_DEFAULT_NAIVE_RADIUS_PX 24

// Rejection of gather samples (image space): a neighbour whose rebuilt point lies further than
// DEPTH_REJECT x (sample radius + the material's zr) from the tangent-plane point it was aimed at is
// another surface seen behind or in front (a depth discontinuity); one whose normal turns by more
// than acos(NORMAL_REJECT_COS) from the centre's is across a crease.
#define BRUME_TBRDF_DEPTH_REJECT 1.0
#define BRUME_TBRDF_NORMAL_REJECT_COS 0.25

// The cube light box's faces (cube_light_box.hpp: face f on axis f / 2, + for even f).
#define BRUME_TBRDF_CUBE_FACES 6

// Debug views of translucent-brdf-compose: the weighted sum, or one term unweighted.
#define BRUME_TBRDF_VIEW_FULL 0
#define BRUME_TBRDF_VIEW_PHONG 1
#define BRUME_TBRDF_VIEW_SINGLE 2
#define BRUME_TBRDF_VIEW_MULTIPLE 3
#define BRUME_TBRDF_VIEW_IRRADIANCE 4
#define BRUME_TBRDF_VIEW_TRANSMISSION 5
#define BRUME_TBRDF_VIEW_THICKNESS 6

// The thickness view shows d times this (1/m): white at 1 cm.
#define BRUME_TBRDF_THICKNESS_VIEW_PER_M 100.0

#define BRUME_TBRDF_GATHER_IMPORTANCE 0
#define BRUME_TBRDF_GATHER_NAIVE 1

// The length unit (m) of sigma_s in Lss = 2 sigma_s alpha e^{-sigma_tc s} L_BRDF: the paper's 1/mm
// (its Table 1), the only unit Eq. 7's dimensioned gain 2 sigma_s was fitted in.
#define BRUME_TBRDF_LSS_LENGTH_M 0.001

// Golden angle (radians): sample k of a channel turns by k times it, so consecutive radii spread
// around the circle.
#define BRUME_TBRDF_GOLDEN_ANGLE 2.39996322972865332

#endif

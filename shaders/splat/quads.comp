#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// lgh-splat-quads: the screen quad of every light the splat draws (shared/lgh_splat.h, SplatQuad), once per light;
// the splat's vertex shader only picks its corner. Computed per vertex instead, the same projection ran six times
// per light in lavapipe's single-threaded vertex stage (cornell, 225K grid lights: most of a 64x36 splat's time).
// The rectangle bounds the projection of the support sphere (radius 2 r_l); the whole screen for the top level and
// when the eye is inside the sphere; empty when it is off screen.
#include "quads.glsl"

#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// One camera-facing quad per light, 6 vertices of a triangle list (light gl_VertexIndex / 6), its rectangle and
// depths from pass lgh-splat-quads (shaders/splat/quads.comp). The depth test drops receivers in front of the
// sphere (or behind it, in far culling's second draw); the fragment shader rejects the rest of the receivers
// outside the support.
#include "shared/lgh_splat.h"

layout(constant_id = 0) const bool k_raw_vpls = false;   // the lights are the raw VPLs (level 0)
layout(constant_id = 1) const bool k_reverse = false;    // grid lights drawn last to first (order-independence tests)
// Far culling (SplatOptions::far_cull): 0 = one draw of every light (bounded quads at their sphere's near depth,
// full-screen ones at depth 0, "less or equal": receivers in front of the sphere are skipped); 1 = the first of two
// draws, the unbounded (top-level) lights only; 2 = the second draw, every bounded light standing at its sphere's far
// depth under a "greater or equal" depth test (receivers behind the sphere are skipped: the better test for lights
// floating in free space, whose supports mostly have the scene behind them, and for supports that hold the eye).
layout(constant_id = 3) const uint k_far_pass = 0u;

layout(set = 0, binding = 1, scalar) readonly buffer HeaderBuf { LghHeader hdr; };
layout(set = 0, binding = 8, scalar) readonly buffer QuadBuf { SplatQuad quads[]; };

layout(location = 0) flat out uint v_light;
layout(location = 1) flat out uint v_top;
layout(location = 2) flat out float v_h1;

void main() {
    uint i = uint(gl_VertexIndex) / 6u;
    if (k_reverse && !k_raw_vpls) i = hdr.lights - 1u - i;
    SplatQuad q = quads[i];
    vec4 rect = q.rect;
    float z = q.near_z;
    vec4 empty = vec4(1.0, 1.0, -1.0, -1.0);
    if (k_far_pass == 1u && q.bounded != 0u) rect = empty;
    if (k_far_pass == 2u) {
        if (q.bounded != 0u) z = q.far_z;
        else rect = empty;
    }
    // Corners 0..3 = (x0,y0) (x1,y0) (x0,y1) (x1,y1), triangles (0,1,2) and (2,1,3); an empty rectangle collapses
    // to a point.
    const uint k_corner[6] = uint[6](0u, 1u, 2u, 2u, 1u, 3u);
    uint c = k_corner[uint(gl_VertexIndex) % 6u];
    vec2 xy = rect.x <= rect.z ? vec2((c & 1u) != 0u ? rect.z : rect.x, (c & 2u) != 0u ? rect.w : rect.y)
                               : vec2(-2.0);
    gl_Position = vec4(xy, z, 1.0);
    v_light = i;
    v_top = hdr.levels;
    v_h1 = hdr.level[0].spacing;
}

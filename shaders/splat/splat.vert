#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// One camera-facing quad per light (instance): the screen rectangle bounding the projection of its support
// sphere (radius 2 r_l), the whole screen for the top level or when the eye is inside the sphere, nothing when
// it is off screen. The depth test drops receivers in front of the sphere; the fragment shader rejects the rest
// of the receivers outside the support.
#include "include/scene.glsl"
#include "shared/lgh_splat.h"

layout(constant_id = 0) const bool k_raw_vpls = false;   // instances are the raw VPLs (level 0)
layout(constant_id = 1) const bool k_reverse = false;    // grid lights drawn last to first (order-independence tests)
// Far culling (SplatOptions::far_cull): 0 = one draw of every light (bounded quads at their sphere's near depth,
// full-screen ones at depth 0, "less or equal": receivers in front of the sphere are skipped); 1 = the first of two
// draws, the unbounded (top-level) lights only; 2 = the second draw, every bounded light standing at its sphere's far
// depth under a "greater or equal" depth test (receivers behind the sphere are skipped: the better test for lights
// floating in free space, whose supports mostly have the scene behind them, and for supports that hold the eye).
layout(constant_id = 3) const uint k_far_pass = 0u;

SCENE_FRAME(0)
layout(set = 0, binding = 1, scalar) readonly buffer HeaderBuf { LghHeader hdr; };
layout(set = 0, binding = 2, scalar) readonly buffer LightBuf { GridLight lights[]; };
layout(set = 0, binding = 3, scalar) readonly buffer VplBuf { Vpl vpls[]; };
layout(push_constant) uniform Push {
    float alpha; float eps2; uint min_level; uint width;
    uint samples; uint shadow_min_level; float jitter; uint frame_seed;
    uint interleave; uint tile_w; uint tile_h; uint height;
} pc;

layout(location = 0) flat out uint v_light;
layout(location = 1) flat out uint v_top;
layout(location = 2) flat out float v_h1;

void main() {
    uint i = uint(gl_InstanceIndex);
    if (k_reverse && !k_raw_vpls) i = hdr.lights - 1u - i;
    SplatParams p;
    p.alpha = pc.alpha;
    p.h1 = hdr.level[0].spacing;
    p.eps2 = pc.eps2;
    p.min_level = pc.min_level;
    p.top_level = hdr.levels;
    p.profile = k_lgh_profile_cosine;   // the support does not depend on the profile
    vec3 centre;
    uint level;
    if (k_raw_vpls) {
        centre = vpls[i].position;
        level = 0u;
    } else {
        centre = lights[i].centre;
        level = lights[i].level;
    }
    vec2 pad = 2.0 / vec2(frame.width, frame.height);
    float support = lgh_splat_support(p, level);
    vec4 rect = splat_rect(frame.camera.view_proj, centre, support, pad);
    // Bounded quads stand at the sphere's near depth: the depth test (<= the G-buffer's) drops receivers in front
    // of it. Full-screen quads stand at depth 0 and pass everywhere.
    bool full = rect == vec4(-1.0, -1.0, 1.0, 1.0);
    float z = full ? 0.0 : max(splat_near_depth(frame.camera.view_proj, centre, support), 0.0);
    bool far_light = support >= 0.0;   // bounded support
    if (k_far_pass == 1u && far_light) rect = vec4(1.0, 1.0, -1.0, -1.0);
    if (k_far_pass == 2u) {
        if (far_light) z = splat_far_depth(frame.camera.view_proj, centre, support);
        else rect = vec4(1.0, 1.0, -1.0, -1.0);
    }
    // Triangle-strip corners 0..3: (x0,y0) (x1,y0) (x0,y1) (x1,y1); an empty rectangle collapses to a point.
    uint c = uint(gl_VertexIndex);
    // Interleaved sampling: light j of its level lights only tile j mod n^2; its screen rectangle moves into that
    // tile (screen pixel centre x + 0.5 -> tile pixel centre (x - tx) / n + 0.5 of tile column tx), clamped to the
    // tile so that it never reaches a neighbour.
    if (pc.interleave > 1u && rect.x <= rect.z) {
        uint j = k_raw_vpls ? i : i - hdr.level[level - 1u].light_first;
        uint t = interleave_light_tile(pc.interleave, j);
        vec2 tile = vec2(float(t % pc.interleave), float(t / pc.interleave));
        vec2 screen = vec2(pc.width, pc.height);
        vec2 tsize = vec2(pc.tile_w, pc.tile_h);
        vec2 fb = tsize * float(pc.interleave);
        vec2 lo = (rect.xy * 0.5 + 0.5) * screen;
        vec2 hi = (rect.zw * 0.5 + 0.5) * screen;
        vec2 origin = tile * tsize;
        lo = clamp(origin + (lo - tile - 0.5) / float(pc.interleave) + 0.5, origin, origin + tsize);
        hi = clamp(origin + (hi - tile - 0.5) / float(pc.interleave) + 0.5, origin, origin + tsize);
        rect = vec4(lo / fb * 2.0 - 1.0, hi / fb * 2.0 - 1.0);
    }
    vec2 xy = rect.x <= rect.z ? vec2((c & 1u) != 0u ? rect.z : rect.x, (c & 2u) != 0u ? rect.w : rect.y)
                               : vec2(-2.0);
    gl_Position = vec4(xy, z, 1.0);
    v_light = i;
    v_top = p.top_level;
    v_h1 = p.h1;
}

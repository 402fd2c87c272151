#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// lgh-splat-tiles: the NDC depth range of the receivers in each k_splat_tile x k_splat_tile tile of the splat's
// image (shared/lgh_splat.h), which lgh-splat-quads culls and shrinks the lights' quads against. A workgroup
// covers a row of 8 tiles: each invocation one pixel column of a tile (neighbouring invocations read
// neighbouring pixels), then one barrier and one invocation per tile reduces its 8 columns. (A tree reduction
// per 8x8 tile, with its 6 barriers, took 52 ms at 640x360 on lavapipe; one invocation per tile 44 ms.)
#include "include/scene.glsl"
#include "shared/lgh_splat.h"

layout(local_size_x = 64) in;

SCENE_FRAME(0)
layout(set = 0, binding = 1, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 2, std430) writeonly buffer TileBuf { vec2 tiles[]; };
layout(push_constant) uniform Push { uint width; uint height; uint tiles_x; uint tiles_y; } pc;

shared vec2 s_range[64];

void main() {
    uint lane = gl_LocalInvocationID.x;
    uint x = gl_WorkGroupID.x * 64u + lane;
    uint ty = gl_WorkGroupID.y;
    float lo = 3.0, hi = -3.0;   // no receiver
    if (x < pc.width)
        for (uint y = ty * k_splat_tile; y < min((ty + 1u) * k_splat_tile, pc.height); ++y) {
            vec4 p = imageLoad(g_position, ivec2(x, y));
            if (!(p.w > 0.0)) continue;
            vec4 c = frame.camera.view_proj * vec4(p.xyz, 1.0);
            float z = c.w > 0.0 ? c.z / c.w : 0.0;
            lo = min(lo, z);
            hi = max(hi, z);
        }
    s_range[lane] = vec2(lo, hi);
    barrier();
    uint tiles_here = 64u / k_splat_tile;
    uint tx = gl_WorkGroupID.x * tiles_here + lane;
    if (lane < tiles_here && tx < pc.tiles_x) {
        vec2 r = vec2(3.0, -3.0);
        for (uint i = 0u; i < k_splat_tile; ++i) {
            vec2 c = s_range[lane * k_splat_tile + i];
            r = vec2(min(r.x, c.x), max(r.y, c.y));
        }
        tiles[ty * pc.tiles_x + tx] = r;
    }
}

#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_scalar_block_layout : require
// lgh-splat-tiles: the bounding box of the receivers in each k_splat_tile x k_splat_tile tile of the splat's
// image (shared/lgh_splat.h), which lgh-splat-quads culls and shrinks the lights' quads against. A workgroup
// covers 64 pixel columns of one tile row: each invocation one column (neighbouring invocations read
// neighbouring pixels), then one barrier and one invocation per tile reduces its columns. (On lavapipe, 640x360:
// 2 ms; a tree reduction per tile with a barrier per step took 52 ms, one invocation per tile 44 ms.)
#include "shared/lgh_splat.h"

layout(local_size_x = 64) in;

layout(set = 0, binding = 0, rgba32f) uniform readonly image2D g_position;
layout(set = 0, binding = 1, std430) writeonly buffer TileBuf { SplatTile tiles[]; };

shared vec3 s_lo[64];
shared vec3 s_hi[64];

void main() {
    uvec2 size = uvec2(imageSize(g_position));
    uint tiles_x = splat_tile_grid(size).x;
    uint lane = gl_LocalInvocationID.x;
    uint x = gl_WorkGroupID.x * 64u + lane;
    uint ty = gl_WorkGroupID.y;
    vec3 lo = vec3(3.0e38), hi = vec3(-3.0e38);   // no receiver
    if (x < size.x)
        for (uint y = ty * k_splat_tile; y < min((ty + 1u) * k_splat_tile, size.y); ++y) {
            vec4 p = imageLoad(g_position, ivec2(x, y));
            if (!(p.w > 0.0)) continue;
            lo = min(lo, p.xyz);
            hi = max(hi, p.xyz);
        }
    s_lo[lane] = lo;
    s_hi[lane] = hi;
    barrier();
    uint tiles_here = 64u / k_splat_tile;
    uint tx = gl_WorkGroupID.x * tiles_here + lane;
    if (lane < tiles_here && tx < tiles_x) {
        vec3 a = vec3(3.0e38), b = vec3(-3.0e38);
        for (uint i = 0u; i < k_splat_tile; ++i) {
            a = min(a, s_lo[lane * k_splat_tile + i]);
            b = max(b, s_hi[lane * k_splat_tile + i]);
        }
        tiles[ty * tiles_x + tx] = SplatTile(vec4(a, 0.0), vec4(b, 0.0));
    }
}

#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-sort, radix pass step 1: per tile of `tile` keys, the count of every digit (digit-major: counts[d * tiles
// + t], so an exclusive scan gives each (digit, tile) its first output slot). One subgroup-sized workgroup per
// tile; each lane counts its own contiguous sub-range into its own shared histogram (no atomics).
layout(local_size_x = 8) in;
#include "lgh/common.glsl"

layout(constant_id = 0) const uint MAX_BINS = 256u;   // shared memory: 8 x MAX_BINS x 4 bytes
layout(push_constant, scalar) uniform Push {
    uint64_t keys;
    uint64_t counts;
    uint n;          // keys (the capacity)
    uint tile;       // keys per tile, a multiple of 8
    uint tiles;
    uint shift;
    uint bins;       // 2^digit bits
} pc;

shared uint s_hist[8][MAX_BINS];

void main() {
    uint lane = gl_LocalInvocationID.x;
    uint t = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
    for (uint d = 0u; d < pc.bins; ++d) s_hist[lane][d] = 0u;
    uint sub = pc.tile / 8u;
    uint begin = t * pc.tile + lane * sub;
    uint end = min(begin + sub, pc.n);
    UintRef keys = UintRef(pc.keys);
    uint mask = pc.bins - 1u;
    for (uint i = begin; i < end; ++i) s_hist[lane][(keys.v[i] >> pc.shift) & mask] += 1u;
    barrier();
    UintRef counts = UintRef(pc.counts);
    for (uint d = lane; d < pc.bins; d += 8u) {
        uint c = 0u;
        for (uint l = 0u; l < 8u; ++l) c += s_hist[l][d];
        counts.v[d * pc.tiles + t] = c;
    }
}

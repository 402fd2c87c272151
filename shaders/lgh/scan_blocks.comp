#version 460
#extension GL_GOOGLE_include_directive : require
// Exclusive prefix sum, step 1: each workgroup scans a block of 2048 values (8 consecutive per invocation,
// subgroup scans, then the subgroup totals) into dst and writes the block's total to sums[block].
// POPCOUNT scans the set bits of bitmap words instead of the values.
layout(local_size_x = 256) in;
#include "lgh/common.glsl"

layout(constant_id = 0) const uint POPCOUNT = 0u;
layout(push_constant, scalar) uniform Push {
    uint64_t src;
    uint64_t dst;
    uint64_t sums;
    uint n;
} pc;

shared uint s_tot[64];
shared uint s_block;

void main() {
    uint block = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
    if (block * 2048u >= max(pc.n, 1u)) return;   // a folded dispatch's spare groups (the whole group returns)
    uint base = block * 2048u + gl_LocalInvocationID.x * 8u;
    UintRef src = UintRef(pc.src);
    uint v[8];
    uint s = 0u;
    for (uint k = 0u; k < 8u; ++k) {
        uint idx = base + k;
        uint x = idx < pc.n ? src.v[idx] : 0u;
        if (POPCOUNT != 0u) x = uint(bitCount(x));
        v[k] = x;
        s += x;
    }
    uint excl = subgroupExclusiveAdd(s);
    uint tot = subgroupAdd(s);
    if (subgroupElect()) s_tot[gl_SubgroupID] = tot;
    barrier();
    if (gl_LocalInvocationID.x == 0u) {
        uint run = 0u;
        for (uint i = 0u; i < gl_NumSubgroups; ++i) {
            uint t = s_tot[i];
            s_tot[i] = run;
            run += t;
        }
        s_block = run;
    }
    barrier();
    uint off = s_tot[gl_SubgroupID] + excl;
    UintRef dst = UintRef(pc.dst);
    for (uint k = 0u; k < 8u; ++k) {
        uint idx = base + k;
        if (idx < pc.n) dst.v[idx] = off;
        off += v[k];
    }
    if (gl_LocalInvocationID.x == 0u) UintRef(pc.sums).v[block] = s_block;
}

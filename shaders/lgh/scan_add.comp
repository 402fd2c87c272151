#version 460
#extension GL_GOOGLE_include_directive : require
// Exclusive prefix sum, step 2: adds each block's scanned offset to its 2048 values.
layout(local_size_x = 256) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t dst;
    uint64_t offsets;
    uint n;
} pc;

void main() {
    uint block = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
    if (block * 2048u >= pc.n) return;   // a folded dispatch's spare groups
    uint add = UintRef(pc.offsets).v[block];
    if (add == 0u) return;
    UintRef dst = UintRef(pc.dst);
    uint base = block * 2048u + gl_LocalInvocationID.x * 8u;
    for (uint k = 0u; k < 8u; ++k) {
        uint idx = base + k;
        if (idx < pc.n) dst.v[idx] += add;
    }
}

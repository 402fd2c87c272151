#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-cells, step 1: in the sorted keys, flags the first VPL of every run (one run per occupied level-1 cell)
// and sets that cell's occupancy bit (one atomic per occupied cell). flags[n] = 0 ends the scanned range.
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t keys;       // sorted
    uint64_t bits;
    uint64_t flags;      // uint[n + 1]
    uint n;              // sorted slots (capacity)
    uint sentinel;
} pc;

void main() {
    uint j = linear_invocation_index();
    if (j > pc.n) return;
    UintRef flags = UintRef(pc.flags);
    if (j == pc.n) {
        flags.v[j] = 0u;
        return;
    }
    UintRef keys = UintRef(pc.keys);
    uint key = keys.v[j];
    bool start = key < pc.sentinel && (j == 0u || keys.v[j - 1u] != key);
    flags.v[j] = start ? 1u : 0u;
    if (!start) return;
    uint res = hdr.level[0].res;
    uint bit = lgh_bit_index(lgh_cell_from_key(key, res), res, hdr.level[0].row_words);
    atomicOr(UintRef(pc.bits).v[bit >> 5u], 1u << (bit & 31u));
}

#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-layout, last step (issue D1): after the bitmap, ranks and keys were laid out again for the new cell
// occupancy, every vertex of the new layout takes its raw sums from where the old layout stored it (the old
// bitmap, ranks and header were copied aside before the cells changed), or zero when it is new. It writes them
// into the second sums buffer (the storage's and the update state's are exchanged after the frame), so nothing
// is copied or cleared. Vertices the new layout dropped are not read. Fixed point only.
layout(local_size_x = 64) in;
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/sums.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t old_header;  // LghHeader before the change
    uint64_t old_bits;    // the old bitmap and ranks
    uint64_t old_ranks;
    uint64_t keys;        // the new layout's keys
    uint64_t old_sums;
    uint64_t sums;        // written
} pc;

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer HeaderRef { LghHeader h; };

void main() {
    uint i = linear_invocation_index();
    if (i >= hdr.vertices) return;
    uint l = 1u;
    while (l < hdr.levels && i >= hdr.level[l - 1u].first + hdr.level[l - 1u].count) ++l;
    // Same grid before and after: a vertex's bit is the same in both bitmaps.
    uint bit = lgh_level_bit(l, lgh_unpack_vertex(UintRef(pc.keys).v[i]));
    UintRef old_bits = UintRef(pc.old_bits);
    LghFixed s = lgh_fixed_zero();
    if (lgh_bit_test(old_bits, bit)) {
        uint oi = lgh_rank(old_bits, UintRef(pc.old_ranks), bit) - HeaderRef(pc.old_header).h.cells;
        if (oi < HeaderRef(pc.old_header).h.vertices) s = lgh_load(pc.old_sums, oi);
    }
    lgh_store(pc.sums, i, s);
}

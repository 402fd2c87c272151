#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-layout, last step (issue D1): after the bitmap, ranks and keys were laid out again for the new cell
// occupancy, every vertex of the old layout that is still stored moves its raw sums from its old storage index
// to its new one (the sums were cleared before: vertices that appear start at zero; vertices that vanish are
// dropped). The old keys and the old header were copied aside first. Fixed point only.
layout(local_size_x = 64) in;
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/sums.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t old_header;  // LghHeader before the change
    uint64_t old_keys;    // uint[old vertices]
    uint64_t old_sums;    // LghFixed[old vertices]
    uint64_t bits;        // the new layout
    uint64_t ranks;
    uint64_t sums;
    uint capacity;        // vertices the storage holds
} pc;

layout(buffer_reference, scalar, buffer_reference_align = 4) buffer HeaderRef { LghHeader h; };

void main() {
    uint i = linear_invocation_index();
    HeaderRef old = HeaderRef(pc.old_header);
    if (i >= min(old.h.vertices, pc.capacity)) return;
    uint l = 1u;
    while (l < old.h.levels && i >= old.h.level[l - 1u].first + old.h.level[l - 1u].count) ++l;
    uint bit = lgh_level_bit(l, lgh_unpack_vertex(UintRef(pc.old_keys).v[i]));
    UintRef bits = UintRef(pc.bits);
    if (!lgh_bit_test(bits, bit)) return;
    uint vi = lgh_rank(bits, UintRef(pc.ranks), bit) - hdr.cells;
    if (vi < hdr.vertices) lgh_store(pc.sums, vi, lgh_load(pc.old_sums, i));
}

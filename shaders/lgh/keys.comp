#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-sort, step 1: the level-1 cell key of every VPL slot (`sentinel`, sorted last, for slots past the count
// and invalid VPLs); the first radix pass takes the slot itself as the value. With MARK (the scatter-all baseline, which does not
// sort) it sets the cell's occupancy bit instead.
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(constant_id = 0) const uint MARK = 0u;
layout(push_constant, scalar) uniform Push {
    uint64_t vpls;
    uint64_t keys;       // uint[capacity]
    uint64_t vals;       // uint[capacity]
    uint64_t bits;       // occupancy bitmap (MARK)
    uint capacity;
    uint sentinel;       // larger than every valid key
} pc;

void main() {
    uint i = linear_invocation_index();
    if (i >= pc.capacity) return;
    uint key = pc.sentinel;
    uint n = hdr.vpl_count;
    if (i < n) {
        Vpl v = VplRef(pc.vpls).v[i];
        if (lgh_vpl_valid(v.position, v.flux)) {
            vec3 f;
            uvec3 c = lgh_locate(v.position, hdr.origin, hdr.inv_h1, hdr.level[0].res, f);
            key = lgh_cell_key(c, hdr.level[0].res);
            if (MARK != 0u) {
                uint bit = lgh_bit_index(c, hdr.level[0].res, hdr.level[0].row_words);
                atomicOr(UintRef(pc.bits).v[bit >> 5u], 1u << (bit & 31u));
            }
        }
    }
    if (MARK == 0u) UintRef(pc.keys).v[i] = key;
}

#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-sort, last step: every valid VPL, prepared for the level-1 accumulation (position inside its level-1
// cell, flux, normal), written to its sorted position (dest, the inverse permutation of the sort). VPLs are
// read in their own order.
layout(local_size_x = 64) in;
#include "lgh/common.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t vpls;
    uint64_t dest;
    uint64_t records;
    uint capacity;
} pc;

void main() {
    uint i = linear_invocation_index();
    if (i >= min(pc.capacity, hdr.vpl_count)) return;
    Vpl v = VplRef(pc.vpls).v[i];
    if (!lgh_vpl_valid(v.position, v.flux)) return;
    vec3 f;
    lgh_locate(v.position, hdr.origin, hdr.inv_h1, hdr.level[0].res, f);
    LghRecord r;
    r.f = f;
    r.flux = v.flux;
    r.normal = v.normal;
    RecordRef(pc.records).v[UintRef(pc.dest).v[i]] = r;
}

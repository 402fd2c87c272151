// lgh-scatter-all-<l>: the baseline the gather is measured against (the paper's "scatter VPLs to all levels"):
// every VPL adds its contribution to the 8 corners of its level-l cell with the device's native atomics
// (float: VK_EXT_shader_atomic_float atomicAdd; fixed point: 64-bit integer atomicAdd) into the same storage.
layout(local_size_x = 64) in;
#include "lgh/sums.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t vpls;
    uint64_t bits;
    uint64_t ranks;
    uint64_t sums;
    uint capacity;
    uint level;
} pc;

// Adds v to field r of vertex vi (shaders/lgh/sums.glsl's layout); fixed point: .xyz scaled by 2^e0, .w by 2^e3.
void add4(uint vi, uint r, vec4 v, int e0, int e3) {
    uint i = 20u * vi + 4u * r;
#if LGH_FIXED
    Int64Ref s = Int64Ref(pc.sums);
    atomicAdd(s.v[i], lgh_q(v.x, e0));
    atomicAdd(s.v[i + 1u], lgh_q(v.y, e0));
    atomicAdd(s.v[i + 2u], lgh_q(v.z, e0));
    atomicAdd(s.v[i + 3u], lgh_q(v.w, e3));
#else
    FloatRef s = FloatRef(pc.sums);
    atomicAdd(s.v[i], v.x);
    atomicAdd(s.v[i + 1u], v.y);
    atomicAdd(s.v[i + 2u], v.z);
    atomicAdd(s.v[i + 3u], v.w);
#endif
}

void main() {
    uint i = linear_invocation_index();
    if (i >= min(pc.capacity, hdr.vpl_count) || pc.level > hdr.levels) return;
    Vpl v = VplRef(pc.vpls).v[i];
    if (!lgh_vpl_valid(v.position, v.flux)) return;
    LghLevel lv = hdr.level[pc.level - 1u];
    float inv_h = ldexp(hdr.inv_h1, 1 - int(pc.level));
    vec3 f;
    uvec3 c = lgh_locate(v.position, hdr.origin, inv_h, lv.res, f);
    float lum = luminance(v.flux);
    UintRef bits = UintRef(pc.bits);
    UintRef ranks = UintRef(pc.ranks);
    int fe = hdr.flux_exp, we = hdr.weight_exp;
    for (uint o = 0u; o < 8u; ++o) {
        uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
        uint bit = lv.word_offset * 32u + lgh_bit_index(c + ob, lv.res, lv.row_words);
        uint vi = lgh_rank(bits, ranks, bit) - hdr.cells;
        if (vi >= hdr.vertices) continue;
        LghSums s = lgh_contribution(f, ob, v.flux, lum, v.normal);
        add4(vi, 0u, s.s0, fe, we);
        add4(vi, 1u, s.s1, fe, fe);
        add4(vi, 2u, s.s2, fe, fe);
        add4(vi, 3u, s.s3, fe, fe);
        add4(vi, 4u, s.s4, we, fe);
    }
}

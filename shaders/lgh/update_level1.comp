#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_atomic_int64 : require
// lgh-update-level1 (issue D1): invocation j takes changed VPL j (removed[0..n_removed), then added[0..n_added))
// and adds each of its 8 corner contributions, quantized and negated for a removed VPL, to that level-1 vertex
// with 64-bit integer atomics: fixed-point sums are exact and order-independent, so the result is bit for bit
// the sum a fresh build gathers. Paired (added[j] replaces removed[j], e.g. a regenerated slot or a moved VPL):
// invocation j takes both, and when they share a level-1 cell it adds the difference of their quantized
// contributions once per corner (half the atomics; nothing at all when the VPL did not change). It also marks the VPL's cell at every level l >= 2 in that level's dirty-cell
// bitmap: a vertex's gathered sums depend only on the VPLs inside its 8 cells of its level, so the vertices next
// to a marked cell are every vertex whose sums can change (and every vertex the new layout added); the
// lgh-update-gather pass gathers those again. Fixed point only.
layout(local_size_x = 64) in;
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/sums.glsl"
#include "lgh/update_dirty.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t removed;
    uint64_t added;
    uint64_t bits;
    uint64_t ranks;
    uint64_t sums;
    uint64_t dirty;       // dirty-cell bitmaps of levels 2..L (update_dirty.glsl)
    uint n_removed;
    uint n_added;
    uint paired;          // n_added == n_removed and added[j] replaces removed[j]
} pc;

// One sum += x; adding 0 is left out (axis-aligned normals make most of s3's and of the |n| sums' components 0,
// and a paired difference is 0 wherever old and new agree).
void add1(Int64Ref s, uint i, int64_t x) {
    if (x != int64_t(0)) atomicAdd(s.v[i], x);
}

void add(uint vi, LghFixed c) {
    Int64Ref s = Int64Ref(pc.sums);
    uint b = 20u * vi;
    for (uint k = 0u; k < 4u; ++k) {
        add1(s, b + k, c.s0[k]);
        add1(s, b + 4u + k, c.s1[k]);
        add1(s, b + 8u + k, c.s2[k]);
        add1(s, b + 12u + k, c.s3[k]);
        add1(s, b + 16u + k, c.s4[k]);
    }
}

// Adds sign x the quantized contributions of v (or of v minus w, when w is given) to the level-1 corners of cell c
// and marks c at every level >= 2.
void apply(uvec3 c, vec3 f, Vpl v, bool negate, bool with_w, vec3 fw, Vpl w) {
    UintRef bits = UintRef(pc.bits);
    UintRef ranks = UintRef(pc.ranks);
    float lum = luminance(v.flux), lum_w = luminance(w.flux);
    for (uint o = 0u; o < 8u; ++o) {
        uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
        uint bit = lgh_level_bit(1u, c + ob);
        // A removed VPL's corner may have vanished with its cells (its sums were then exactly its own).
        if (!lgh_bit_test(bits, bit)) continue;
        uint vi = lgh_rank(bits, ranks, bit) - hdr.cells;
        if (vi >= hdr.vertices) continue;
        LghFixed q = lgh_quantize(lgh_contribution(f, ob, v.flux, lum, v.normal), hdr.flux_exp, hdr.weight_exp);
        if (with_w)
            lgh_fixed_add(q, lgh_fixed_negate(lgh_quantize(lgh_contribution(fw, ob, w.flux, lum_w, w.normal),
                                                           hdr.flux_exp, hdr.weight_exp)));
        add(vi, negate ? lgh_fixed_negate(q) : q);
    }
    // Level-l cells nest: the level-l cell of a point is its level-1 cell >> (l - 1), clamping included.
    for (uint l = 2u; l <= hdr.levels; ++l) lgh_dirty_mark(pc.dirty, l, c >> (l - 1u));
}

void main() {
    uint j = linear_invocation_index();
    LghLevel l1 = hdr.level[0];
    if (pc.paired != 0u) {
        if (j >= pc.n_removed) return;
        Vpl old = VplRef(pc.removed).v[j];
        Vpl now = VplRef(pc.added).v[j];
        bool vo = lgh_vpl_valid(old.position, old.flux), vn = lgh_vpl_valid(now.position, now.flux);
        if (vo && vn && old.position == now.position && old.flux == now.flux && old.normal == now.normal) return;
        vec3 fo, fn;
        uvec3 co = lgh_locate(old.position, hdr.origin, hdr.inv_h1, l1.res, fo);
        uvec3 cn = lgh_locate(now.position, hdr.origin, hdr.inv_h1, l1.res, fn);
        if (vo && vn && co == cn) {
            apply(cn, fn, now, false, true, fo, old);
        } else {
            if (vo) apply(co, fo, old, true, false, fo, old);
            if (vn) apply(cn, fn, now, false, false, fn, now);
        }
        return;
    }
    if (j >= pc.n_removed + pc.n_added) return;
    bool removal = j < pc.n_removed;
    // (Two loads, not a ?: of structs: glslang stores the buffer's struct type into the local one.)
    Vpl v;
    if (removal) v = VplRef(pc.removed).v[j];
    else v = VplRef(pc.added).v[j - pc.n_removed];
    if (!lgh_vpl_valid(v.position, v.flux)) return;
    vec3 f;
    uvec3 c = lgh_locate(v.position, hdr.origin, hdr.inv_h1, l1.res, f);
    apply(c, f, v, removal, false, f, v);
}

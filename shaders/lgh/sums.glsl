// The raw sums of a vertex in storage: one record per vertex, s0..s4 one after the other (5 x vec4 = 80 B, or
// 5 x i64vec4 = 160 B with LGH_FIXED; array-of-structures, so a vertex is one or two cache lines), and the
// accumulator type the build adds contributions into (LghSums, or LghFixed with LGH_FIXED).
#ifndef LGH_SUMS_GLSL
#define LGH_SUMS_GLSL
#include "shared/lgh_fixed.h"

#if LGH_FIXED
#define LghAcc LghFixed
#define lgh_acc_zero lgh_fixed_zero
const uint64_t k_lgh_sums_bytes = 160UL;
LghFixed lgh_load_at(uint64_t a) {
    LghFixed f;
    f.s0 = I64vec4Ref(a).v[0];
    f.s1 = I64vec4Ref(a).v[1];
    f.s2 = I64vec4Ref(a).v[2];
    f.s3 = I64vec4Ref(a).v[3];
    f.s4 = I64vec4Ref(a).v[4];
    return f;
}
void lgh_store_at(uint64_t a, LghFixed f) {
    I64vec4Ref(a).v[0] = f.s0;
    I64vec4Ref(a).v[1] = f.s1;
    I64vec4Ref(a).v[2] = f.s2;
    I64vec4Ref(a).v[3] = f.s3;
    I64vec4Ref(a).v[4] = f.s4;
}
void lgh_acc_add(inout LghFixed a, LghFixed b) { lgh_fixed_add(a, b); }
void lgh_acc_contrib(inout LghFixed a, LghSums c) { lgh_fixed_add(a, lgh_quantize(c, hdr.flux_exp, hdr.weight_exp)); }
LghFixed lgh_acc_restrict(LghFixed f, ivec3 k) { return lgh_fixed_restrict(f, k); }
bool lgh_acc_emit(LghFixed f) { return lgh_fixed_emit(f); }
LghSums lgh_acc_to_sums(LghFixed f) { return lgh_dequantize(f, hdr.flux_exp, hdr.weight_exp); }
#else
#define LghAcc LghSums
#define lgh_acc_zero lgh_sums_zero
const uint64_t k_lgh_sums_bytes = 80UL;
LghSums lgh_load_at(uint64_t a) {
    LghSums s;
    s.s0 = Vec4Ref(a).v[0];
    s.s1 = Vec4Ref(a).v[1];
    s.s2 = Vec4Ref(a).v[2];
    s.s3 = Vec4Ref(a).v[3];
    s.s4 = Vec4Ref(a).v[4];
    return s;
}
void lgh_store_at(uint64_t a, LghSums s) {
    Vec4Ref(a).v[0] = s.s0;
    Vec4Ref(a).v[1] = s.s1;
    Vec4Ref(a).v[2] = s.s2;
    Vec4Ref(a).v[3] = s.s3;
    Vec4Ref(a).v[4] = s.s4;
}
void lgh_acc_add(inout LghSums a, LghSums b) { lgh_sums_add(a, b); }
void lgh_acc_contrib(inout LghSums a, LghSums c) { lgh_sums_add(a, c); }
LghSums lgh_acc_restrict(LghSums f, ivec3 k) { return lgh_restrict(f, k); }
bool lgh_acc_emit(LghSums s) { return lgh_sums_emit(s); }
LghSums lgh_acc_to_sums(LghSums s) { return s; }
#endif

// Vertex i of the storage, and entry i of an array of such records (the heavy chunks' partials).
LghAcc lgh_load(uint64_t base, uint i) { return lgh_load_at(base + uint64_t(i) * k_lgh_sums_bytes); }
void lgh_store(uint64_t base, uint i, LghAcc a) { lgh_store_at(base + uint64_t(i) * k_lgh_sums_bytes, a); }
// The grid light of vertex v of `level` with sums a; an empty light (weight 0) when it does not emit. `vertex`:
// where its sums are (its storage index, or its slot after an update).
GridLight lgh_light_of(LghAcc a, uint level, uvec3 v, uint vertex) {
    if (!lgh_acc_emit(a)) return lgh_empty_light(level, vertex);
    return lgh_make_light(lgh_acc_to_sums(a), level, v, hdr.level[level - 1u].spacing, hdr.origin, vertex);
}

// Whether vertex i becomes a grid light (lgh_acc_emit), reading only s0 (what the test needs).
bool lgh_emit_at(uint64_t base, uint i) {
    LghAcc a = lgh_acc_zero();
#if LGH_FIXED
    a.s0 = I64vec4Ref(base + uint64_t(i) * k_lgh_sums_bytes).v[0];
#else
    a.s0 = Vec4Ref(base + uint64_t(i) * k_lgh_sums_bytes).v[0];
#endif
    return lgh_acc_emit(a);
}
#endif

#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-level1 (issue D1): the changed VPLs' contributions added to the level-1 vertices, without atomics.
// lgh-update-cells grouped the changed VPLs by level-1 cell and listed the cells by parity class
// (lgh/update_links.glsl).
//   MODE 0  class pc.cls: thread t takes corner t % 8 of the class's cell t / 8, adds up the quantized
//           contributions of the cell's VPLs to that corner (negated for a removed VPL) and adds the total to the
//           corner's sums. Cells of one class share no corner, so no two threads of a dispatch write one vertex;
//           fixed-point sums are exact and order-independent, so the result is bit for bit the sum a fresh build
//           gathers. The 8 cells around a vertex are one of each class: the thread of the last class among its
//           touched cells also writes the vertex's light (at its slot). A corner no longer in the layout is left
//           out (its cells lost all their VPLs, so its old sums were exactly the removed VPLs' contributions;
//           lgh-update-slots emptied its light).
//   MODE 1  (after the classes) touched cell t's list head reset to 0 (the heads stay 0 between updates).
// The sums and lights of vertex i are at its slot (render/lgh/storage.h). Fixed point only.
layout(local_size_x = 64) in;
#define LGH_FIXED 1
#include "lgh/common.glsl"
#include "lgh/sums.glsl"
#include "lgh/update_links.glsl"

layout(constant_id = 0) const uint MODE = 0u;
layout(push_constant, scalar) uniform Push {
    uint64_t removed;
    uint64_t added;
    uint64_t bits;
    uint64_t ranks;
    uint64_t sums;
    uint64_t slots;
    uint64_t lights;
    uint64_t heads;
    uint64_t next;
    uint64_t class_len;    // the counters (lgh/update_links.glsl)
    uint64_t class_cells;
    uint64_t touched;
    uint n_removed;
    uint cls;
} pc;

// Whether a touched cell (one with a list) of a class after `cls` lies around level-1 vertex v.
bool touched_later(uvec3 v, uint cls) {
    uint r = hdr.level[0].res - 1u;
    for (uint o = 0u; o < 8u; ++o) {
        uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
        if (any(greaterThan(ob, v))) continue;
        uvec3 c = v - ob;
        if (any(greaterThanEqual(c, uvec3(r))) || lgh_cell_class(c) <= cls) continue;
        if (UintRef(pc.heads).v[lgh_cell1_index(c)] != 0u) return true;
    }
    return false;
}

void main() {
    uint t = linear_invocation_index();
    if (MODE == 1u) {
        if (t < UintRef(pc.class_len).v[k_touched_word]) UintRef(pc.heads).v[UintRef(pc.touched).v[t]] = 0u;
        return;
    }
    uint entry = t >> 3u;
    if (entry >= UintRef(pc.class_len).v[pc.cls]) return;
    uint ci = UintRef(pc.class_cells).v[UintRef(pc.class_len).v[k_class_first_word + pc.cls] + entry];
    uvec3 c = lgh_cell1_of(ci);
    uint o = t & 7u;
    uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
    UintRef bits = UintRef(pc.bits);
    uint bit = lgh_level_bit(1u, c + ob);
    if (!lgh_bit_test(bits, bit)) return;
    uint vi = lgh_rank(bits, UintRef(pc.ranks), bit) - hdr.cells;
    if (vi >= hdr.vertices) return;
    uint slot = UintRef(pc.slots).v[vi];
    LghFixed acc = lgh_fixed_zero();
    for (uint e1 = UintRef(pc.heads).v[ci]; e1 != 0u; e1 = UintRef(pc.next).v[e1 - 1u]) {
        Vpl v = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, e1 - 1u);
        vec3 f;
        lgh_locate(v.position, hdr.origin, hdr.inv_h1, hdr.level[0].res, f);
        LghFixed q = lgh_quantize(lgh_contribution(f, ob, v.flux, luminance(v.flux), v.normal), hdr.flux_exp,
                                  hdr.weight_exp);
        lgh_fixed_add(acc, e1 - 1u < pc.n_removed ? lgh_fixed_negate(q) : q);
    }
    LghFixed s = lgh_load(pc.sums, slot);
    lgh_fixed_add(s, acc);
    lgh_store(pc.sums, slot, s);
    if (!touched_later(c + ob, pc.cls)) LightRef(pc.lights).v[slot] = lgh_light_of(s, 1u, c + ob, slot);
}

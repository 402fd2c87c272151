#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-cells, last steps (issue D1; lgh/update_links.glsl): the changed VPLs grouped by level-1 cell.
//   MODE 0  entry e (a valid changed VPL; of a pair that did not change at all, neither) is linked into its cell's
//           list; the first entry of a cell appends the cell to the list of touched cells, counts it in its
//           class and marks it at every level >= 2 in the dirty-cell bitmaps (lgh/update_dirty.glsl: the
//           vertices gathered again)
//   MODE 1  one invocation: where each class's cells begin in the class lists (the classes one after the other)
//   MODE 2  touched cell t is placed in its class's list
//   MODE 3  one invocation: the indirect dispatch arguments of lgh-update-level1, 8 threads per listed cell
layout(local_size_x = 64) in;
#include "lgh/common.glsl"
#include "lgh/update_dirty.glsl"
#include "lgh/update_links.glsl"

layout(constant_id = 0) const uint MODE = 0u;
layout(push_constant, scalar) uniform Push {
    uint64_t removed;
    uint64_t added;
    uint64_t heads;        // uint per level-1 cell
    uint64_t next;         // uint per entry
    uint64_t class_len;    // uint[8] cells per class, uint[8] their first entry, uint[8] cursors, uint touched
    uint64_t touched;      // uint[capacity]: the touched cells
    uint64_t class_cells;  // uint[capacity]: the touched cells class by class
    uint64_t dirty;
    uint64_t args;         // uvec3[8]
    uint n_removed;
    uint n_added;
    uint paired;           // added[k] replaces removed[k]
    uint capacity;         // n_removed + n_added
    uint max_groups_x;
} pc;

void main() {
    UintRef class_len = UintRef(pc.class_len);
    if (MODE == 1u) {
        uint first = 0u;
        for (uint k = 0u; k < 8u; ++k) {
            class_len.v[8u + k] = first;
            class_len.v[16u + k] = 0u;
            first += class_len.v[k];
        }
        return;
    }
    if (MODE == 2u) {
        uint t = linear_invocation_index();
        if (t >= class_len.v[24]) return;
        uint ci = UintRef(pc.touched).v[t];
        uint cls = lgh_cell_class(lgh_cell1_of(ci));
        UintRef(pc.class_cells).v[class_len.v[8u + cls] + atomicAdd(class_len.v[16u + cls], 1u)] = ci;
        return;
    }
    if (MODE == 3u) {
        for (uint k = 0u; k < 8u; ++k) {
            uint groups = (8u * class_len.v[k] + 63u) / 64u;
            uint gx = min(groups, pc.max_groups_x);
            UintRef(pc.args).v[3u * k] = gx;
            UintRef(pc.args).v[3u * k + 1u] = gx == 0u ? 1u : (groups + gx - 1u) / gx;
            UintRef(pc.args).v[3u * k + 2u] = 1u;
        }
        return;
    }
    uint e = linear_invocation_index();
    if (e >= pc.capacity) return;
    Vpl v = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, e);
    if (!lgh_vpl_valid(v.position, v.flux)) return;
    if (pc.paired != 0u) {   // a pair that did not change adds nothing
        uint k = e < pc.n_removed ? e : e - pc.n_removed;
        Vpl w = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, e < pc.n_removed ? pc.n_removed + k : k);
        if (lgh_vpl_valid(w.position, w.flux) && v.position == w.position && v.flux == w.flux && v.normal == w.normal)
            return;
    }
    vec3 f;
    uvec3 c = lgh_locate(v.position, hdr.origin, hdr.inv_h1, hdr.level[0].res, f);
    uint ci = lgh_cell1_index(c);
    uint before = atomicExchange(UintRef(pc.heads).v[ci], e + 1u);
    UintRef(pc.next).v[e] = before;
    if (before != 0u) return;
    atomicAdd(class_len.v[lgh_cell_class(c)], 1u);
    UintRef(pc.touched).v[atomicAdd(class_len.v[24], 1u)] = ci;
    // Level-l cells nest: the level-l cell of a point is its level-1 cell >> (l - 1), clamping included.
    for (uint l = 2u; l <= hdr.levels; ++l) lgh_dirty_mark(pc.dirty, l, c >> (l - 1u));
}

#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-cells, last steps (issue D1; lgh/update_links.glsl): the changed VPLs grouped by level-1 cell.
//   MODE 0  entry e (a valid changed VPL; of a pair that did not change at all, neither) is linked into its cell's
//           list; the first entry of a cell appends the cell to the list of touched cells, counts it in its
//           class and marks its cell at every level >= 2 in the dirty-cell bitmaps, listing the cells marked
//           first (lgh/update_dirty.glsl: the vertices gathered again)
//   MODE 1  one invocation: where each class's cells begin in the class lists (the classes one after the other)
//   MODE 2  touched cell t is placed in its class's list
//   MODE 3  one invocation: the indirect dispatch arguments of lgh-update-level1, 8 threads per listed cell
//   MODE 4  one invocation, after the layout: those of lgh-update-gather, per level 2..L either 8 threads per
//           marked cell (lgh/gather.glsl's k_list) or one per stored vertex of the level, whichever is fewer; the
//           other's are 0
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
    uint64_t class_len;    // the counters (lgh/update_links.glsl)
    uint64_t touched;      // uint[capacity]: the touched cells
    uint64_t class_cells;  // uint[capacity]: the touched cells class by class
    uint64_t dirty;
    uint64_t dirty_cells;  // the marked cells' lists (lgh_dirty_list_first)
    uint64_t args;         // MODE 3: uvec3[8] per class; MODE 4: uvec3[2][9] per level 2..10 (by list, by vertex)
    uint n_removed;
    uint n_added;
    uint paired;           // added[k] replaces removed[k]
    uint capacity;         // n_removed + n_added
    uint max_groups_x;
    uint max_levels;       // what the storage holds (the lists' sizes)
} pc;

void write_args(uint slot, uint threads) { lgh_write_args(UintRef(pc.args), slot, threads, pc.max_groups_x); }

void main() {
    UintRef class_len = UintRef(pc.class_len);
    if (MODE == 1u) {
        uint first = 0u;
        for (uint k = 0u; k < 8u; ++k) {
            class_len.v[k_class_first_word + k] = first;
            class_len.v[k_class_cursor_word + k] = 0u;
            first += class_len.v[k];
        }
        return;
    }
    if (MODE == 2u) {
        uint t = linear_invocation_index();
        if (t >= class_len.v[k_touched_word]) return;
        uint ci = UintRef(pc.touched).v[t];
        uint cls = lgh_cell_class(lgh_cell1_of(ci));
        UintRef(pc.class_cells).v[class_len.v[k_class_first_word + cls] + atomicAdd(class_len.v[k_class_cursor_word + cls], 1u)] =
            ci;
        return;
    }
    if (MODE == 3u) {
        for (uint k = 0u; k < 8u; ++k) write_args(k, 8u * class_len.v[k]);
        return;
    }
    if (MODE == 4u) {
        for (uint l = 2u; l <= k_lgh_max_levels; ++l) {
            uint listed = l <= hdr.levels ? 8u * class_len.v[k_marked_word + l - 2u] : 0u;
            uint stored = l <= hdr.levels && listed != 0u ? hdr.level[l - 1u].count : 0u;
            write_args(2u * (l - 2u), listed <= stored ? listed : 0u);
            write_args(2u * (l - 2u) + 1u, listed <= stored ? 0u : stored);
        }
        return;
    }
    uint e = linear_invocation_index();
    if (e >= pc.capacity) return;
    Vpl v = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, e);
    if (!lgh_vpl_valid(v.position, v.flux)) return;
    if (pc.paired != 0u) {   // a pair that did not change adds nothing
        Vpl w = lgh_changed_vpl(pc.removed, pc.added, pc.n_removed, lgh_partner_entry(e, pc.n_removed));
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
    UintRef(pc.touched).v[atomicAdd(class_len.v[k_touched_word], 1u)] = ci;
    // Level-l cells nest: the level-l cell of a point is its level-1 cell >> (l - 1), clamping included.
    for (uint l = 2u; l <= hdr.levels; ++l) {
        uvec3 cl = c >> (l - 1u);
        if (!lgh_dirty_mark(pc.dirty, l, cl)) continue;
        uint r = hdr.level[l - 1u].res - 1u;
        uint k = atomicAdd(class_len.v[k_marked_word + l - 2u], 1u);
        UintRef(pc.dirty_cells).v[lgh_dirty_list_first(pc.capacity, pc.max_levels, l) + k] = cl.x + r * (cl.y + r * cl.z);
    }
}

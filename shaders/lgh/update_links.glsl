// The dynamic update's changed VPLs grouped by level-1 cell (issue D1): lgh-update-cells links every changed
// VPL into a list per cell (heads: a dense uint per level-1 cell, persistent and 0 between updates; next: one
// per changed VPL; both hold entry + 1, 0 ends a list) and lists the touched cells by parity class
// ((x & 1) | (y & 1) << 1 | (z & 1) << 2). Cells of one class share no vertex, so
// lgh-update-level1 adds a cell's contributions to its 8 corners without atomics, one class after the other.
// Entry e of the changed VPLs is removed[e] for e < n_removed, else added[e - n_removed].
#ifndef LGH_UPDATE_LINKS_GLSL
#define LGH_UPDATE_LINKS_GLSL

// The grouping's counters (uint words; render/lgh/update.cpp sizes them): cells per class [0, 8), each class's
// first entry in the class lists [8, 16), the classes' cursors [16, 24), the touched cells [24], the marked cells
// of levels 2..10 [25, 34).
const uint k_class_first_word = 8u;
const uint k_class_cursor_word = 16u;
const uint k_touched_word = 24u;
const uint k_marked_word = 25u;

// Level-1 cell c as an index into the dense per-cell arrays (x fastest), and back.
uint lgh_cell1_index(uvec3 c) {
    uint r = hdr.level[0].res - 1u;
    return c.x + r * (c.y + r * c.z);
}
uvec3 lgh_cell1_of(uint i) {
    uint r = hdr.level[0].res - 1u;
    return uvec3(i % r, (i / r) % r, i / (r * r));
}
uint lgh_cell_class(uvec3 c) { return (c.x & 1u) | ((c.y & 1u) << 1u) | ((c.z & 1u) << 2u); }

Vpl lgh_changed_vpl(uint64_t removed, uint64_t added, uint n_removed, uint e) {
    // (Two loads, not a ?: of structs: glslang stores the buffer's struct type into the local one.)
    Vpl v;
    if (e < n_removed) v = VplRef(removed).v[e];
    else v = VplRef(added).v[e - n_removed];
    return v;
}

// Paired changes (added[k] replaces removed[k]): the other entry of entry e's pair.
uint lgh_partner_entry(uint e, uint n_removed) { return e < n_removed ? e + n_removed : e - n_removed; }
#endif

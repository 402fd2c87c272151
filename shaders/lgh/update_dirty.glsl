// The dynamic update's dirty-cell bitmaps (issue D1): for every level l = 2..L one bit per level-l cell
// (r_l = res_l - 1 cells per axis, x fastest), the levels one after the other. lgh-update-cells marks the cells
// that hold a changed VPL and lists each level's marked cells (their index within the level) the first time one
// is marked; a vertex of level l is gathered again when one of its up to 8 cells is marked.
#ifndef LGH_UPDATE_DIRTY_GLSL
#define LGH_UPDATE_DIRTY_GLSL

uint lgh_dirty_bit(uint level, uvec3 c) {
    uint first = 0u;
    for (uint m = 2u; m < level; ++m) {
        uint r = hdr.level[m - 1u].res - 1u;
        first += r * r * r;
    }
    uint r = hdr.level[level - 1u].res - 1u;
    return first + c.x + r * (c.y + r * c.z);
}

// Marks cell c of `level`; true when it was not marked before.
bool lgh_dirty_mark(uint64_t dirty, uint level, uvec3 c) {
    uint b = lgh_dirty_bit(level, c);
    uint m = 1u << (b & 31u);
    return (atomicOr(UintRef(dirty).v[b >> 5u], m) & m) == 0u;
}

bool lgh_dirty_test(uint64_t dirty, uint level, uvec3 c) {
    uint b = lgh_dirty_bit(level, c);
    return (UintRef(dirty).v[b >> 5u] & (1u << (b & 31u))) != 0u;
}

// Where level l's list of marked cells begins: the lists of levels 2..l-1 before it, each sized for
// min(changed VPLs, that level's cells in a hierarchy of max_levels levels).
uint lgh_dirty_list_first(uint changed, uint max_levels, uint level) {
    uint first = 0u;
    for (uint m = 2u; m < level; ++m) {
        uint r = lgh_level_res(max_levels, m) - 1u;
        first += min(changed, r * r * r);
    }
    return first;
}

// Whether a marked cell of `level` around vertex v comes before cell `ci` (its index within the level, x fastest).
bool lgh_dirty_vertex_before(uint64_t dirty, uint level, uvec3 v, uint ci) {
    uint r = hdr.level[level - 1u].res - 1u;
    for (uint o = 0u; o < 8u; ++o) {
        uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
        if (any(greaterThan(ob, v))) continue;
        uvec3 c = v - ob;
        if (any(greaterThanEqual(c, uvec3(r)))) continue;
        if (c.x + r * (c.y + r * c.z) < ci && lgh_dirty_test(dirty, level, c)) return true;
    }
    return false;
}

// Whether vertex v of `level` has a marked cell.
bool lgh_dirty_vertex(uint64_t dirty, uint level, uvec3 v) { return lgh_dirty_vertex_before(dirty, level, v, 0xffffffffu); }

#endif

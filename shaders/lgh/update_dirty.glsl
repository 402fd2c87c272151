// The dynamic update's dirty-cell bitmaps (issue D1): for every level l = 2..L one bit per level-l cell
// (r_l = res_l - 1 cells per axis, x fastest), the levels one after the other. lgh-update-level1 marks the cells
// that hold a changed VPL; a vertex of level l is gathered again when one of its up to 8 cells is marked.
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

void lgh_dirty_mark(uint64_t dirty, uint level, uvec3 c) {
    uint b = lgh_dirty_bit(level, c);
    atomicOr(UintRef(dirty).v[b >> 5u], 1u << (b & 31u));
}

// Whether vertex v of `level` has a marked cell.
bool lgh_dirty_vertex(uint64_t dirty, uint level, uvec3 v) {
    uint r = hdr.level[level - 1u].res - 1u;
    UintRef d = UintRef(dirty);
    for (uint o = 0u; o < 8u; ++o) {
        uvec3 ob = uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
        if (any(greaterThan(ob, v))) continue;
        uvec3 c = v - ob;
        if (any(greaterThanEqual(c, uvec3(r)))) continue;
        uint b = lgh_dirty_bit(level, c);
        if ((d.v[b >> 5u] & (1u << (b & 31u))) != 0u) return true;
    }
    return false;
}
#endif

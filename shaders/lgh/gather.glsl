// lgh-gather-<l>: the raw sums of every stored vertex of level l >= 2, gathered (no atomics) from its 27 fine
// neighbours 2V + k of level l-1 with the restriction weights and re-centring of lgh_restrict (in fixed point,
// lgh_fixed_restrict). Applied level after level this is exactly the gather from level 1 with the level-l
// hat weights w_V(u) (= scattering every VPL into level l); 27 reads a vertex, 27 loop iterations.
// With LGH_GATHER_DIRTY (lgh-update-gather, issue D1) only the vertices next to a cell marked in the dirty-cell
// bitmaps (lgh/update_dirty.glsl) are gathered, found one of two ways (whichever takes fewer threads: the update
// dispatches one of them per level): with k_list, thread t takes corner t % 8 of the level's marked cell t / 8
// (the bitmaps' lists) and of the marked cells around a vertex the first in x-fastest order gathers it; without,
// thread t takes the level's stored vertex t and gathers it when one of its cells is marked. The update's sums are
// at the vertices' slots (render/lgh/storage.h), and it writes the gathered vertex's light at its slot too.
layout(local_size_x = 64) in;
#include "lgh/sums.glsl"
#ifdef LGH_GATHER_DIRTY
#include "lgh/update_dirty.glsl"
layout(constant_id = 0) const bool k_list = true;
#endif

layout(push_constant, scalar) uniform Push {
    uint64_t bits;
    uint64_t ranks;
    uint64_t keys;
    uint64_t sums;
#ifdef LGH_GATHER_DIRTY
    uint64_t slots;
    uint64_t lights;
    uint64_t dirty;
    uint64_t dirty_len;     // uint per level 2..L: marked cells listed
    uint64_t dirty_cells;   // the lists (lgh_dirty_list_first)
    uint capacity;          // changed VPLs: what the lists were sized for
    uint max_levels;
#endif
    uint level;
} pc;

#ifdef LGH_GATHER_DIRTY
uint sums_index(uint vi) { return UintRef(pc.slots).v[vi]; }
#else
uint sums_index(uint vi) { return vi; }
#endif

// Vertex v of level pc.level gathered from level pc.level - 1.
LghAcc gather_vertex(uvec3 v) {
    LghLevel fl = hdr.level[pc.level - 2u];
    ivec3 v2 = 2 * ivec3(v);
    UintRef bits = UintRef(pc.bits);
    UintRef ranks = UintRef(pc.ranks);
    LghAcc acc = lgh_acc_zero();
    // The 27 neighbours are 9 rows of 3 adjacent bits (x = 2V.x - 1 .. 2V.x + 1): one bitmap word (two when the
    // row crosses a word) and one rank per row.
    int x0 = max(v2.x - 1, 0), x1 = min(v2.x + 1, int(fl.res) - 1);
    for (int kz = -1; kz <= 1; ++kz)
        for (int ky = -1; ky <= 1; ++ky) {
            ivec3 row = v2 + ivec3(0, ky, kz);
            if (row.y < 0 || row.z < 0 || row.y >= int(fl.res) || row.z >= int(fl.res)) continue;
            uint base = fl.word_offset * 32u + lgh_bit_index(uvec3(uint(x0), uint(row.y), uint(row.z)), fl.res, fl.row_words);
            uint w = base >> 5u, sh = base & 31u;
            uint word = bits.v[w];
            uint ahead = sh + uint(x1 - x0) > 31u ? bits.v[w + 1u] : 0u;
            uint window = (word >> sh) | (sh == 0u ? 0u : ahead << (32u - sh));   // bit i: x0 + i occupied
            if ((window & 7u) == 0u) continue;
            uint fi = ranks.v[w] + bitCount(word & ((1u << sh) - 1u)) - hdr.cells;   // rank of x0
            for (int x = x0; x <= x1; ++x) {
                if ((window & 1u) != 0u) {
                    if (fi < hdr.vertices) lgh_acc_add(acc, lgh_acc_restrict(lgh_load(pc.sums, sums_index(fi)), ivec3(x - v2.x, ky, kz)));
                    ++fi;
                }
                window >>= 1u;
            }
        }
    return acc;
}

void main() {
    uint t = linear_invocation_index();
    if (pc.level > hdr.levels) return;
    uint vi;
    uvec3 v;
#ifdef LGH_GATHER_DIRTY
    if (k_list) {
        uint slot = t >> 3u;
        if (slot >= UintRef(pc.dirty_len).v[pc.level - 2u]) return;
        uint r = hdr.level[pc.level - 1u].res - 1u;   // cells per axis
        uint ci = UintRef(pc.dirty_cells).v[lgh_dirty_list_first(pc.capacity, pc.max_levels, pc.level) + slot];
        uvec3 c = uvec3(ci % r, (ci / r) % r, ci / (r * r));
        uint o = t & 7u;
        v = c + uvec3(o & 1u, (o >> 1u) & 1u, o >> 2u);
        if (lgh_dirty_vertex_before(pc.dirty, pc.level, v, ci)) return;   // an earlier marked cell gathers it
        UintRef bits = UintRef(pc.bits);
        uint bit = lgh_level_bit(pc.level, v);
        if (!lgh_bit_test(bits, bit)) return;
        vi = lgh_rank(bits, UintRef(pc.ranks), bit) - hdr.cells;
        if (vi >= hdr.vertices) return;
    } else
#endif
    {
        LghLevel lv = hdr.level[pc.level - 1u];
        if (t >= lv.count) return;
        vi = lv.first + t;
        v = lgh_unpack_vertex(UintRef(pc.keys).v[vi]);
#ifdef LGH_GATHER_DIRTY
        if (!lgh_dirty_vertex(pc.dirty, pc.level, v)) return;
#endif
    }
    LghAcc acc = gather_vertex(v);
    uint at = sums_index(vi);
    lgh_store(pc.sums, at, acc);
#ifdef LGH_GATHER_DIRTY
    LightRef(pc.lights).v[at] = lgh_light_of(acc, pc.level, v, at);
#endif
}

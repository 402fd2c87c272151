// lgh-gather-<l>: the raw sums of every stored vertex of level l >= 2, gathered (no atomics) from its 27 fine
// neighbours 2V + k of level l-1 with the restriction weights and re-centring of lgh_restrict (in fixed point,
// lgh_fixed_restrict). Applied level after level this is exactly the gather from level 1 with the level-l
// hat weights w_V(u) (= scattering every VPL into level l); 27 reads a vertex, 27 loop iterations.
// With LGH_GATHER_DIRTY (lgh-update-gather, issue D1) only the vertices next to a cell marked in the dirty-cell
// bitmaps (lgh/update_dirty.glsl) are gathered.
layout(local_size_x = 64) in;
#include "lgh/sums.glsl"
#ifdef LGH_GATHER_DIRTY
#include "lgh/update_dirty.glsl"
#endif

layout(push_constant, scalar) uniform Push {
    uint64_t bits;
    uint64_t ranks;
    uint64_t keys;
    uint64_t sums;
#ifdef LGH_GATHER_DIRTY
    uint64_t dirty;
#endif
    uint level;
} pc;

void main() {
    uint i = linear_invocation_index();
    if (pc.level > hdr.levels) return;
    LghLevel lv = hdr.level[pc.level - 1u];
    if (i >= lv.count) return;
    LghLevel fl = hdr.level[pc.level - 2u];
    uint vi = lv.first + i;
    uvec3 v = lgh_unpack_vertex(UintRef(pc.keys).v[vi]);
#ifdef LGH_GATHER_DIRTY
    if (!lgh_dirty_vertex(pc.dirty, pc.level, v)) return;
#endif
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
                    if (fi < hdr.vertices) lgh_acc_add(acc, lgh_acc_restrict(lgh_load(pc.sums, fi), ivec3(x - v2.x, ky, kz)));
                    ++fi;
                }
                window >>= 1u;
            }
        }
    lgh_store(pc.sums, vi, acc);
}
